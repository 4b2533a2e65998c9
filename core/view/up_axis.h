#pragma once
/// Seedwood's world is z up: x and y span the ground, z points to the sky, metres, right-handed. Meshes,
/// frames, bounds, cameras and rays are all in it. An engine whose world is y up converts once, at its
/// boundary, with these rotations (a quarter turn about x; no scaling, so lengths and normals keep).
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace seedwood::core {

/// Seedwood (z up) → y up: (x, y, z) ↦ (x, z, −y). Use it as the model matrix of Seedwood's meshes in a
/// y-up world. Pure.
[[nodiscard]] inline glm::mat4 zUpToYUp() {
  return glm::mat4(1, 0, 0, 0,   // column 0: x stays x
                   0, 0, -1, 0,  // column 1: y becomes −z
                   0, 1, 0, 0,   // column 2: z becomes y
                   0, 0, 0, 1);
}
/// y up → Seedwood (z up): the inverse, (x, y, z) ↦ (x, −z, y). Pure.
[[nodiscard]] inline glm::mat4 yUpToZUp() {
  return glm::mat4(1, 0, 0, 0,
                   0, 0, 1, 0,
                   0, -1, 0, 0,
                   0, 0, 0, 1);
}
/// A point of a y-up world in Seedwood's coordinates. Pure.
[[nodiscard]] inline glm::vec3 fromYUp(const glm::vec3& p) { return {p.x, -p.z, p.y}; }
/// A Seedwood point in a y-up world's coordinates. Pure.
[[nodiscard]] inline glm::vec3 toYUp(const glm::vec3& p) { return {p.x, p.z, -p.y}; }

}  // namespace seedwood::core
