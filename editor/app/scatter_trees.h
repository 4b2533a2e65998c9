#pragma once
/// Scatter: fill a region of the map (a rectangle or a circle) with N trees of one or several species,
/// at least a minimum spacing apart (Poisson-disk dart throwing: candidates drawn uniformly in the region,
/// kept when no earlier tree, new or existing, is closer than the spacing). Each tree gets a fresh seed (one
/// above the largest in the forest). Everything is drawn from the scatter seed: same request, same trees.
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

#include "forest/forest_desc.h"

namespace seedwood::editor {

/// What to scatter where.
struct ScatterRequest {
  enum class Shape : uint8_t { Rectangle, Circle };
  Shape shape = Shape::Rectangle;
  glm::vec2 a{0.0f};           ///< m: rectangle corner, or circle centre
  glm::vec2 b{0.0f};           ///< m: opposite rectangle corner, or a point on the circle
  uint32_t count = 50;         ///< trees wanted
  float spacing = 3.0f;        ///< m, minimum distance between trunks (> 0)
  std::vector<uint32_t> species;  ///< species indices drawn from (round-robin by draw); empty = none
  uint64_t seed = 1;           ///< the scatter seed
  bool avoidExisting = true;   ///< keep the spacing from trees already in the forest too
};

/// What a scatter made.
struct ScatterResult {
  std::vector<core::TreeInstance> trees;  ///< the new trees (fewer than asked if the region is full)
  uint32_t attempts = 0;                  ///< candidates drawn
};

/// Whether `p` (m) lies inside the request's region. Pure.
[[nodiscard]] bool insideScatterRegion(const ScatterRequest& r, glm::vec2 p);

/// The trees `r` adds to `forest` (not applied). Pure and deterministic.
[[nodiscard]] ScatterResult scatterTrees(const core::ForestDesc& forest, const ScatterRequest& r);

}  // namespace seedwood::editor
