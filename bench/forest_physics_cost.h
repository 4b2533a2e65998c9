#pragma once
/// What physics costs inside a whole Forest::update (docs/performance.md, "Measured"). One physics step alone
/// (stepPhysics, every branch of a tree physical) is BM_PhysicsStep in tests/bench/pipeline_bench.cpp.
#include <cstddef>

#include <seedwood/forest/forest_desc.h>

namespace seedwood::bench {

struct ForestPhysicsCost {
  size_t branches = 0;            ///< of the trees measured: the first of the forest totalling ≥ 10,000 branches
  double forestNsPerBranch = 0;   ///< Forest::update with every branch physical, per branch per physics step
};

/// Forest::update on the first trees of `desc` holding ≥ 10,000 branches, every branch physical, one physics
/// step per frame in the forest's wind, on the calling thread: the median over 59 frames after the first.
[[nodiscard]] ForestPhysicsCost forestPhysicsCost(const core::ForestDesc& desc);

}  // namespace seedwood::bench
