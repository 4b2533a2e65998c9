#include <algorithm>

#include <imgui.h>

#include "app/panels.h"
#include "app/script/tracked_items.h"

namespace seedwood::editor {

void drawTimeline(App& app, const PanelLayout& layout) {
  if (beginPanel("Timeline", layout.timeline.pos, layout.timeline.size,
                 ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar)) {
    Clock& c = app.clock;
    const float button = ImGui::GetFontSize() * 4.5f;
    ImGui::SetCursorPosY(ImGui::GetCursorPosY() + 2.0f);
    if (c.playing) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyle().Colors[ImGuiCol_SliderGrab]);
    if (tracked::Button(c.playing ? "Pause" : "Play", ImVec2(button, 0))) c.playing = !c.playing;
    if (c.playing) ImGui::PopStyleColor();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Play / pause the wind (Space)");
    ImGui::SameLine();
    if (tracked::Button("|<", ImVec2(ImGui::GetFrameHeight() * 1.3f, 0))) c.time = 0;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Back to t = 0");
    // The scrub takes what the other controls leave; on a narrow viewport it has a row of its own.
    const ImGuiStyle& style = ImGui::GetStyle();
    const float speedW = ImGui::GetFontSize() * 6.5f, endW = ImGui::GetFontSize() * 5.0f;
    const float loopW = ImGui::GetFrameHeight() + style.ItemInnerSpacing.x + ImGui::CalcTextSize("Loop").x;
    const float right = speedW + endW + loopW + 3.0f * style.ItemSpacing.x;
    float t = static_cast<float>(c.time);
    if (layout.timelineRows == 1) {
      ImGui::SameLine();
      ImGui::SetNextItemWidth(std::max(ImGui::GetContentRegionAvail().x - right, 60.0f));
      if (ImGui::SliderFloat("##time", &t, 0.0f, c.duration, "t = %.2f s")) c.time = t;
      registerItem("##time");
    }
    sameLineOrWrap(speedW);
    ImGui::SetNextItemWidth(speedW);
    ImGui::DragFloat("##speed", &c.speed, 0.01f, 0.0f, 8.0f, "speed %.2fx", ImGuiSliderFlags_AlwaysClamp);
    registerItem("##speed");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Simulated seconds per second");
    sameLineOrWrap(endW);
    ImGui::SetNextItemWidth(endW);
    ImGui::DragFloat("##duration", &c.duration, 0.1f, 1.0f, 3600.0f, "end %.0f s", ImGuiSliderFlags_AlwaysClamp);
    registerItem("##duration");
    sameLineOrWrap(loopW);
    tracked::Checkbox("Loop", &c.loop);
    if (layout.timelineRows > 1) {
      ImGui::SetNextItemWidth(-1.0f);
      if (ImGui::SliderFloat("##time", &t, 0.0f, c.duration, "t = %.2f s")) c.time = t;
      registerItem("##time");
    }
  }
  ImGui::End();
}

}  // namespace seedwood::editor
