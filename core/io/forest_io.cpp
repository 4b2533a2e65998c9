#include "io/forest_io.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <filesystem>
#include <limits>
#include <system_error>
#include <type_traits>

#include "io/read_text_file.h"
#include "io/json_reader.h"
#include "io/species_io.h"
#include "io/wind_field_table.h"
#include "species/validate_species.h"

namespace seedwood::core {

namespace {

// JSON names of the enums, in enumerator order.
constexpr std::array<std::string_view, 2> kAnimationNames = {"default", "faithful"};
constexpr std::array<std::string_view, 3> kWindKindNames = {"disk", "whirlwind", "blast"};
constexpr std::array<std::string_view, 2> kInterpolationNames = {"linear", "catmull-rom"};
constexpr std::array<std::string_view, 2> kWrapNames = {"clamp", "loop"};

/// An inclusive range, or (lo, hi] when `lowOpen`.
struct Range {
  double lo;
  double hi;
  bool lowOpen = false;
};
constexpr Range kCoordinate{-kMaxCoordinate, kMaxCoordinate};

/// Reads forest values: a JsonReader plus range checks. Every read leaves `out` untouched on error.
struct ForestReader {
  JsonReader& r;

  bool check(float v, const std::string& p, Range range) {
    // Compared in float, as the value is stored: a documented bound written in the file reads back
    // as the same float (0.01 as a double is not 0.01f).
    const auto lo = static_cast<float>(range.lo);
    const auto hi = static_cast<float>(range.hi);
    const bool ok = (range.lowOpen ? v > lo : v >= lo) && v <= hi;
    if (!ok) {
      std::string message = "must be in " + std::string(range.lowOpen ? "(" : "[") + formatDouble(range.lo) + ", " +
                            formatDouble(range.hi) + "], got " + formatFloat(v);
      if (std::vector<LoadError>* repairs = r.speciesProblems()) {
        // Repair mode: the value is kept to be fixed (forestValueProblems lists it again while it is out of
        // range; withForestValuesInRange runs the default meanwhile).
        repairs->push_back(LoadError{r.file(), p, std::move(message)});
        return true;
      }
      r.error(p, std::move(message));
    }
    return ok;
  }
  void number(const Json& obj, const std::string& p, std::string_view key, float& out, Range range) {
    float v = 0;
    const Json* j = JsonReader::find(obj, key);
    const std::string kp = jsonPointerChild(p, key);
    if (j && r.readFloat(*j, kp, v) && check(v, kp, range)) out = v;
  }
  template <int N, class Vec>
  void vector(const Json& obj, const std::string& p, std::string_view key, Vec& out, Range range) {
    float v[N];
    const Json* j = JsonReader::find(obj, key);
    const std::string kp = jsonPointerChild(p, key);
    if (!j || !r.readFloats(*j, kp, v, N)) return;
    bool ok = true;
    for (int i = 0; i < N; ++i) ok = check(v[i], jsonPointerIndex(kp, static_cast<std::size_t>(i)), range) && ok;
    if (ok) {
      for (int i = 0; i < N; ++i) out[i] = v[i];
    }
  }
  void name(const Json& obj, const std::string& p, std::string_view key, std::string& out) {
    std::string v;
    const Json* j = JsonReader::find(obj, key);
    const std::string kp = jsonPointerChild(p, key);
    if (!j || !r.readString(*j, kp, v)) return;
    if (utf8Length(v) > kMaxNameLength) {
      r.error(kp, "must be at most " + std::to_string(kMaxNameLength) + " characters, got " + std::to_string(utf8Length(v)));
      return;
    }
    out = std::move(v);
  }
  template <class E>
  void enumeration(const Json& obj, const std::string& p, std::string_view key,
                   std::span<const std::string_view> names, E& out) {
    int v = 0;
    if (const Json* j = JsonReader::find(obj, key); j && r.readEnum(*j, jsonPointerChild(p, key), names, v)) out = static_cast<E>(v);
  }
  /// The array at obj[key] if present, an array and at most `limit` long (checked before any element is read).
  const Json* array(const Json& obj, const std::string& p, std::string_view key, std::size_t limit) {
    const Json* j = JsonReader::find(obj, key);
    const std::string kp = jsonPointerChild(p, key);
    if (!j || !r.expectArray(*j, kp)) return nullptr;
    if (j->size() > limit) {
      r.error(kp, "must have at most " + std::to_string(limit) + " entries, got " + std::to_string(j->size()));
      return nullptr;
    }
    return j;
  }
  /// obj[key] if present and an object.
  const Json* object(const Json& obj, const std::string& p, std::string_view key) {
    const Json* j = JsonReader::find(obj, key);
    return j && r.expectObject(*j, jsonPointerChild(p, key)) ? j : nullptr;
  }
};

void readCamera(ForestReader& fr, const Json& j, const std::string& p, Camera& c) {
  fr.r.warnUnknown(j, p, {"target", "yaw", "pitch", "distance", "fovY"});
  fr.vector<3>(j, p, "target", c.target, kCoordinate);
  fr.number(j, p, "yaw", c.yaw, kCoordinate);
  fr.number(j, p, "pitch", c.pitch, {-89, 89});
  fr.number(j, p, "distance", c.distance, {kMinCameraDistance, kMaxCoordinate});
  fr.number(j, p, "fovY", c.fovY, {5, 120});
}

void readSpeciesEntry(ForestReader& fr, const Json& j, const std::string& p, const SpeciesResolver& resolve,
                      std::vector<LoadError>& warnings, SpeciesEntry& e) {
  JsonReader& r = fr.r;
  if (!r.expectObject(j, p)) return;
  r.warnUnknown(j, p, {"id", "path", "params"});
  if (!JsonReader::find(j, "id")) r.error(jsonPointerChild(p, "id"), "missing, expected a species id");
  fr.name(j, p, "id", e.id);
  if (JsonReader::find(j, "id") && e.id.empty()) r.error(jsonPointerChild(p, "id"), "must not be empty");

  const Json* path = JsonReader::find(j, "path");
  const Json* params = JsonReader::find(j, "params");
  if (path && params) {
    r.error(p, "has both \"path\" and \"params\", expected one of them");
  } else if (!path && !params) {
    r.error(p, "missing \"path\" or \"params\"");
  } else if (params) {
    (void)readSpeciesJson(r, *params, jsonPointerChild(p, "params"), false, e.params);
  } else if (r.readString(*path, jsonPointerChild(p, "path"), e.path)) {
    if (e.path.empty()) {
      r.error(jsonPointerChild(p, "path"), "must not be empty");
      return;
    }
    // The forest is where a missing file is fixed; what is wrong inside a file is reported there.
    Expected<ResolvedSpecies> found = resolve(e.path);
    if (!found) {
      r.error(jsonPointerChild(p, "path"), "cannot load " + quoteForMessage(e.path) + ": " + found.errors()[0].message);
      return;
    }
    Expected<SpeciesParams> species = readSpeciesText(found.value().text, found.value().name, r.speciesProblems());
    warnings.insert(warnings.end(), species.warnings.begin(), species.warnings.end());
    if (!species) {
      for (const LoadError& err : species.errors()) r.addError(err);
      return;
    }
    e.params = std::move(species).value();
  }
}

void readTree(ForestReader& fr, const Json& j, const std::string& p, const std::vector<SpeciesEntry>& species,
              TreeInstance& t) {
  JsonReader& r = fr.r;
  if (!r.expectObject(j, p)) return;
  r.warnUnknown(j, p, {"species", "seed", "position", "yaw", "scale"});
  const std::string sp = jsonPointerChild(p, "species");
  if (const Json* id = JsonReader::find(j, "species"); !id) {
    r.error(sp, "missing, expected a species id");
  } else if (std::string s; r.readString(*id, sp, s)) {
    const auto it = std::find_if(species.begin(), species.end(), [&](const SpeciesEntry& e) { return e.id == s; });
    if (it == species.end()) r.error(sp, "unknown species id " + quoteForMessage(s));
    else t.species = static_cast<uint32_t>(it - species.begin());
  }
  if (const Json* seed = JsonReader::find(j, "seed")) (void)r.readUint32(*seed, jsonPointerChild(p, "seed"), t.seed);
  fr.vector<3>(j, p, "position", t.transform.position, kCoordinate);
  fr.number(j, p, "yaw", t.transform.yaw, {-kMaxTreeYaw, kMaxTreeYaw});
  fr.number(j, p, "scale", t.transform.scale, {kMinTreeScale, kMaxTreeScale});
}

void readTrajectory(ForestReader& fr, const Json& j, const std::string& p, Trajectory& t) {
  fr.r.warnUnknown(j, p, {"interpolation", "wrap", "speed", "keys"});
  fr.enumeration(j, p, "interpolation", kInterpolationNames, t.interpolation);
  fr.enumeration(j, p, "wrap", kWrapNames, t.wrap);
  fr.number(j, p, kTrajectorySpeedInfo.key, t.speed, {kTrajectorySpeedInfo.min, kTrajectorySpeedInfo.max});
  const Json* keys = fr.array(j, p, "keys", kMaxTrajectoryKeys);
  if (!keys) return;
  const std::string kp = jsonPointerChild(p, "keys");
  t.keys.assign(keys->size(), TrajectoryKey{});
  for (std::size_t i = 0; i < keys->size(); ++i) {
    const Json& k = (*keys)[i];
    const std::string ip = jsonPointerIndex(kp, i);
    if (!fr.r.expectObject(k, ip)) continue;
    fr.r.warnUnknown(k, ip, {"t", "center"});
    TrajectoryKey& key = t.keys[i];
    if (!JsonReader::find(k, "t")) fr.r.error(jsonPointerChild(ip, "t"), "missing, expected a time in s");
    const std::size_t before = fr.r.errors().size();
    fr.number(k, ip, "t", key.time, kCoordinate);
    fr.vector<2>(k, ip, "center", key.center, kCoordinate);
    if (i > 0 && fr.r.errors().size() == before && (*keys)[i - 1].is_object() && !(key.time > t.keys[i - 1].time)) {
      fr.r.error(jsonPointerChild(ip, "t"), "keys must be sorted by time: expected more than " +
                                                formatFloat(t.keys[i - 1].time) + ", got " + formatFloat(key.time));
    }
  }
}

/// A table number (io/wind_field_table.h) of `j` into `out`, checked against its hard range.
template <class T>
void tableNumber(ForestReader& fr, const Json& j, const std::string& p, const FieldInfo& info, T& out) {
  if constexpr (std::is_same_v<T, glm::vec3>) {
    fr.vector<3>(j, p, info.key, out, {info.min, info.max});
  } else {
    fr.number(j, p, info.key, out, {info.min, info.max});
  }
}

void readWind(ForestReader& fr, const Json& j, const std::string& p, WindPrimitive& w) {
  if (!fr.r.expectObject(j, p)) return;
  std::vector<std::string_view> keys = {"name", "kind"};
  visitWindFields(w, [&](auto&, const FieldInfo& info) { keys.push_back(info.key); });
  keys.push_back("trajectory");
  fr.r.warnUnknown(j, p, keys);
  fr.name(j, p, "name", w.name);
  fr.enumeration(j, p, "kind", kWindKindNames, w.kind);
  visitWindFields(w, [&](auto& field, const FieldInfo& info) { tableNumber(fr, j, p, info, field); });
  if (const Json* t = fr.object(j, p, "trajectory")) readTrajectory(fr, *t, jsonPointerChild(p, "trajectory"), w.trajectory);
}

void readGlobalWind(ForestReader& fr, const Json& j, const std::string& p, GlobalWind& g) {
  std::vector<std::string_view> keys = {"enabled"};
  visitGlobalWindFields(g, [&](auto&, const FieldInfo& info) { keys.push_back(info.key); });
  fr.r.warnUnknown(j, p, keys);
  if (const Json* e = JsonReader::find(j, "enabled")) (void)fr.r.readBool(*e, jsonPointerChild(p, "enabled"), g.enabled);
  visitGlobalWindFields(g, [&](auto& field, const FieldInfo& info) { tableNumber(fr, j, p, info, field); });
}

}  // namespace

Expected<ForestDesc> readForestJson(const Json& top, const std::string& fileName, const SpeciesResolver& resolve,
                                    std::vector<LoadError>* speciesProblems) {
  JsonReader r(fileName);
  r.keepSpeciesProblems(speciesProblems);
  ForestReader fr{r};
  std::vector<LoadError> speciesWarnings;
  ForestDesc f;
  if (r.expectObject(top, "") && r.readHeader(top, kForestFormat, kForestVersion)) {
    const std::initializer_list<std::string_view> known = {"format", "version", "name", "animation", "camera",
                                                           "species", "trees", "winds", "globalWind"};
    for (const auto& item : top.items()) {
      const std::string_view key = item.key();
      if (std::find(known.begin(), known.end(), key) != known.end()) continue;
      const std::vector<std::string_view> speciesKeys = speciesTopLevelKeys();
      if (std::find(speciesKeys.begin(), speciesKeys.end(), key) != speciesKeys.end()) {
        r.error(jsonPointerChild("", key), "a species field in a document labelled \"" + std::string(kForestFormat) + "\"");
      } else {
        r.warning(jsonPointerChild("", key), "unknown field, ignored");
      }
    }
    fr.name(top, "", "name", f.name);
    fr.enumeration(top, "", "animation", kAnimationNames, f.animationMode);
    if (const Json* c = fr.object(top, "", "camera")) readCamera(fr, *c, "/camera", f.camera);

    if (const Json* species = fr.array(top, "", "species", kMaxForestSpecies)) {
      f.species.assign(species->size(), SpeciesEntry{});
      for (std::size_t i = 0; i < species->size(); ++i) {
        const std::string p = jsonPointerIndex("/species", i);
        readSpeciesEntry(fr, (*species)[i], p, resolve, speciesWarnings, f.species[i]);
        for (std::size_t k = 0; k < i && !f.species[i].id.empty(); ++k) {
          if (f.species[k].id == f.species[i].id) {
            r.error(jsonPointerChild(p, "id"), "duplicate species id " + quoteForMessage(f.species[i].id) + " (also /species/" + std::to_string(k) + ")");
            break;
          }
        }
      }
    }
    if (const Json* trees = fr.array(top, "", "trees", kMaxTrees)) {
      f.trees.assign(trees->size(), TreeInstance{});
      for (std::size_t i = 0; i < trees->size(); ++i) readTree(fr, (*trees)[i], jsonPointerIndex("/trees", i), f.species, f.trees[i]);
    }
    if (const Json* winds = fr.array(top, "", "winds", kMaxWinds)) {
      f.winds.assign(winds->size(), WindPrimitive{});
      for (std::size_t i = 0; i < winds->size(); ++i) readWind(fr, (*winds)[i], jsonPointerIndex("/winds", i), f.winds[i]);
    }
    if (const Json* g = fr.object(top, "", "globalWind")) readGlobalWind(fr, *g, "/globalWind", f.globalWind);
    if (r.errors().empty()) {
      // Repair mode: species and forest numbers out of range run as their defaults (what the editor shows until
      // fixed), and count so.
      if (const std::string problem = forestBytesProblem(estimateOpenedForestBytes(f)); !problem.empty()) {
        r.error("/trees", problem);
      }
    }
  }
  std::vector<LoadError> warnings = r.takeWarnings();
  warnings.insert(warnings.end(), speciesWarnings.begin(), speciesWarnings.end());
  Expected<ForestDesc> result = r.errors().empty() ? Expected<ForestDesc>(std::move(f)) : Expected<ForestDesc>::failure(r.errors());
  result.warnings = std::move(warnings);
  return result;
}

namespace {

Json vec3(const glm::vec3& v) { return Json::array({jsonFromFloat(v.x), jsonFromFloat(v.y), jsonFromFloat(v.z)}); }
/// A table number (io/wind_field_table.h) as JSON.
Json tableJson(float v) { return jsonFromFloat(v); }
Json tableJson(const glm::vec3& v) { return vec3(v); }
Json vec2(const glm::vec2& v) { return Json::array({jsonFromFloat(v.x), jsonFromFloat(v.y)}); }

template <class E>
std::string_view enumName(std::span<const std::string_view> names, E v) {
  const auto i = static_cast<std::size_t>(v);
  assert(i < names.size());
  return i < names.size() ? names[i] : std::string_view{};
}

}  // namespace

namespace {

/// True when `p` is `root` or inside it (both canonical).
bool isInside(const std::filesystem::path& p, const std::filesystem::path& root) {
  const std::filesystem::path rel = p.lexically_relative(root);
  return !rel.empty() && *rel.begin() != "..";
}

}  // namespace

SpeciesResolver fileSpeciesResolver(const std::string& forestDir, const SpeciesPathRules& rules) {
  namespace fs = std::filesystem;
  return [forestDir, rules](const std::string& path) -> Expected<ResolvedSpecies> {
    const auto fail = [](std::string message) { return Expected<ResolvedSpecies>::failure({LoadError{"", "", std::move(message)}}); };
    try {
      if (path.find('\0') != std::string::npos) return fail("the path holds a NUL character");
      const fs::path relative(path);
      if (relative.is_absolute() || relative.has_root_name() || relative.has_root_directory()) {
        return fail("absolute paths are not allowed: give it relative to the forest's folder");
      }
      const fs::path dir = forestDir.empty() ? fs::path(".") : fs::path(forestDir);
      const fs::path candidate = (dir / relative).lexically_normal();
      std::error_code ec;
      const fs::path real = fs::canonical(candidate, ec);
      if (ec) return fail(candidate.string() + ": cannot open: " + ec.message());
      // The allowed folders, with their symlinks resolved too: a path that leaves them by ".." or
      // through a symlink is refused.
      std::vector<fs::path> roots;
      for (const fs::path& root : [&] {
             std::vector<fs::path> r = {dir, dir / ".." / "species"};
             for (const std::string& extra : rules.extraRoots) r.emplace_back(extra);
             return r;
           }()) {
        const fs::path canonicalRoot = fs::canonical(root, ec);
        if (!ec) roots.push_back(canonicalRoot);
      }
      if (std::none_of(roots.begin(), roots.end(), [&](const fs::path& root) { return isInside(real, root); })) {
        return fail(candidate.string() + ": outside the folders species may be read from (the forest's folder, the \"species\" folder beside it" +
                    std::string(rules.extraRoots.empty() ? "" : " and the allowed folders") + ")");
      }
      Expected<std::string> text = readTextFile(real.string(), kMaxSpeciesFileBytes);
      if (!text) return fail(candidate.string() + ": " + text.errors()[0].message);
      return ResolvedSpecies{candidate.string(), std::move(text).value()};
    } catch (const std::exception& e) {  // path allocation, or a path the library refuses
      return fail(std::string("invalid path: ") + e.what());
    }
  };
}

double estimateForestBytes(const ForestDesc& f) {
  // Per tree at full detail: mesh vertices (36 bytes) and indices (3 × 4 per triangle), each leaf
  // (28-byte Leaf + 64-byte cache entry), each branch (skeleton, pose, frames, LOD and animation
  // records: 512 bytes, generous). Measured peaks are below this bound (docs/reliability.md).
  std::vector<double> perSpecies;
  perSpecies.reserve(f.species.size());
  for (const SpeciesEntry& e : f.species) {
    const SpeciesCounts c = estimateMaxCounts(e.params);
    perSpecies.push_back(c.vertices * 36 + c.triangles * 12 + c.leaves * (28 + 64) + c.branches * 512);
  }
  double total = 0;
  for (const TreeInstance& t : f.trees) total += t.species < perSpecies.size() ? perSpecies[t.species] : 0;
  return total;
}

double estimateOpenedForestBytes(const ForestDesc& f) {
  ForestDesc runs = withForestValuesInRange(f);
  for (SpeciesEntry& e : runs.species) {
    if (!validateSpecies(e.params).empty()) e.params = SpeciesParams{};
  }
  return estimateForestBytes(runs);
}

std::string forestBytesProblem(double bytes) {
  if (bytes <= kMaxForestBytes) return {};
  return "this forest would need up to " + formatDouble(std::round(bytes / (1 << 20))) +
         " MB with every tree at full detail (limit " + formatDouble(kMaxForestBytes / (1 << 20)) +
         " MB, estimated from each species' largest tree): use fewer trees or lighter species";
}

Expected<ForestDesc> parseForest(std::string_view text, std::string_view fileName, const SpeciesResolver& resolve) {
  Expected<Json> doc = parseJsonText(text, fileName, JsonLimits{.maxValues = kMaxForestJsonValues});
  if (!doc) return Expected<ForestDesc>::failure(doc.errors());
  try {
    return readForestJson(doc.value(), std::string(fileName), resolve);
  } catch (const std::exception& e) {  // allocation failures only: every JSON access is checked
    return Expected<ForestDesc>::failure({LoadError{std::string(fileName), "", std::string("cannot read: ") + e.what()}});
  }
}

Expected<ForestDesc> parseForest(std::string_view text, std::string_view fileName, const std::string& baseDir,
                                 const SpeciesPathRules& rules) {
  return parseForest(text, fileName, fileSpeciesResolver(baseDir, rules));
}

Expected<ForestDesc> loadForestFile(const std::string& path, const SpeciesPathRules& rules) {
  Expected<std::string> text = readTextFile(path, kMaxForestFileBytes);
  if (!text) return Expected<ForestDesc>::failure(text.errors());
  std::string baseDir;
  try {
    baseDir = std::filesystem::path(path).parent_path().string();
  } catch (const std::exception& e) {
    return Expected<ForestDesc>::failure({LoadError{path, "", std::string("invalid path: ") + e.what()}});
  }
  return parseForest(text.value(), path, baseDir, rules);
}

std::string writeForest(const ForestDesc& f) {
  Json top = Json::object();
  top["format"] = kForestFormat;
  top["version"] = kForestVersion;
  top["name"] = f.name;
  top["animation"] = enumName(kAnimationNames, f.animationMode);
  top["camera"] = Json::object({{"target", vec3(f.camera.target)},
                                {"yaw", jsonFromFloat(f.camera.yaw)},
                                {"pitch", jsonFromFloat(f.camera.pitch)},
                                {"distance", jsonFromFloat(f.camera.distance)},
                                {"fovY", jsonFromFloat(f.camera.fovY)}});
  Json species = Json::array();
  for (const SpeciesEntry& e : f.species) {
    Json entry = Json::object({{"id", e.id}});
    if (!e.path.empty()) entry["path"] = e.path;
    else entry["params"] = speciesToJson(e.params, true);
    species.push_back(std::move(entry));
  }
  top["species"] = std::move(species);
  Json trees = Json::array();
  for (const TreeInstance& t : f.trees) {
    assert(t.species < f.species.size());
    trees.push_back(Json::object({{"species", t.species < f.species.size() ? f.species[t.species].id : std::string()},
                                  {"seed", t.seed},
                                  {"position", vec3(t.transform.position)},
                                  {"yaw", jsonFromFloat(t.transform.yaw)},
                                  {"scale", jsonFromFloat(t.transform.scale)}}));
  }
  top["trees"] = std::move(trees);
  Json winds = Json::array();
  for (const WindPrimitive& w : f.winds) {
    Json keys = Json::array();
    for (const TrajectoryKey& k : w.trajectory.keys) keys.push_back(Json::object({{"t", jsonFromFloat(k.time)}, {"center", vec2(k.center)}}));
    Json wind = Json::object({{"name", w.name}, {"kind", enumName(kWindKindNames, w.kind)}});
    visitWindFields(w, [&](const auto& field, const FieldInfo& info) { wind[std::string(info.key)] = tableJson(field); });
    wind["trajectory"] = Json::object({{"interpolation", enumName(kInterpolationNames, w.trajectory.interpolation)},
                                       {"wrap", enumName(kWrapNames, w.trajectory.wrap)},
                                       {std::string(kTrajectorySpeedInfo.key), jsonFromFloat(w.trajectory.speed)},
                                       {"keys", std::move(keys)}});
    winds.push_back(std::move(wind));
  }
  top["winds"] = std::move(winds);
  const GlobalWind& g = f.globalWind;
  Json global = Json::object({{"enabled", g.enabled}});
  visitGlobalWindFields(g, [&](const auto& field, const FieldInfo& info) { global[std::string(info.key)] = tableJson(field); });
  top["globalWind"] = std::move(global);
  return dumpCanonicalJson(top);
}

namespace {

/// Calls v(pointer, value, range, default) for every number of `f` the reader range-checks (readCamera,
/// readTree, readWind, readTrajectory, readGlobalWind: the same ranges), in file order.
template <class Desc, class V>
void visitRangedNumbers(Desc& f, V&& v) {
  const auto each = [&](const std::string& p, auto& value, Range range, const auto& def) {
    if constexpr (std::is_floating_point_v<std::remove_cvref_t<decltype(value)>>) {
      v(p, value, range, static_cast<float>(def));
    } else {
      for (int i = 0; i < static_cast<int>(std::remove_cvref_t<decltype(value)>::length()); ++i) {
        v(jsonPointerIndex(p, static_cast<std::size_t>(i)), value[i], range, static_cast<float>(def[i]));
      }
    }
  };
  const Camera camera{};
  each("/camera/target", f.camera.target, kCoordinate, camera.target);
  each("/camera/yaw", f.camera.yaw, kCoordinate, camera.yaw);
  each("/camera/pitch", f.camera.pitch, Range{-89, 89}, camera.pitch);
  each("/camera/distance", f.camera.distance, Range{kMinCameraDistance, kMaxCoordinate}, camera.distance);
  each("/camera/fovY", f.camera.fovY, Range{5, 120}, camera.fovY);
  const TreeInstance tree{};
  for (std::size_t i = 0; i < f.trees.size(); ++i) {
    const std::string p = jsonPointerIndex("/trees", i);
    auto& t = f.trees[i].transform;
    each(jsonPointerChild(p, "position"), t.position, kCoordinate, tree.transform.position);
    each(jsonPointerChild(p, "yaw"), t.yaw, Range{-kMaxTreeYaw, kMaxTreeYaw}, tree.transform.yaw);
    each(jsonPointerChild(p, "scale"), t.scale, Range{kMinTreeScale, kMaxTreeScale}, tree.transform.scale);
  }
  const WindPrimitive wind{};
  for (std::size_t i = 0; i < f.winds.size(); ++i) {
    const std::string p = jsonPointerIndex("/winds", i);
    auto& w = f.winds[i];
    std::vector<const void*> defaults;  // the table's fields of a default wind, in the order of w's
    visitWindFields(wind, [&](const auto& field, const FieldInfo&) { defaults.push_back(&field); });
    std::size_t k = 0;
    visitWindFields(w, [&](auto& field, const FieldInfo& info) {
      const auto& def = *static_cast<const std::remove_cvref_t<decltype(field)>*>(defaults[k++]);
      each(jsonPointerChild(p, info.key), field, Range{info.min, info.max}, def);
    });
    const std::string tp = jsonPointerChild(p, "trajectory");
    each(jsonPointerChild(tp, kTrajectorySpeedInfo.key), w.trajectory.speed,
         Range{kTrajectorySpeedInfo.min, kTrajectorySpeedInfo.max}, Trajectory{}.speed);
    for (std::size_t j = 0; j < w.trajectory.keys.size(); ++j) {
      const std::string kp = jsonPointerIndex(jsonPointerChild(tp, "keys"), j);
      auto& key = w.trajectory.keys[j];
      each(jsonPointerChild(kp, "t"), key.time, kCoordinate, 0.0f);
      each(jsonPointerChild(kp, "center"), key.center, kCoordinate, glm::vec2(0.0f));
    }
  }
  const GlobalWind global{};
  std::vector<const void*> defaults;
  visitGlobalWindFields(global, [&](const auto& field, const FieldInfo&) { defaults.push_back(&field); });
  std::size_t k = 0;
  visitGlobalWindFields(f.globalWind, [&](auto& field, const FieldInfo& info) {
    const auto& def = *static_cast<const std::remove_cvref_t<decltype(field)>*>(defaults[k++]);
    each(jsonPointerChild("/globalWind", info.key), field, Range{info.min, info.max}, def);
  });
}

bool inRange(float v, Range range) {
  const auto lo = static_cast<float>(range.lo);
  const auto hi = static_cast<float>(range.hi);
  return (range.lowOpen ? v > lo : v >= lo) && v <= hi;
}

}  // namespace

std::vector<LoadError> forestValueProblems(const ForestDesc& forest, const std::string& fileName) {
  std::vector<LoadError> out;
  visitRangedNumbers(forest, [&](const std::string& p, const float& v, Range range, float) {
    if (inRange(v, range)) return;
    out.push_back(LoadError{fileName, p, "must be in " + std::string(range.lowOpen ? "(" : "[") + formatDouble(range.lo) + ", " +
                                             formatDouble(range.hi) + "], got " + formatFloat(v)});
  });
  return out;
}

ForestDesc withForestValuesInRange(ForestDesc forest) {
  visitRangedNumbers(forest, [&](const std::string&, float& v, Range range, float def) {
    if (!inRange(v, range)) v = inRange(def, range) ? def : std::clamp(def, static_cast<float>(range.lo), static_cast<float>(range.hi));
  });
  // A key time replaced out of order would break the trajectory: keys keep increasing times.
  for (WindPrimitive& w : forest.winds) {
    for (std::size_t j = 1; j < w.trajectory.keys.size(); ++j) {
      float& t = w.trajectory.keys[j].time;
      const float before = w.trajectory.keys[j - 1].time;
      if (!(t > before)) t = std::nextafter(before, std::numeric_limits<float>::infinity()) + 1.0f;
    }
  }
  return forest;
}

}  // namespace seedwood::core
