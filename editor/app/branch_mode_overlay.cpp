#include "app/branch_mode_overlay.h"

#include <algorithm>
#include <cstdio>

#include <imgui.h>

#include "animation/animate_tree.h"

namespace seedwood::editor {

int legendIndex(core::BranchMode m) {
  switch (m) {
    case core::BranchMode::Physical: return 0;
    case core::BranchMode::Blending: return 1;
    case core::BranchMode::Procedural: return 2;
    case core::BranchMode::Fixed: return 3;
  }
  return 3;
}

uint32_t modeColor(int i) {
  constexpr uint32_t kColors[kBranchModes] = {IM_COL32(240, 70, 55, 255), IM_COL32(250, 170, 40, 255),
                                              IM_COL32(95, 215, 90, 255), IM_COL32(140, 160, 190, 255)};
  return kColors[std::clamp(i, 0, kBranchModes - 1)];
}

void appendModeSegments(const core::Forest& forest, core::TreeId t, std::vector<ModeSegment>& out) {
  if (t.value >= forest.treeCount()) return;
  const core::Skeleton& s = forest.skeleton(t);
  const auto frames = forest.frames(t);
  const float scale = forest.scale(t);
  for (size_t b = 0; b < s.branches.size() && b < frames.size(); ++b) {
    const core::BranchFrame& f = frames[b];
    ModeSegment seg;
    seg.base = f.origin;
    seg.tip = f.origin + f.rotation[2] * (s.branches[b].length * scale);
    seg.mode = legendIndex(forest.branchMode(t, static_cast<core::BranchIndex>(b)));
    seg.depth = s.branches[b].depth;
    out.push_back(seg);
  }
}

std::vector<core::TreeId> overlayTrees(const App& app) {
  std::vector<core::TreeId> trees;
  const core::Forest& forest = app.scene.forest;
  if (app.selection.kind == Selection::Kind::Tree && app.selection.index < forest.treeCount()) {
    trees.push_back(core::TreeId{app.selection.index});
  }
  if (app.view.grab.active && std::find(trees.begin(), trees.end(), app.view.grab.tree) == trees.end()) {
    trees.push_back(app.view.grab.tree);
  }
  if (trees.empty() && forest.treeCount() <= 24) {
    for (uint32_t i = 0; i < forest.treeCount(); ++i) trees.push_back(core::TreeId{i});
  }
  return trees;
}

void drawBranchModeOverlay(App& app, glm::vec2 origin, glm::vec2 size) {
  if (!app.view.authoring.showBranchModes) return;
  std::vector<ModeSegment> segments;
  for (const core::TreeId t : overlayTrees(app)) appendModeSegments(app.scene.forest, t, segments);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->PushClipRect(ImVec2(origin.x, origin.y), ImVec2(origin.x + size.x, origin.y + size.y), true);
  int counts[kBranchModes] = {0, 0, 0, 0};
  // Fixed first, physical last: the moving branches stay on top.
  for (int mode = kBranchModes - 1; mode >= 0; --mode) {
    for (const ModeSegment& s : segments) {
      if (s.mode != mode) continue;
      ++counts[mode];
      glm::vec2 a, b;
      if (!projectToScreen(app, s.base, a) || !projectToScreen(app, s.tip, b)) continue;
      const float width = s.depth == 0 ? 3.5f : s.depth == 1 ? 2.2f : 1.3f;
      dl->AddLine(ImVec2(a.x, a.y), ImVec2(b.x, b.y), modeColor(mode), width);
    }
  }
  // The legend, top-left of the viewport, on a dark plate.
  static const char* const kNames[kBranchModes] = {"physical", "blending", "procedural", "fixed"};
  const float font = ImGui::GetFontSize();
  const ImVec2 p0(origin.x + 8.0f, origin.y + 8.0f);
  const float lineH = font * 1.25f;
  dl->AddRectFilled(p0, ImVec2(p0.x + font * 10.5f, p0.y + lineH * (kBranchModes + 1) + 6.0f), IM_COL32(20, 22, 26, 190), 4.0f);
  dl->AddText(ImVec2(p0.x + 6.0f, p0.y + 3.0f), IM_COL32(230, 230, 230, 255), "Branch modes");
  for (int i = 0; i < kBranchModes; ++i) {
    const float y = p0.y + 3.0f + lineH * static_cast<float>(i + 1);
    dl->AddRectFilled(ImVec2(p0.x + 6.0f, y + font * 0.2f), ImVec2(p0.x + 6.0f + font * 0.8f, y + font), modeColor(i), 2.0f);
    char text[48];
    std::snprintf(text, sizeof text, "%-10s %5d", kNames[i], counts[i]);
    dl->AddText(ImVec2(p0.x + 8.0f + font * 1.1f, y), IM_COL32(225, 225, 225, 255), text);
  }
  dl->PopClipRect();
  app.view.authoring.branchModeCounts = {counts[0], counts[1], counts[2], counts[3]};
}

}  // namespace seedwood::editor
