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

void helpTooltip(const core::FieldInfo& info) {
  if (!ImGui::IsItemHovered()) return;
  ImGui::BeginTooltip();
  ImGui::TextUnformatted(info.help.data(), info.help.data() + info.help.size());
  ImGui::TextDisabled("%s  [%g, %g]", std::string(info.unit).c_str(), info.min, info.max);
  ImGui::EndTooltip();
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

  bool skip(const core::FieldInfo& info) const { return info.group != group; }

  void operator()(float& v, const core::FieldInfo& info) {
    if (skip(info)) return;
    const bool c = ImGui::SliderFloat(labelOf(info).c_str(), &v, static_cast<float>(info.min),
                                      static_cast<float>(info.max), "%.3g", ImGuiSliderFlags_AlwaysClamp);
    result |= lastItemResult(c);
    helpTooltip(info);
  }
  void operator()(bool& v, const core::FieldInfo& info) {
    if (skip(info)) return;
    const bool c = ImGui::Checkbox(labelOf(info).c_str(), &v);
    result |= EditResult{c, c};
    helpTooltip(info);
  }
  void operator()(core::Color& v, const core::FieldInfo& info) {
    if (skip(info)) return;
    float rgb[3] = {v.r, v.g, v.b};
    const bool c = ImGui::ColorEdit3(labelOf(info).c_str(), rgb, ImGuiColorEditFlags_Float);
    if (c) v = {rgb[0], rgb[1], rgb[2]};
    result |= lastItemResult(c);
    helpTooltip(info);
  }
  void operator()(std::string& v, const core::FieldInfo& info) {
    if (skip(info)) return;
    const bool c = ImGui::InputText(labelOf(info).c_str(), &v);
    if (c && v.size() > static_cast<size_t>(info.max)) v.resize(static_cast<size_t>(info.max));
    result |= lastItemResult(c);
    helpTooltip(info);
  }
};

}  // namespace

EditResult drawSpeciesPanel(core::SpeciesParams& species) {
  EditResult result;
  ImGui::PushItemWidth(-150.0f);
  const std::pair<const char*, std::string_view> groups[] = {
      {nullptr, ""}, {"Trunk", "trunk"}, {"Noise", "noise"}, {"Leaves", "leaves"}, {"Bark", "bark"}};
  for (const auto& [title, group] : groups) {
    if (title != nullptr && !ImGui::CollapsingHeader(title, ImGuiTreeNodeFlags_DefaultOpen)) continue;
    FieldEditor editor{{}, group};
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
    if (!ImGui::CollapsingHeader(title)) continue;
    ImGui::PushID(l);
    FieldEditor editor{{}, "level"};
    core::visitLevelFields(species.level[l], editor);
    result |= editor.result;
    ImGui::PopID();
  }
  ImGui::PopItemWidth();
  return result;
}

}  // namespace seedwood::widgets
