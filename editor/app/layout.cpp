#include <algorithm>
#include <cmath>

#include "app/panels.h"

namespace seedwood::editor {

PanelLayout computeLayout(ImVec2 display, const PanelVisibility& visible, float fontSize) {
  PanelLayout l;
  const float menu = fontSize + 2.0f * ImGui::GetStyle().FramePadding.y;
  const float status = fontSize + 10.0f;
  const float timeline = visible.timeline ? fontSize * 2.0f + 26.0f : 0.0f;
  const float side = std::clamp(display.x * 0.21f, std::min(fontSize * 17.0f, display.x * 0.25f), fontSize * 26.0f);
  const float left = (visible.outliner || visible.species) ? side : 0.0f;
  const float right = visible.inspector ? side : 0.0f;
  const float top = menu, bottom = display.y - status;

  l.menuBar = ImVec2(display.x, menu);
  l.leftPos = ImVec2(0, top);
  l.leftSize = ImVec2(left, bottom - top);
  l.outlinerHeight = visible.species ? (visible.outliner ? std::round(l.leftSize.y * 0.40f) : 0.0f) : l.leftSize.y;
  l.rightPos = ImVec2(display.x - right, top);
  l.rightSize = ImVec2(right, bottom - top);
  l.timelinePos = ImVec2(left, bottom - timeline);
  l.timelineSize = ImVec2(display.x - left - right, timeline);
  l.centrePos = ImVec2(left, top);
  l.centreSize = ImVec2(display.x - left - right, bottom - timeline - top);
  const float mapSide = std::clamp(std::min(l.centreSize.x, l.centreSize.y) * 0.42f, fontSize * 12.0f, fontSize * 26.0f);
  l.mapSize = ImVec2(mapSide * 1.15f, mapSide);
  l.mapPos = ImVec2(l.centrePos.x + l.centreSize.x - l.mapSize.x - 8.0f,
                    l.centrePos.y + l.centreSize.y - l.mapSize.y - 8.0f);
  l.statusPos = ImVec2(0, bottom);
  l.statusSize = ImVec2(display.x, status);
  return l;
}

}  // namespace seedwood::editor

namespace seedwood::editor {

bool beginPanel(const char* name, ImVec2 pos, ImVec2 size, ImGuiWindowFlags extra, bool floating) {
  ImGui::SetNextWindowPos(pos, ImGuiCond_Always);
  ImGui::SetNextWindowSize(size, ImGuiCond_Always);
  // Docked panels stay at the back (ImGui also creates such windows behind the others); a floating one
  // (the map over the viewport) keeps normal ordering so it stays in front of them.
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                 ImGuiWindowFlags_NoSavedSettings |
                                 (floating ? 0 : ImGuiWindowFlags_NoBringToFrontOnFocus) | extra;
  return ImGui::Begin(name, nullptr, flags);
}

}  // namespace seedwood::editor
