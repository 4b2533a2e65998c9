#pragma once
/// Line-list shapes shared by the viewport's overlays (app/scene_lines.cpp, app/viewport_wind.cpp).
#include <algorithm>
#include <vector>

#include <glm/geometric.hpp>

#include "render/line_vertex.h"

namespace seedwood::editor {

/// Height of the overlay lines drawn on the ground (m): just above it, so they never z-fight with it.
inline constexpr float kGroundLift = 0.06f;

inline void segment(std::vector<LineVertex>& out, glm::vec3 a, glm::vec3 b, uint32_t color) {
  out.push_back({a, color});
  out.push_back({b, color});
}

/// A segment from `from` to `to` with a two-stroke head at `to` of length min(maxHead, 0.3 × length) (m), in
/// the vertical plane of the segment (the x-z plane for a vertical one).
inline void arrow(std::vector<LineVertex>& out, glm::vec3 from, glm::vec3 to, uint32_t color, float maxHead) {
  segment(out, from, to, color);
  const glm::vec3 d = to - from;
  const float len = glm::length(d);
  if (len < 1e-3f) return;
  const glm::vec3 dir = d / len;
  glm::vec3 side = glm::cross(dir, glm::vec3(0, 0, 1));
  if (glm::length(side) < 1e-3f) side = glm::vec3(1, 0, 0);
  side = glm::normalize(side);
  const float h = std::min(maxHead, len * 0.3f);
  segment(out, to, to - dir * h + side * h * 0.5f, color);
  segment(out, to, to - dir * h - side * h * 0.5f, color);
}

}  // namespace seedwood::editor
