#include "widgets/species_panel.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <string_view>
#include <type_traits>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "math/rng.h"
#include "species/param_table.h"
#include "widgets/field_pointer.h"
#include "widgets/param_slider.h"
#include "widgets/randomize_species.h"
#include "widgets/reset_species.h"
#include "widgets/ui_probe.h"

namespace seedwood::widgets {
namespace {

const ImVec4 kErrorColor{0.95f, 0.42f, 0.36f, 1.0f};
const ImVec4 kLockColor{0.96f, 0.78f, 0.36f, 1.0f};

/// Text of a field's default value, for the reset menu item.
std::string defaultText(float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", static_cast<double>(v));
  return buf;
}
std::string defaultText(bool v) { return v ? "on" : "off"; }
std::string defaultText(const core::Color& c) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f, %.2f, %.2f", static_cast<double>(c.r), static_cast<double>(c.g),
                static_cast<double>(c.b));
  return buf;
}
std::string defaultText(const std::string& s) { return "\"" + s + "\""; }

void helpTooltip(const core::FieldInfo& info, const core::Problem* problem, bool locked) {
  if (!ImGui::IsItemHovered()) return;
  ImGui::BeginTooltip();
  ImGui::PushTextWrapPos(ImGui::GetFontSize() * 24.0f);
  ImGui::TextUnformatted(info.help.data(), info.help.data() + info.help.size());
  ImGui::PopTextWrapPos();
  const std::string unit(info.unit);
  if (info.group.empty()) {
    ImGui::TextDisabled("key \"%s\"", std::string(info.key).c_str());
  } else {
    ImGui::TextDisabled("%s  slider [%g, %g]%s, typed [%g, %g]  key \"%s\"", unit.c_str(), info.uiMin, info.uiMax,
                        info.scale == core::FieldScale::Log ? " log" : "", info.min, info.max,
                        std::string(info.key).c_str());
    ImGui::TextDisabled("Ctrl+click: type a value; Shift+drag: fine; right-click: reset, lock");
  }
  if (locked) ImGui::TextColored(kLockColor, "Locked: Randomize leaves it alone");
  if (problem != nullptr) ImGui::TextColored(kErrorColor, "%s", problem->message.c_str());
  ImGui::EndTooltip();
}

std::string labelOf(const core::FieldInfo& info, bool locked) {
  std::string label(info.label);
  if (!info.unit.empty() && info.unit != "rgb") label += " (" + std::string(info.unit) + ")";
  if (locked) label += " [L]";
  return label + "###" + std::string(info.group) + std::string(info.key);
}

/// Edits one table field; the overloads match the field types the table uses.
struct FieldEditor {
  EditResult result;
  std::string_view group;  // draw only this group's fields ("" = top level)
  int level = 0;           // index of the level drawn, for "level" fields
  std::span<const core::Problem> problems;
  SpeciesPanelState* state = nullptr;
  core::SpeciesParams* species = nullptr;
  const core::Problem* problem = nullptr;  // of the field being drawn
  bool locked = false;                     // the field being drawn

  bool skip(const core::FieldInfo& info) {
    if (info.group != group) return true;
    problem = nullptr;
    const std::string pointer = fieldPointer(info, level);
    for (const core::Problem& p : problems) {
      if (p.pointer == pointer) problem = &p;
    }
    locked = state != nullptr && state->locks.locked(pointer, sectionPointer(info, level));
    if (problem != nullptr) ImGui::PushStyleColor(ImGuiCol_FrameBg, ImVec4(0.45f, 0.12f, 0.10f, 1.0f));
    return false;
  }
  template <class T>
  void done(const core::FieldInfo& info, const T& defaultValue) {
    if (problem != nullptr) ImGui::PopStyleColor();
    probeLastItem("field:" + fieldPointer(info, level));
    helpTooltip(info, problem, locked);
    if (state == nullptr || info.group.empty()) return;
    const std::string pointer = fieldPointer(info, level);
    if (!ImGui::BeginPopupContextItem(pointer.c_str())) return;
    if (ImGui::MenuItem(("Reset to default (" + defaultText(defaultValue) + ")").c_str())) {
      const bool c = resetSpeciesFields(*species, pointer);
      result |= EditResult{c, c};
    }
    probeLastItem("menu:reset");
    const bool own = state->locks.has(pointer);
    if (ImGui::MenuItem("Lock against Randomize", nullptr, own)) state->locks.toggle(pointer);
    probeLastItem("menu:lock");
    ImGui::EndPopup();
  }

  void operator()(float& v, const core::FieldInfo& info) {
    if (skip(info)) return;
    result |= paramSlider(labelOf(info, locked).c_str(), v, info);
    done(info, defaultOf(info, v));
  }
  void operator()(bool& v, const core::FieldInfo& info) {
    if (skip(info)) return;
    const bool c = ImGui::Checkbox(labelOf(info, locked).c_str(), &v);
    result |= EditResult{c, c};
    done(info, defaultOf(info, v));
  }
  void operator()(core::Color& v, const core::FieldInfo& info) {
    if (skip(info)) return;
    float rgb[3] = {v.r, v.g, v.b};
    const bool c = ImGui::ColorEdit3(labelOf(info, locked).c_str(), rgb, ImGuiColorEditFlags_Float);
    if (c) v = {std::clamp(rgb[0], 0.0f, 1.0f), std::clamp(rgb[1], 0.0f, 1.0f), std::clamp(rgb[2], 0.0f, 1.0f)};
    result |= lastItemResult(c);
    done(info, defaultOf(info, v));
  }
  void operator()(std::string& v, const core::FieldInfo& info) {
    if (skip(info)) return;
    const bool c = ImGui::InputText(labelOf(info, locked).c_str(), &v);
    if (c && v.size() > static_cast<size_t>(info.max)) v.resize(static_cast<size_t>(info.max));
    result |= lastItemResult(c);
    done(info, defaultOf(info, v));
  }

  /// The default of the field `info` names, of the same type as `like`.
  template <class T>
  T defaultOf(const core::FieldInfo& info, const T& like) const {
    T out = like;
    const auto pick = [&](const auto& field, const core::FieldInfo& i) {
      if constexpr (std::is_same_v<std::remove_cvref_t<decltype(field)>, T>) {
        if (i.group == info.group && i.key == info.key) out = field;
      }
    };
    if (info.group == "level") {
      const core::LevelParams defaults;
      core::visitLevelFields(defaults, pick);
    } else {
      const core::SpeciesParams defaults;
      core::visitSpeciesFields(defaults, pick);
    }
    return out;
  }
};

/// The right-click menu of a section header: reset, lock, randomize the section.
EditResult sectionMenu(core::SpeciesParams& species, SpeciesPanelState* state, const std::string& section) {
  EditResult r;
  if (state == nullptr || !ImGui::BeginPopupContextItem(section.c_str())) return r;
  if (ImGui::MenuItem("Reset section to defaults")) {
    const bool c = resetSpeciesFields(species, section);
    r |= EditResult{c, c};
  }
  probeLastItem("menu:reset-section");
  if (ImGui::MenuItem("Randomize section")) {
    const core::SpeciesParams before = species;
    randomizeSpecies(species, state->locks, core::deriveSeed(0x5EED, ++state->randomizeCount), section);
    const bool c = !(species == before);
    r |= EditResult{c, c};
  }
  probeLastItem("menu:randomize-section");
  if (ImGui::MenuItem("Lock section against Randomize", nullptr, state->locks.has(section))) {
    state->locks.toggle(section);
  }
  probeLastItem("menu:lock-section");
  ImGui::EndPopup();
  return r;
}

bool sectionHeader(const char* title, const std::string& section, const SpeciesPanelState* state,
                   ImGuiTreeNodeFlags flags) {
  const bool locked = state != nullptr && state->locks.has(section);
  const std::string label = std::string(title) + (locked ? "  [locked]" : "") + "###" + section;
  const bool open = ImGui::CollapsingHeader(label.c_str(), flags);
  probeLastItem("section:" + section);
  if (ImGui::IsItemHovered() && state != nullptr) ImGui::SetTooltip("Right-click: reset, randomize or lock the section");
  return open;
}

}  // namespace

EditResult drawSpeciesPanel(core::SpeciesParams& species, std::span<const core::Problem> problems,
                            SpeciesPanelState* state) {
  EditResult result;
  for (const core::Problem& p : problems) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(kErrorColor, "%s: %s", p.pointer.c_str(), p.message.c_str());
    ImGui::PopTextWrapPos();
  }
  if (!problems.empty()) ImGui::Separator();
  // Fields get what 9 em of labels leave, but never less than half the panel (a narrow panel at UI scale 2
  // clips the labels instead of squeezing the fields to nothing).
  const float avail = ImGui::GetContentRegionAvail().x;
  ImGui::PushItemWidth(std::max(avail - ImGui::GetFontSize() * 9.0f, avail * 0.5f));
  const std::pair<const char*, std::string_view> groups[] = {
      {nullptr, ""}, {"Trunk", "trunk"}, {"Noise", "noise"}, {"Leaves", "leaves"}, {"Bark", "bark"}};
  for (const auto& [title, group] : groups) {
    if (title != nullptr) {
      const std::string section = "/" + std::string(group);
      const bool open = sectionHeader(title, section, state, ImGuiTreeNodeFlags_DefaultOpen);
      result |= sectionMenu(species, state, section);
      if (!open) continue;
    }
    FieldEditor editor{{}, group, 0, problems, state, &species};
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
    const std::string section = "/levels/" + std::to_string(l);
    const bool open = sectionHeader(title, section, state, l == 0 ? ImGuiTreeNodeFlags_DefaultOpen : 0);
    result |= sectionMenu(species, state, section);
    if (!open) continue;
    ImGui::PushID(l);
    FieldEditor editor{{}, "level", l, problems, state, &species};
    core::visitLevelFields(species.level[l], editor);
    result |= editor.result;
    ImGui::PopID();
  }
  // The physical response: how this species' trees answer wind and grabs (no effect on the shape).
  {
    const std::string section = "/" + std::string(core::kPhysicsGroup);
    const bool open = sectionHeader("Physics", section, state, ImGuiTreeNodeFlags_DefaultOpen);
    result |= sectionMenu(species, state, section);
    if (open) {
      FieldEditor editor{{}, core::kPhysicsGroup, 0, problems, state, &species};
      core::visitSpeciesFields(species, editor);
      result |= editor.result;
    }
  }
  ImGui::PopItemWidth();
  return result;
}

}  // namespace seedwood::widgets
