#include "widgets/wind_editor.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <string_view>
#include <type_traits>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "io/wind_field_table.h"
#include "widgets/param_slider.h"
#include "widgets/ui_probe.h"
#include "wind/trajectory.h"

namespace seedwood::widgets {
namespace {

void tooltip(const char* text) {
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
}

/// The label of a table number: "Radius (m)".
std::string labelOf(const core::FieldInfo& info) {
  return info.unit.empty() ? std::string(info.label) : std::string(info.label) + " (" + std::string(info.unit) + ")";
}

/// Draws the number `key` of a wind field table (core/io/wind_field_table.h): a slider over its soft range
/// (Ctrl+click types any value of the loader's range; a value outside the slider is kept as it is), or for
/// a vector a drag clamped to the loader's range.
template <class W, class Visit>
EditResult tableField(W& w, std::string_view key, Visit visit) {
  EditResult r;
  visit(w, [&](auto& field, const core::FieldInfo& info) {
    if (info.key != key) return;
    const std::string label = labelOf(info);
    if constexpr (std::is_same_v<std::remove_cvref_t<decltype(field)>, glm::vec3>) {
      const bool c = ImGui::DragFloat3(label.c_str(), &field.x, 0.01f, static_cast<float>(info.min), static_cast<float>(info.max),
                                       "%.2f", ImGuiSliderFlags_AlwaysClamp);
      r |= lastItemResult(c);
    } else {
      r |= paramSlider(label.c_str(), field, info);
    }
    probeLastItem("wind:" + std::string(info.key));
    tooltip(std::string(info.help).c_str());
  });
  return r;
}

EditResult windField(core::WindPrimitive& w, std::string_view key) {
  return tableField(w, key, [](auto& x, auto&& v) { core::visitWindFields(x, v); });
}

EditResult globalField(core::GlobalWind& g, std::string_view key) {
  return tableField(g, key, [](auto& x, auto&& v) { core::visitGlobalWindFields(x, v); });
}

template <class E>
EditResult combo(const char* label, E& value, const char* const* names, int count) {
  int i = static_cast<int>(value);
  const bool c = ImGui::Combo(label, &i, names, count);
  if (c) value = static_cast<E>(i);
  return EditResult{c, c};
}

}  // namespace

WindEditResult drawWindEditor(core::WindPrimitive& wind, double time) {
  WindEditResult out;
  EditResult& r = out.edit;
  ImGui::PushItemWidth(std::max(ImGui::GetContentRegionAvail().x - ImGui::GetFontSize() * 7.0f,
                                ImGui::GetContentRegionAvail().x * 0.55f));  // never squeezed to nothing

  bool c = ImGui::InputText("Name", &wind.name);
  if (c && wind.name.size() > 64) wind.name.resize(64);
  r |= lastItemResult(c);
  const char* kinds[] = {"Disk (paper)", "Whirlwind", "Blast"};
  r |= combo("Kind", wind.kind, kinds, 3);
  tooltip("Disk: one force vector over the disk (the paper's primitive).\n"
          "Whirlwind: tangent to circles around the centre. Blast: away from the centre.");
  for (const char* key : {"radius", "force", "pulsation", "phase"}) r |= windField(wind, key);

  if (ImGui::TreeNodeEx("Default-mode terms", ImGuiTreeNodeFlags_DefaultOpen)) {
    for (const char* key : {"edgeSoftness", "mean", "turbulence"}) r |= windField(wind, key);
    ImGui::TreePop();
  }

  core::Trajectory& path = wind.trajectory;
  if (ImGui::TreeNodeEx("Trajectory", ImGuiTreeNodeFlags_DefaultOpen)) {
    const char* interpolations[] = {"Linear", "Catmull-Rom"};
    r |= combo("Interpolation", path.interpolation, interpolations, 2);
    const char* wraps[] = {"Clamp", "Loop"};
    r |= combo("Wrap", path.wrap, wraps, 2);
    r |= paramSlider(labelOf(core::kTrajectorySpeedInfo).c_str(), path.speed, core::kTrajectorySpeedInfo);
    tooltip(std::string(core::kTrajectorySpeedInfo.help).c_str());
    const glm::vec2 now = core::trajectoryCenter(path, time);
    ImGui::TextDisabled("Centre now: (%.1f, %.1f) m", static_cast<double>(now.x), static_cast<double>(now.y));

    const ImGuiTableFlags flags = ImGuiTableFlags_BordersInnerH | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp;
    if (ImGui::BeginTable("keys", 3, flags)) {
      ImGui::TableSetupColumn("t (s)", ImGuiTableColumnFlags_WidthStretch, 1.0f);
      ImGui::TableSetupColumn("centre (m)", ImGuiTableColumnFlags_WidthStretch, 2.0f);
      ImGui::TableSetupColumn("", ImGuiTableColumnFlags_WidthFixed, ImGui::GetFrameHeight());
      ImGui::TableHeadersRow();
      for (size_t k = 0; k < path.keys.size(); ++k) {
        core::TrajectoryKey& key = path.keys[k];
        ImGui::PushID(static_cast<int>(k));
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::SetNextItemWidth(-1.0f);
        const float lo = k > 0 ? path.keys[k - 1].time : 0.0f;
        const float hi = k + 1 < path.keys.size() ? path.keys[k + 1].time : 1e5f;
        c = ImGui::DragFloat("##t", &key.time, 0.05f, lo, hi, "%.2f", ImGuiSliderFlags_AlwaysClamp);
        r |= lastItemResult(c);
        ImGui::TableNextColumn();
        ImGui::SetNextItemWidth(-1.0f);
        c = ImGui::DragFloat2("##c", &key.center.x, 0.1f, -1e5f, 1e5f, "%.1f");
        r |= lastItemResult(c);
        ImGui::TableNextColumn();
        if (ImGui::SmallButton("x")) out.removeKey = static_cast<int>(k);
        tooltip("Remove this key");
        ImGui::PopID();
      }
      ImGui::EndTable();
    }
    if (ImGui::Button("+ Add key")) out.addKey = true;
    tooltip("Append a key 5 s after the last one (drag it on the map).");
    ImGui::TreePop();
  }
  ImGui::PopItemWidth();
  return out;
}

EditResult drawGlobalWindEditor(core::GlobalWind& wind) {
  EditResult r;
  ImGui::PushItemWidth(std::max(ImGui::GetContentRegionAvail().x - ImGui::GetFontSize() * 7.0f,
                                ImGui::GetContentRegionAvail().x * 0.55f));  // never squeezed to nothing
  const bool on = ImGui::Checkbox("Enabled", &wind.enabled);
  r |= EditResult{on, on};
  for (const char* key : {"force", "gustAmplitude", "gustPulsation", "turbulence"}) r |= globalField(wind, key);
  ImGui::PopItemWidth();
  return r;
}

void appendTrajectoryKey(core::Trajectory& path, glm::vec2 center) {
  const float t = path.keys.empty() ? 0.0f : path.keys.back().time + 5.0f;
  path.keys.push_back(core::TrajectoryKey{t, center});
}

}  // namespace seedwood::widgets
