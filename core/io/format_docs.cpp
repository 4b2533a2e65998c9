#include "io/format_docs.h"

#include <type_traits>

#include "forest/forest_desc.h"
#include "io/forest_io.h"
#include "io/species_io.h"
#include "io/wind_field_table.h"
#include "species/param_table.h"
#include "species/validate_species.h"

namespace seedwood::core {

namespace {

std::string code(const std::string& s) { return "`" + s + "`"; }

template <class T>
std::string defaultText(const T& v) {
  if constexpr (std::is_same_v<T, float>) return code(formatFloat(v));
  else if constexpr (std::is_same_v<T, bool>) return code(v ? "true" : "false");
  else if constexpr (std::is_same_v<T, Color>) return code("[" + formatFloat(v.r) + ", " + formatFloat(v.g) + ", " + formatFloat(v.b) + "]");
  else return code("\"" + v + "\"");
}

template <class T>
std::string rangeText(const FieldInfo& info) {
  if constexpr (std::is_same_v<T, bool>) return "true / false";
  else if constexpr (std::is_same_v<T, std::string>) return "at most " + formatDouble(info.max) + " characters";
  else if constexpr (std::is_same_v<T, Color>) return "3 × [" + formatDouble(info.min) + ", " + formatDouble(info.max) + "]";
  else return "[" + formatDouble(info.min) + ", " + formatDouble(info.max) + "]";
}

/// The slider's span and scale (the soft range), for number fields.
template <class T>
std::string sliderText(const FieldInfo& info) {
  if constexpr (std::is_same_v<T, bool> || std::is_same_v<T, std::string>) return "";
  else {
    std::string text = "[" + formatDouble(info.uiMin) + ", " + formatDouble(info.uiMax) + "]";
    if constexpr (std::is_same_v<T, Color>) text = "3 × " + text;
    if (info.scale == FieldScale::Log) text += " log";
    if (info.scale == FieldScale::Integer) text += " whole";
    return text;
  }
}

std::string row(std::initializer_list<std::string> cells) {
  std::string out = "|";
  for (const std::string& c : cells) out += " " + c + " |";
  return out + "\n";
}

std::string range(double lo, double hi, bool lowOpen = false) {
  return std::string(lowOpen ? "(" : "[") + formatDouble(lo) + ", " + formatDouble(hi) + "]";
}

std::string vec3Text(const glm::vec3& v) {
  return code("[" + formatFloat(v.x) + ", " + formatFloat(v.y) + ", " + formatFloat(v.z) + "]");
}

/// " (slider a to b)": the editor's span of a table number.
std::string sliderNote(const FieldInfo& info) {
  return " (slider " + formatDouble(info.uiMin) + " to " + formatDouble(info.uiMax) + ")";
}

/// One row per number of a wind field table (io/wind_field_table.h), pointers under `prefix`.
template <class W, class Visit>
std::string windRows(const std::string& prefix, const W& w, Visit visit) {
  std::string md;
  visit(w, [&](const auto& field, const FieldInfo& info) {
    using T = std::remove_cvref_t<decltype(field)>;
    const std::string unit = info.unit.empty() ? "" : ", " + std::string(info.unit);
    const std::string type = std::is_same_v<T, glm::vec3> ? "3 numbers" + unit : "number" + unit;
    std::string def;
    if constexpr (std::is_same_v<T, glm::vec3>) def = vec3Text(field);
    else def = code(formatFloat(field));
    md += row({code(prefix + std::string(info.key)), type, range(info.min, info.max) + sliderNote(info), def});
  });
  return md;
}

}  // namespace

std::string seedFormatMarkdown() {
  std::string md;
  const SpeciesParams species;
  md += "### Species fields\n\n";
  md += row({"Group", "Key", "Unit", "Range", "Slider", "Default", "Help"});
  md += row({"---", "---", "---", "---", "---", "---", "---"});
  const std::string levelsRow =
      row({"(top)", code("levels"), "", "0 to " + std::to_string(kMaxLevels) + " objects",
           "[0, " + std::to_string(kMaxLevels) + "] whole", std::to_string(species.levels) + " levels",
           "One object per depth below the trunk; the array length is the depth."});
  std::string_view lastGroup;
  bool levelsDone = false;
  visitSpeciesFields(species, [&](const auto& field, const FieldInfo& info) {
    using T = std::remove_cvref_t<decltype(field)>;
    if (!levelsDone && lastGroup == kLevelsAfterGroup && info.group != kLevelsAfterGroup) {
      md += levelsRow;  // where the array sits in the file
      levelsDone = true;
    }
    lastGroup = info.group;
    md += row({info.group.empty() ? "(top)" : code(std::string(info.group)), code(std::string(info.key)),
               std::string(info.unit), rangeText<T>(info), sliderText<T>(info), defaultText(field),
               std::string(info.help)});
  });
  if (!levelsDone) md += levelsRow;
  md += row({"(top)", code(std::string(kCuratedSeedsInfo.key)), "",
             "0 to " + std::to_string(kMaxCuratedSeeds) + " whole numbers in [" + formatDouble(kCuratedSeedsInfo.min) +
                 ", " + formatDouble(kCuratedSeedsInfo.max) + "], no duplicates",
             "gallery stars", "none (omitted)", std::string(kCuratedSeedsInfo.help)});

  md += "\n### Level fields (each object of `levels`)\n\n";
  md += row({"Key", "Unit", "Range", "Slider", "Default", "Help"});
  md += row({"---", "---", "---", "---", "---", "---"});
  visitLevelFields(species.level[0], [&](const auto& field, const FieldInfo& info) {
    using T = std::remove_cvref_t<decltype(field)>;
    md += row({code(std::string(info.key)), std::string(info.unit), rangeText<T>(info), sliderText<T>(info),
               defaultText(field), std::string(info.help)});
  });
  md += "\nAlso: `insertMin` ≤ `insertMax`; one tree may make at most " + formatDouble(kMaxBranches) + " branches, " +
        formatDouble(kMaxLeaves) + " leaves and " + formatDouble(kMaxVertices) +
        " vertices (upper bounds from the counts, variations, noise and leaves per twig).\n";

  const ForestDesc forest;
  const TreeInstance tree;
  const WindPrimitive wind;
  const std::string coord = range(-kMaxCoordinate, kMaxCoordinate);
  const std::string name = "at most " + std::to_string(kMaxNameLength) + " characters";
  md += "\n### Forest fields\n\n";
  md += row({"Pointer", "Type", "Range", "Default"});
  md += row({"---", "---", "---", "---"});
  md += row({code("/name"), "string", name, code("\"" + forest.name + "\"")});
  md += row({code("/animation"), "string", "`\"default\"`, `\"faithful\"`", code("\"default\"")});
  md += row({code("/camera/target"), "3 numbers, m", coord, vec3Text(forest.camera.target)});
  md += row({code("/camera/yaw"), "number, deg", coord, code(formatFloat(forest.camera.yaw))});
  md += row({code("/camera/pitch"), "number, deg", range(-89, 89), code(formatFloat(forest.camera.pitch))});
  md += row({code("/camera/distance"), "number, m", range(kMinCameraDistance, kMaxCoordinate), code(formatFloat(forest.camera.distance))});
  md += row({code("/camera/fovY"), "number, deg", range(5, 120), code(formatFloat(forest.camera.fovY))});
  md += row({code("/species"), "array", "at most " + std::to_string(kMaxForestSpecies) + " entries", "`[]`"});
  md += row({code("/species/N/id"), "string", name + ", unique, required", ""});
  md += row({code("/species/N/path"), "string", "species file, relative to the forest file, inside its folder, the `species` folder beside it or an allowed folder (docs/reliability.md)", ""});
  md += row({code("/species/N/params"), "object", "an embedded species (instead of `path`)", ""});
  md += row({code("/trees"), "array", "at most " + std::to_string(kMaxTrees) + " entries", "`[]`"});
  md += row({code("/trees/N/species"), "string", "a species id, required", ""});
  md += row({code("/trees/N/seed"), "integer", range(0, 4294967295.0), code(std::to_string(tree.seed))});
  md += row({code("/trees/N/position"), "3 numbers, m", coord, vec3Text(tree.transform.position)});
  md += row({code("/trees/N/yaw"), "number, deg", range(-kMaxTreeYaw, kMaxTreeYaw), code(formatFloat(tree.transform.yaw))});
  md += row({code("/trees/N/scale"), "number", range(kMinTreeScale, kMaxTreeScale), code(formatFloat(tree.transform.scale))});
  md += row({code("/winds"), "array", "at most " + std::to_string(kMaxWinds) + " entries", "`[]`"});
  md += row({code("/winds/N/name"), "string", name, code("\"" + wind.name + "\"")});
  md += row({code("/winds/N/kind"), "string", "`\"disk\"`, `\"whirlwind\"`, `\"blast\"`", code("\"disk\"")});
  md += windRows("/winds/N/", wind, [](auto& w, auto&& v) { visitWindFields(w, v); });
  md += row({code("/winds/N/trajectory/interpolation"), "string", "`\"linear\"`, `\"catmull-rom\"`", code("\"linear\"")});
  md += row({code("/winds/N/trajectory/wrap"), "string", "`\"clamp\"`, `\"loop\"`", code("\"clamp\"")});
  md += row({code("/winds/N/trajectory/speed"), "number", range(kTrajectorySpeedInfo.min, kTrajectorySpeedInfo.max) +
                 sliderNote(kTrajectorySpeedInfo), code(formatFloat(wind.trajectory.speed))});
  md += row({code("/winds/N/trajectory/keys"), "array", "at most " + std::to_string(kMaxTrajectoryKeys) + " keys, strictly increasing `t`", "`[]`"});
  md += row({code("/winds/N/trajectory/keys/K/t"), "number, s", coord + ", required", ""});
  md += row({code("/winds/N/trajectory/keys/K/center"), "2 numbers, m", coord, "`[0, 0]`"});
  md += row({code("/globalWind/enabled"), "bool", "true / false", code(forest.globalWind.enabled ? "true" : "false")});
  md += windRows("/globalWind/", forest.globalWind, [](auto& g, auto&& v) { visitGlobalWindFields(g, v); });
  return md;
}

}  // namespace seedwood::core
