#include "bench/nearest_tree.h"

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace seedwood::bench {

core::TreeId nearestTree(const core::Forest& forest, glm::vec3 point) {
  uint32_t best = 0;
  float bestD = 1e30f;
  for (uint32_t t = 0; t < forest.treeCount(); ++t) {
    const float d = glm::length(glm::vec2(forest.desc().trees[t].transform.position - point));
    if (d < bestD) bestD = d, best = t;
  }
  return core::TreeId{best};
}

}  // namespace seedwood::bench
