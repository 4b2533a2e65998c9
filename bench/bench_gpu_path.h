#pragma once
/// `seedwood bench --gpu-only`: the GPU path against CPU meshing alone (docs/gpu-path.md), the figures of the
/// full bench's gpuPath block without its other walks.
#include <string>

#include <seedwood/forest/forest_desc.h>

#include "bench/bench_settings.h"

namespace seedwood::bench {

/// The walk on the GPU path, then with CPU meshing, back to back on `base`. The report: reportHeader and
/// `gpuPath` = gpuComparison + `cpuMeshing` (walkReport of the CPU walk), `cpuPerFrame` (per frame: frame ms,
/// then its builds: first builds, rebuilds, Leaf arrays, leaf caches, ahead) and `perFrame` (the GPU walk's
/// frame, update and prepare ms, rebuilt trees, the CPU walk's frame ms, builds).
[[nodiscard]] Json benchGpuPath(const core::ForestDesc& base, const BenchSettings& settings);

/// The report as one line of text.
[[nodiscard]] std::string gpuPathText(const Json& report);

}  // namespace seedwood::bench
