#include "widgets/wind_editor.h"

#include <algorithm>
#include <cstdio>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "wind/trajectory.h"

namespace seedwood::widgets {
namespace {

void tooltip(const char* text) {
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
}

EditResult slider(const char* label, float& v, float lo, float hi, const char* format, const char* help) {
  const bool c = ImGui::SliderFloat(label, &v, lo, hi, format, ImGuiSliderFlags_AlwaysClamp);
  const EditResult r = lastItemResult(c);
  tooltip(help);
  return r;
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
  ImGui::PushItemWidth(-ImGui::GetFontSize() * 7.0f);

  bool c = ImGui::InputText("Name", &wind.name);
  if (c && wind.name.size() > 64) wind.name.resize(64);
  r |= lastItemResult(c);
  const char* kinds[] = {"Disk (paper)", "Whirlwind", "Blast"};
  r |= combo("Kind", wind.kind, kinds, 3);
  tooltip("Disk: one force vector over the disk (the paper's primitive).\n"
          "Whirlwind: tangent to circles around the centre. Blast: away from the centre.");
  r |= slider("Radius (m)", wind.radius, 0.5f, 200.0f, "%.1f", "Radius of the disk of influence.");
  c = ImGui::DragFloat3("Force", &wind.force.x, 0.01f, -50.0f, 50.0f, "%.2f");
  r |= lastItemResult(c);
  tooltip("Force vector F (model units). Whirlwind and blast use its x as the strength.");
  r |= slider("Pulsation (rad/s)", wind.pulsation, 0.0f, 20.0f, "%.2f", "Angular frequency w of F sin(wt + phase).");
  r |= slider("Phase (rad)", wind.phase, 0.0f, 6.2832f, "%.2f", "Phase of the sinusoid.");

  if (ImGui::TreeNodeEx("Default-mode terms", ImGuiTreeNodeFlags_DefaultOpen)) {
    r |= slider("Edge softness", wind.edgeSoftness, 0.0f, 1.0f, "%.2f", "Fraction of the radius over which the force fades out.");
    r |= slider("Mean gust", wind.mean, -1.0f, 1.0f, "%.2f", "Mean part a0 of the travelling gust.");
    r |= slider("Turbulence", wind.turbulence, 0.0f, 2.0f, "%.2f", "Perlin turbulence, fraction of the force.");
    ImGui::TreePop();
  }

  core::Trajectory& path = wind.trajectory;
  if (ImGui::TreeNodeEx("Trajectory", ImGuiTreeNodeFlags_DefaultOpen)) {
    const char* interpolations[] = {"Linear", "Catmull-Rom"};
    r |= combo("Interpolation", path.interpolation, interpolations, 2);
    const char* wraps[] = {"Clamp", "Loop"};
    r |= combo("Wrap", path.wrap, wraps, 2);
    r |= slider("Speed", path.speed, 0.0f, 10.0f, "%.2fx", "Playback rate of the path.");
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
  ImGui::PushItemWidth(-ImGui::GetFontSize() * 7.0f);
  const bool on = ImGui::Checkbox("Enabled", &wind.enabled);
  r |= EditResult{on, on};
  const bool c = ImGui::DragFloat3("Force", &wind.force.x, 0.01f, -50.0f, 50.0f, "%.2f");
  r |= lastItemResult(c);
  r |= slider("Gusts", wind.gustAmplitude, 0.0f, 2.0f, "%.2f", "Gust amplitude, fraction of the force.");
  r |= slider("Gust pulsation", wind.gustPulsation, 0.0f, 10.0f, "%.2f", "rad/s");
  r |= slider("Turbulence", wind.turbulence, 0.0f, 2.0f, "%.2f", "Perlin turbulence, fraction of the force.");
  ImGui::PopItemWidth();
  return r;
}

void appendTrajectoryKey(core::Trajectory& path, glm::vec2 center) {
  const float t = path.keys.empty() ? 0.0f : path.keys.back().time + 5.0f;
  path.keys.push_back(core::TrajectoryKey{t, center});
}

}  // namespace seedwood::widgets
