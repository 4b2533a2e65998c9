#pragma once
/// A conservative bounding sphere of one posed tree, from its branch frames, for frustum culling.
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include <seedwood/skeleton/forward_kinematics.h>
#include <seedwood/skeleton/skeleton.h>

namespace seedwood::core {

/// A sphere in world space.
struct BoundingSphere {
  glm::vec3 center{0.0f};  ///< m
  float radius = 0;        ///< m, ≥ 0
  bool operator==(const BoundingSphere&) const = default;
};

/// A sphere holding every branch (bark and tip cap) and leaf of the posed tree. `frames` come from
/// forwardKinematics with the same `scale`. Pure, no trigonometry: each branch is bounded by the
/// ball of radius (length + wobble + diameter + largest leaf) around its base point.
[[nodiscard]] BoundingSphere treeBounds(const Skeleton& s, std::span<const BranchFrame> frames, float scale);

/// The largest leaf length + width of a skeleton, m: pose-independent, so a runtime computes it once per
/// skeleton rather than walking every leaf each frame.
[[nodiscard]] float maxLeafReach(const Skeleton& s);
/// treeBounds with maxLeafReach(s) given.
[[nodiscard]] BoundingSphere treeBounds(const Skeleton& s, std::span<const BranchFrame> frames, float scale,
                                        float leafReach);

/// Each branch's radius in treeBounds (scale × (length + wobble + diameter + leafReach if it bears leaves)),
/// into `out` (resized, capacity reused): pose-independent, so a runtime keeps it per skeleton.
void branchReach(const Skeleton& s, float scale, float leafReach, std::vector<float>& out);
/// treeBounds from the branches' reaches (branchReach for the same skeleton and scale): the same sphere,
/// bit for bit, reading only each frame's origin and one float per branch.
[[nodiscard]] BoundingSphere treeBounds(std::span<const BranchFrame> frames, std::span<const float> reach);

}  // namespace seedwood::core
