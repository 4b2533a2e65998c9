#include "app/stiffness_overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <imgui.h>

#include "animation/physics_step.h"
#include "animation/species_response.h"
#include "app/branch_mode_overlay.h"

namespace seedwood::editor {

void appendStiffnessSegments(const core::Forest& forest, core::TreeId t, std::vector<StiffnessSegment>& out) {
  if (t.value >= forest.treeCount()) return;
  const core::ForestDesc& desc = forest.desc();
  if (t.value >= desc.trees.size() || desc.trees[t.value].species >= desc.species.size()) return;
  const core::AnimationParams params = core::speciesAnimationParams(
      forest.settings().params, desc.species[desc.trees[t.value].species].params.physics);
  const core::Skeleton& s = forest.skeleton(t);
  const auto frames = forest.frames(t);
  const float scale = forest.scale(t);
  for (size_t b = 0; b < s.branches.size() && b < frames.size(); ++b) {
    const core::Branch& branch = s.branches[b];
    StiffnessSegment seg;
    seg.base = frames[b].origin;
    seg.tip = frames[b].origin + frames[b].rotation[2] * (branch.length * scale);
    seg.stiffness = core::branchPhysics(branch, scale, params).stiffness;
    seg.depth = branch.depth;
    out.push_back(seg);
  }
}

uint32_t stiffnessColor(float position) {
  const float t = std::clamp(position, 0.0f, 1.0f);
  // Two linear pieces: blue (soft) → teal → yellow (stiff).
  const float lo[3] = {70, 110, 235}, mid[3] = {40, 200, 190}, hi[3] = {250, 225, 60};
  float c[3];
  for (int i = 0; i < 3; ++i) c[i] = t < 0.5f ? lo[i] + (mid[i] - lo[i]) * 2.0f * t : mid[i] + (hi[i] - mid[i]) * (2.0f * t - 1.0f);
  return IM_COL32(static_cast<int>(c[0]), static_cast<int>(c[1]), static_cast<int>(c[2]), 255);
}

float stiffnessPosition(float stiffness, float softest, float stiffest) {
  if (!(stiffness > 0.0f) || !(softest > 0.0f) || !(stiffest > softest)) return 0.0f;
  return std::clamp(std::log(stiffness / softest) / std::log(stiffest / softest), 0.0f, 1.0f);
}

void drawStiffnessOverlay(App& app, glm::vec2 origin, glm::vec2 size) {
  if (!app.view.authoring.showStiffness) return;
  std::vector<StiffnessSegment> segments;
  for (const core::TreeId t : overlayTrees(app)) appendStiffnessSegments(app.scene.forest, t, segments);
  float softest = 0, stiffest = 0;
  for (const StiffnessSegment& s : segments) {
    if (!(s.stiffness > 0.0f)) continue;
    softest = softest > 0.0f ? std::min(softest, s.stiffness) : s.stiffness;
    stiffest = std::max(stiffest, s.stiffness);
  }
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->PushClipRect(ImVec2(origin.x, origin.y), ImVec2(origin.x + size.x, origin.y + size.y), true);
  // Deepest (softest) first: trunks and limbs stay on top.
  for (int depth = 7; depth >= 0; --depth) {
    for (const StiffnessSegment& s : segments) {
      if (std::min(s.depth, 7) != depth) continue;
      glm::vec2 a, b;
      if (!projectToScreen(app, s.base, a) || !projectToScreen(app, s.tip, b)) continue;
      const float width = s.depth == 0 ? 3.5f : s.depth == 1 ? 2.2f : 1.3f;
      dl->AddLine(ImVec2(a.x, a.y), ImVec2(b.x, b.y), stiffnessColor(stiffnessPosition(s.stiffness, softest, stiffest)),
                  width);
    }
  }
  // The legend, top-left of the viewport, on a dark plate: the ramp and its two ends.
  const float font = ImGui::GetFontSize();
  const ImVec2 p0(origin.x + 8.0f, origin.y + 8.0f);
  const float width = font * 12.0f, lineH = font * 1.25f;
  dl->AddRectFilled(p0, ImVec2(p0.x + width, p0.y + lineH * 3.0f + 8.0f), IM_COL32(20, 22, 26, 190), 4.0f);
  dl->AddText(ImVec2(p0.x + 6.0f, p0.y + 3.0f), IM_COL32(230, 230, 230, 255), "Stiffness (N m/rad)");
  const float x0 = p0.x + 6.0f, x1 = p0.x + width - 6.0f, y = p0.y + 3.0f + lineH;
  constexpr int kSteps = 24;
  for (int i = 0; i < kSteps; ++i) {
    const float a = x0 + (x1 - x0) * static_cast<float>(i) / kSteps, b = x0 + (x1 - x0) * static_cast<float>(i + 1) / kSteps;
    dl->AddRectFilled(ImVec2(a, y + font * 0.2f), ImVec2(b, y + font * 0.9f),
                      stiffnessColor((static_cast<float>(i) + 0.5f) / kSteps));
  }
  char lo[32], hi[32];
  std::snprintf(lo, sizeof lo, "%.3g", softest);
  std::snprintf(hi, sizeof hi, "%.3g", stiffest);
  dl->AddText(ImVec2(x0, y + lineH), IM_COL32(225, 225, 225, 255), lo);
  dl->AddText(ImVec2(x1 - ImGui::CalcTextSize(hi).x, y + lineH), IM_COL32(225, 225, 225, 255), hi);
  dl->PopClipRect();
  app.view.authoring.stiffnessRange = {softest, stiffest};
}

}  // namespace seedwood::editor
