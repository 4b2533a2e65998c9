#pragma once
/// The tree a walk grabs: the one nearest the walker.
#include <seedwood/forest/forest.h>

#include <glm/vec3.hpp>

namespace seedwood::bench {

/// The tree of `forest` whose base is nearest `point` in the ground plane (the first of equals; tree 0 for
/// an empty forest).
[[nodiscard]] core::TreeId nearestTree(const core::Forest& forest, glm::vec3 point);

}  // namespace seedwood::bench
