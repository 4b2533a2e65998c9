#include "widgets/species_panel.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <string_view>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "species/param_table.h"

namespace seedwood::widgets {
namespace {

const ImVec4 kErrorColor{0.95f, 0.42f, 0.36f, 1.0f};

void helpTooltip(const core::FieldInfo& info, const core::Problem* problem) {
  if (!ImGui::IsItemHovered()) return;
  ImGui::BeginTooltip();
  ImGui::PushTextWrapPos(ImGui::GetFontSize() * 24.0f);
  ImGui::TextUnformatted(info.help.data(), info.help.data() + info.help.size());
  ImGui::PopTextWrapPos();
  ImGui::TextDisabled("%s  [%g, %g]  key \"%s\"", std::string(info.unit).c_str(), info.min, info.max,
                      std::string(info.key).c_str());
  if (problem != nullptr) ImGui::TextColored(kErrorColor, "%s", problem->message.c_str());
  ImGui::EndTooltip();
}

/// The JSON pointer of a field in the species file layout (as validateSpecies names them).
std::string pointerOf(const core::FieldInfo& info, int level) {
  if (info.group.empty()) return "/" + std::string(info.key);
  if (info.group == "level") return "/levels/" + std::to_string(level) + "/" + std::string(info.key);
  return "/" + std::string(info.group) + "/" + std::string(info.key);
}

std::string labelOf(const core::FieldInfo& info) {
  std::string label(info.label);
  if (!info.unit.empty() && info.unit != "rgb") label += " (" + std::string(info.unit) + ")";
  return label + "##" + std::string(info.group) + std::string(info.key);
}

/// Edits one table field; the overloads match the field types the table uses.
struct FieldEditor {
  EditResult result;
  std::string_view group;  // draw only this group's fields ("" = top level)
  int level = 0;           // index of the level drawn, for "level" fields
  std::span<const core::Problem> problems;
  const core::Problem* problem = nullptr;  // of the field being drawn

  bool skip(const core::FieldInfo& info) {
    if (info.group != group) return true;
    problem = nullptr;
    const std::string pointer = pointerOf(info, level);
    for (const core::Problem& p : problems) {
      if (p.pointer == pointer) problem = &p;
    }
    if (problem != nullptr) ImGui::PushStyleColor(ImGuiCol_FrameBg, ImVec4(0.45f, 0.12f, 0.10f, 1.0f));
    return false;
  }
  void done(const core::FieldInfo& info) {
    if (problem != nullptr) ImGui::PopStyleColor();
    helpTooltip(info, problem);
  }

  void operator()(float& v, const core::FieldInfo& info) {
    if (skip(info)) return;
    const bool c = ImGui::SliderFloat(labelOf(info).c_str(), &v, static_cast<float>(info.min),
                                      static_cast<float>(info.max), "%.3g", ImGuiSliderFlags_AlwaysClamp);
    result |= lastItemResult(c);
    done(info);
  }
  void operator()(bool& v, const core::FieldInfo& info) {
    if (skip(info)) return;
    const bool c = ImGui::Checkbox(labelOf(info).c_str(), &v);
    result |= EditResult{c, c};
    done(info);
  }
  void operator()(core::Color& v, const core::FieldInfo& info) {
    if (skip(info)) return;
    float rgb[3] = {v.r, v.g, v.b};
    const bool c = ImGui::ColorEdit3(labelOf(info).c_str(), rgb, ImGuiColorEditFlags_Float);
    if (c) v = {rgb[0], rgb[1], rgb[2]};
    result |= lastItemResult(c);
    done(info);
  }
  void operator()(std::string& v, const core::FieldInfo& info) {
    if (skip(info)) return;
    const bool c = ImGui::InputText(labelOf(info).c_str(), &v);
    if (c && v.size() > static_cast<size_t>(info.max)) v.resize(static_cast<size_t>(info.max));
    result |= lastItemResult(c);
    done(info);
  }
};

}  // namespace

EditResult drawSpeciesPanel(core::SpeciesParams& species, std::span<const core::Problem> problems) {
  EditResult result;
  for (const core::Problem& p : problems) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(kErrorColor, "%s: %s", p.pointer.c_str(), p.message.c_str());
    ImGui::PopTextWrapPos();
  }
  if (!problems.empty()) ImGui::Separator();
  ImGui::PushItemWidth(-ImGui::GetFontSize() * 9.0f);
  const std::pair<const char*, std::string_view> groups[] = {
      {nullptr, ""}, {"Trunk", "trunk"}, {"Noise", "noise"}, {"Leaves", "leaves"}, {"Bark", "bark"}};
  for (const auto& [title, group] : groups) {
    if (title != nullptr && !ImGui::CollapsingHeader(title, ImGuiTreeNodeFlags_DefaultOpen)) continue;
    FieldEditor editor{{}, group, 0, problems};
    core::visitSpeciesFields(species, editor);
    result |= editor.result;
    if (group == "trunk") {
      int levels = species.levels;
      const bool c = ImGui::SliderInt("Levels##levels", &levels, 0, core::kMaxLevels);
      if (c) species.levels = std::clamp(levels, 0, core::kMaxLevels);
      result |= lastItemResult(c);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("Recursion depth below the trunk.");
    }
  }
  for (int l = 0; l < species.levels; ++l) {
    char title[32];
    std::snprintf(title, sizeof title, "Level %d", l + 1);
    if (!ImGui::CollapsingHeader(title, l == 0 ? ImGuiTreeNodeFlags_DefaultOpen : 0)) continue;
    ImGui::PushID(l);
    FieldEditor editor{{}, "level", l, problems};
    core::visitLevelFields(species.level[l], editor);
    result |= editor.result;
    ImGui::PopID();
  }
  ImGui::PopItemWidth();
  return result;
}

}  // namespace seedwood::widgets
