#pragma once
/// Picking (E6): a world ray against the branch capsules of every tree in its current pose, with each
/// tree's bounding sphere tested first.
#include <optional>

#include <glm/vec3.hpp>

#include <seedwood/forest/forest.h>
#include <seedwood/view/camera.h>

namespace seedwood::core {

/// The branch a ray hits first.
struct PickHit {
  TreeId tree;
  BranchIndex branch = kNoBranch;
  glm::vec3 point{0.0f};  ///< the point of the branch axis nearest the ray (a grab target), world
  float distance = 0;     ///< along the ray, m
};

/// The nearest branch hit by `ray`, over every tree; capsules get at least `minRadius` (m) so twigs can
/// be picked. Pure (reads the forest's current frames).
[[nodiscard]] std::optional<PickHit> pickBranch(const Forest& forest, const Ray& ray, float minRadius = 0.05f);

}  // namespace seedwood::core
