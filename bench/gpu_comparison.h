#pragma once
/// The GPU path against CPU meshing on the same walk (docs/gpu-path.md): the `gpuPath` block of the full
/// bench and of `seedwood bench --gpu-only`.
#include "bench/walk_report.h"

namespace seedwood::bench {

/// walkReport of the GPU walk with its budget tracking, the CPU-meshing walk's frame cost, the ratios of
/// frame cost and upload bytes (medians), the GPU settings it ran with (rebuildTriangles, idleRestBytes, keepFloatVertices) and the bytes per vertex of both paths.
/// Both walks ran the same Walk on the same forest with the same budget.
[[nodiscard]] Json gpuComparison(const WalkResult& gpuWalk, const WalkResult& cpuWalk, const WalkOptions& gpuOptions);

/// Bytes per vertex, index, leaf quad and palette entry of both paths (the GPU path's packed rest meshes,
/// core/mesh/packed_rest_mesh.h).
[[nodiscard]] Json bytesPerVertex();

}  // namespace seedwood::bench
