#pragma once
/// A forest tiled into a larger one, for the benchmarks' tree-count scaling (docs/performance.md).
#include <seedwood/forest/forest_desc.h>

namespace seedwood::bench {

/// The forest tiled `side` × `side` times (side² × its trees; `side` ≤ 1: the forest itself), each copy
/// with new seeds and its own copy of the wind primitives, the original at the centre-most tile so that the
/// same walk (walkAcross of the original) crosses it. Tiles are the trees' bounding box plus 10 m apart.
[[nodiscard]] core::ForestDesc tileForest(const core::ForestDesc& base, int side);

}  // namespace seedwood::bench
