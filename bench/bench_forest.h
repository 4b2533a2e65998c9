#pragma once
/// `seedwood bench`: every figure of docs/performance.md "Measured" in one run, each comparison on the same
/// walk in the same process: with and without LOD, culling only, the GPU path, regenerating every frame, the
/// tree-count scaling, the thread speed-up and identity, meshing against memcpy, physics in the forest update.
#include <string>

#include <seedwood/forest/forest_desc.h>

#include "bench/bench_settings.h"

namespace seedwood::bench {

/// The full bench on `base` (the 256-tree forest). Walks without geometric LOD sample the same path with at most
/// 16 frames (a frame costs seconds at 4,096 trees). The report's keys: docs/performance.md.
[[nodiscard]] Json benchForest(const core::ForestDesc& base, const BenchSettings& settings);

/// The report as text.
[[nodiscard]] std::string forestText(const Json& report);

}  // namespace seedwood::bench
