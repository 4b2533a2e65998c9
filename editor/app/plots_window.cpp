#include "app/plots_window.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <numbers>

#include <imgui.h>

#include "app/app.h"
#include "app/branch_mode_overlay.h"
#include "skeleton/pose.h"

namespace seedwood::editor {
namespace {

constexpr int kGrabbedNow = -2;  // PlotsState::lastMode of a branch grabbed this frame

/// The branch to plot: the held one, else the last one plotted while its tree exists, else the selected
/// tree's trunk.
void pickBranch(App& app, PlotsState& p) {
  const core::Forest& forest = app.scene.forest;
  if (app.view.grab.active) {
    if (p.tree != app.view.grab.tree || p.branch != app.view.grab.branch) {
      // A new grab: its branch's history starts here, at the procedural -> physical switch it makes.
      p.joint.times.clear();
      p.joint.values.clear();
      p.joint.marks.clear();
      p.lastMode = kGrabbedNow;
    }
    p.tree = app.view.grab.tree;
    p.branch = app.view.grab.branch;
    return;
  }
  const bool valid = p.tree.value < forest.treeCount() && forest.treeResident(p.tree) &&
                     p.branch < forest.skeleton(p.tree).branches.size();
  if (valid) return;
  p.tree = core::TreeId{app.selection.kind == Selection::Kind::Tree ? app.selection.index : 0};
  p.branch = 0;
  p.lastMode = -1;
}

}  // namespace

void samplePlots(App& app, double realDt) {
  PlotsState& p = app.view.authoring.plots;
  p.time += std::max(realDt, 1e-4);
  const float frame = static_cast<float>(app.stats.frameMs);
  widgets::pushSample(p.frameMs, p.time, std::span(&frame, 1));

  const core::Forest& forest = app.scene.forest;
  std::array<float, kBranchModes> counts{};
  for (uint32_t t = 0; t < forest.treeCount(); ++t) {
    const core::TreeId id{t};
    if (!forest.treeResident(id)) continue;
    const core::Skeleton& s = forest.skeleton(id);
    const core::TreeAnimation& a = forest.animation(id);
    // Branches are stored breadth first (skeleton/skeleton.h), so depths never decrease: a depth's count is
    // the distance between two partition points, not a walk over every branch of every tree each frame.
    auto start = s.branches.begin();
    for (int d = 0; d < core::kDepthCount && start != s.branches.end(); ++d) {
      const auto end = d + 1 == core::kDepthCount
                           ? s.branches.end()
                           : std::partition_point(start, s.branches.end(), [d](const core::Branch& b) { return b.depth <= d; });
      counts[legendIndex(core::depthMode(a, d))] += static_cast<float>(end - start);
      start = end;
    }
  }
  widgets::pushSample(p.modes, p.time, counts);

  pickBranch(app, p);
  if (p.tree.value >= forest.treeCount() || !forest.treeResident(p.tree)) return;
  const core::Skeleton& s = forest.skeleton(p.tree);
  const core::Pose& pose = forest.pose(p.tree);
  if (p.branch >= s.branches.size() || p.branch >= pose.theta.size()) return;
  const core::Branch& b = s.branches[p.branch];
  constexpr float kDeg = 180.0f / std::numbers::pi_v<float>;
  const float angles[2] = {(pose.theta[p.branch] - core::restTheta(b)) * kDeg, (pose.phi[p.branch] - b.phi0) * kDeg};
  const int mode = legendIndex(forest.branchMode(p.tree, p.branch));
  if ((p.lastMode >= 0 && mode != p.lastMode) || p.lastMode == kGrabbedNow) {
    widgets::pushMark(p.joint, p.time);
    widgets::pushMark(p.modes, p.time);
    ++p.switches;
  }
  p.lastMode = mode;
  widgets::pushSample(p.joint, p.time, angles);
}

void drawPlotsWindow(App& app) {
  PlotsState& p = app.view.authoring.plots;
  if (!p.open) return;
  samplePlots(app, ImGui::GetIO().DeltaTime);
  const float em = ImGui::GetFontSize();
  // First use: at the viewport's top right, away from the subject framed in its centre.
  const ImVec2 size(std::min(em * 30.0f, std::max(app.view.viewportSize.x * 0.45f, em * 18.0f)), em * 27.5f);
  ImGui::SetNextWindowSize(size, ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowPos(ImVec2(app.view.viewportOrigin.x + app.view.viewportSize.x - size.x - 8.0f, app.view.viewportOrigin.y + 8.0f),
                          ImGuiCond_FirstUseEver);
  if (ImGui::Begin("Plots", &p.open, ImGuiWindowFlags_NoSavedSettings)) {
    const float w = ImGui::GetContentRegionAvail().x;
    const float h = std::max(em * 3.5f, (ImGui::GetContentRegionAvail().y - 10.5f * em) / 3.0f);
    ImGui::Text("Frame time (ms), last %.0f s", p.frameMs.window);
    static const char* const kFrame[] = {"ms"};
    static const ImU32 kFrameColor[] = {IM_COL32(120, 180, 250, 255)};
    widgets::drawHistoryPlot("plots.frame", p.frameMs, {kFrame, kFrameColor, "%.1f", 1.0f}, ImVec2(w, h));

    ImGui::TextUnformatted("Branches per animation mode (every tree)");
    static const char* const kModes[] = {"physical", "blending", "procedural", "fixed"};
    static const ImU32 kModeColors[] = {modeColor(0), modeColor(1), modeColor(2), modeColor(3)};
    widgets::drawHistoryPlot("plots.modes", p.modes, {kModes, kModeColors, "%.0f", 4.0f}, ImVec2(w, h));

    const char* mode = p.lastMode == 0 ? "physical" : p.lastMode == 1 ? "blending" : p.lastMode == 2 ? "procedural" : "fixed";
    ImGui::Text("Branch %u of tree %u, deg from rest: %s", p.branch, p.tree.value, p.lastMode < 0 ? "-" : mode);
    if (ImGui::IsItemHovered()) {
      ImGui::SetTooltip("The branch last grabbed (Ctrl+drag in the viewport), else the selected tree's trunk.\n"
                        "Yellow lines: the moments it switched animation mode.");
    }
    static const char* const kJoint[] = {"theta", "phi"};
    static const ImU32 kJointColors[] = {IM_COL32(250, 130, 200, 255), IM_COL32(130, 230, 230, 255)};
    widgets::drawHistoryPlot("plots.joint", p.joint, {kJoint, kJointColors, "%.2f", 0.5f}, ImVec2(w, h));
    ImGui::TextDisabled("%u mode switches marked", p.switches);
  }
  ImGui::End();
}

}  // namespace seedwood::editor
