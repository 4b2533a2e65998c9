#include "bench/tile_forest.h"

#include <glm/common.hpp>
#include <glm/vec2.hpp>

namespace seedwood::bench {

core::ForestDesc tileForest(const core::ForestDesc& base, int side) {
  if (side <= 1) return base;
  glm::vec2 lo(0.0f), hi(0.0f);
  for (size_t i = 0; i < base.trees.size(); ++i) {
    const glm::vec2 p(base.trees[i].transform.position);
    lo = i == 0 ? p : glm::min(lo, p);
    hi = i == 0 ? p : glm::max(hi, p);
  }
  const glm::vec2 pitch = (hi - lo) + glm::vec2(10.0f);
  core::ForestDesc out = base;
  out.trees.clear();
  out.winds.clear();
  const int origin = (side - 1) / 2;
  uint32_t copy = 0;  // copies 1, 2, … in row order; the original keeps its seeds
  for (int y = 0; y < side; ++y) {
    for (int x = 0; x < side; ++x) {
      const glm::vec2 shift = glm::vec2(static_cast<float>(x - origin), static_cast<float>(y - origin)) * pitch;
      const bool original = x == origin && y == origin;
      if (!original) ++copy;
      for (core::TreeInstance t : base.trees) {
        t.transform.position += glm::vec3(shift, 0.0f);
        if (!original) t.seed = t.seed + 100000u * copy;
        out.trees.push_back(t);
      }
      for (core::WindPrimitive w : base.winds) {
        for (core::TrajectoryKey& key : w.trajectory.keys) key.center += shift;
        out.winds.push_back(w);
      }
    }
  }
  return out;
}

}  // namespace seedwood::bench
