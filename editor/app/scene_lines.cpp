#include "app/scene_lines.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "mesh/mesh.h"
#include "app/line_shapes.h"
#include "app/viewport_wind.h"
#include "wind/trajectory.h"

namespace seedwood::editor {
namespace {

constexpr float kTwoPi = 6.2831853f;

const uint32_t kWind = core::packColor(0.25f, 0.62f, 0.95f);
const uint32_t kWindSelected = core::packColor(1.0f, 0.78f, 0.30f);
const uint32_t kPath = core::packColor(0.20f, 0.45f, 0.70f);
const uint32_t kSelection = core::packColor(1.0f, 0.78f, 0.30f);
const uint32_t kSpring = core::packColor(1.0f, 0.35f, 0.25f);

void circle(std::vector<LineVertex>& out, glm::vec3 c, float r, uint32_t color, int n = 64) {
  for (int i = 0; i < n; ++i) {
    const float a0 = kTwoPi * i / n, a1 = kTwoPi * (i + 1) / n;
    segment(out, c + r * glm::vec3(std::cos(a0), std::sin(a0), 0), c + r * glm::vec3(std::cos(a1), std::sin(a1), 0),
            color);
  }
}

constexpr float kArrowHead = 1.2f;  // m, the longest arrow head

void drawWind(std::vector<LineVertex>& out, const core::WindPrimitive& w, double time, bool selected, bool path) {
  const uint32_t color = selected ? kWindSelected : kWind;
  const core::Trajectory& t = w.trajectory;
  if (path && t.keys.size() >= 2 && t.speed > 0.0f) {
    const double first = t.keys.front().time, last = t.keys.back().time;
    constexpr int kSamples = 96;
    glm::vec2 prev = t.keys.front().center;
    for (int i = 1; i <= kSamples; ++i) {
      const double local = first + (last - first) * i / kSamples;
      const glm::vec2 p = core::trajectoryCenter(t, first + (local - first) / t.speed);
      segment(out, {prev, kGroundLift}, {p, kGroundLift}, selected ? kWindSelected : kPath);
      prev = p;
    }
    for (const core::TrajectoryKey& k : t.keys) {
      const glm::vec3 c{k.center, kGroundLift};
      segment(out, c + glm::vec3(-0.4f, 0, 0), c + glm::vec3(0.4f, 0, 0), color);
      segment(out, c + glm::vec3(0, -0.4f, 0), c + glm::vec3(0, 0.4f, 0), color);
      segment(out, c, c + glm::vec3(0, 0, 0.8f), color);
    }
  }
  const glm::vec3 c{core::trajectoryCenter(t, time), kGroundLift};
  circle(out, c, w.radius, color, 96);
  circle(out, c, w.radius * (1.0f - std::clamp(w.edgeSoftness, 0.0f, 1.0f)), selected ? kWindSelected : kPath, 96);
  const glm::vec3 lift{0, 0, 1.5f};
  if (w.kind == core::WindKind::Disk && selected) {
    arrow(out, c + lift, forceArrowTip(w, c), color, kArrowHead);  // where its viewport handle is (app/viewport_wind.h)
  } else if (w.kind == core::WindKind::Disk) {
    const float len = glm::length(w.force);
    if (len > 1e-4f) {
      arrow(out, c + lift, c + lift + w.force / len * std::min(w.radius * 0.7f, 2.0f + len * 2.5f), color, kArrowHead);
    }
  } else {
    const float sign = w.force.x < 0.0f ? -1.0f : 1.0f;
    for (int i = 0; i < 6; ++i) {
      const float a = kTwoPi * i / 6;
      const glm::vec3 radial{std::cos(a), std::sin(a), 0};
      const glm::vec3 p = c + lift + radial * w.radius * 0.55f;
      const glm::vec3 d = w.kind == core::WindKind::Blast ? radial : sign * glm::vec3(-radial.y, radial.x, 0);
      arrow(out, p, p + d * std::min(3.0f, w.radius * 0.25f), color, kArrowHead);
    }
  }
}

}  // namespace

bool grabbedPoint(const core::Forest& forest, core::TreeId t, glm::vec3& out) {
  if (t.value >= forest.treeCount()) return false;
  const auto frames = forest.frames(t);
  const core::Pull& pull = forest.animation(t).pull;
  if (pull.branch >= frames.size()) return false;
  const core::BranchFrame& f = frames[pull.branch];
  out = f.origin + f.rotation[2] * (pull.along * forest.scale(t));
  return true;
}

void buildSceneLines(const core::ForestDesc& doc, const core::Forest& forest, std::span<const float> crowns,
                     const Selection& selection, const ViewState& view, double time, std::vector<LineVertex>& out) {
  out.clear();
  if (view.showWinds) {
    for (size_t i = 0; i < doc.winds.size(); ++i) {
      const bool selected = selection.kind == Selection::Kind::Wind && selection.index == i;
      drawWind(out, doc.winds[i], time, selected, view.showTrajectories);
    }
  }
  appendViewportWindLines(doc, view, time, out);  // the wind sock, the field at tree height
  if (view.showSelection && selection.kind == Selection::Kind::Tree && selection.index < forest.treeCount()) {
    const auto frames = forest.frames(core::TreeId{selection.index});
    const core::TreeId t{selection.index};  // a tree without frames (not built: bounded by the view) at its place
    const glm::vec3 base = frames.empty() ? forest.transform(t).position : frames[0].origin;
    const float crown = selection.index < crowns.size() ? crowns[selection.index] : 1.0f;
    circle(out, {base.x, base.y, kGroundLift}, crown, kSelection, 96);
    circle(out, {base.x, base.y, kGroundLift}, 0.25f, kSelection, 16);
  }
  glm::vec3 held;
  if (view.grab.active && grabbedPoint(forest, view.grab.tree, held)) {
    segment(out, held, view.grab.target, kSpring);
    const float s = 0.15f;
    segment(out, view.grab.target - glm::vec3(s, 0, 0), view.grab.target + glm::vec3(s, 0, 0), kSpring);
    segment(out, view.grab.target - glm::vec3(0, s, 0), view.grab.target + glm::vec3(0, s, 0), kSpring);
    segment(out, view.grab.target - glm::vec3(0, 0, s), view.grab.target + glm::vec3(0, 0, s), kSpring);
  }
}

}  // namespace seedwood::editor
