#pragma once
/// The JSON blocks of `seedwood bench` (docs/performance.md names their keys): a walk's medians, its memory,
/// its stalls and builds; how its triangle count held the budget.
#include <cstddef>

#include <nlohmann/json.hpp>

#include "bench/run_walk.h"

namespace seedwood::bench {

using Json = nlohmann::ordered_json;

/// Medians over the walk's frames (frameMs, updateMs, lodMs, meshMs, triangles, vertices, branches by mode,
/// upload bytes…), `memory` (Forest::memoryUse peak and steady, by kind; the process's resident size) and
/// `stall` (the first frame, p99 and max of the later ones against their median, the five slowest with what
/// the forest built in them) with `builds` (the walk's totals).
[[nodiscard]] Json walkReport(const WalkResult& r);

/// What the forest built in each frame of the walk, one array per frame: first builds, rebuilds, Leaf arrays
/// regenerated, leaf caches built, and of them those built ahead of need (ForestBuildStats, in that order).
[[nodiscard]] Json buildsPerFrame(const WalkResult& r);

/// Budget tracking: the first frame from which every later frame is within ±10 % of `target` triangles, and
/// the largest deviation after frame 5.
[[nodiscard]] Json budgetReport(const WalkResult& r, size_t target);

}  // namespace seedwood::bench
