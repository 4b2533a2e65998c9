#include "bench/gpu_comparison.h"

// Internal: the packed rest-mesh format a renderer uploads.
#include "mesh/packed_rest_mesh.h"

#include "bench/median.h"

namespace seedwood::bench {

Json bytesPerVertex() {
  return {{"cpuMesh", sizeof(core::MeshVertex)}, {"cpuIndex", sizeof(uint32_t)},
          {"gpuBarkVertex", sizeof(core::PackedBarkVertex)}, {"gpuIndex", sizeof(uint16_t)},
          {"gpuLeafQuad", sizeof(core::PackedLeaf)}, {"cpuLeafQuad", 4 * sizeof(core::MeshVertex) + 6 * sizeof(uint32_t)},
          {"paletteEntry", sizeof(core::PaletteEntry)}};
}

Json gpuComparison(const WalkResult& gpuWalk, const WalkResult& cpuWalk, const WalkOptions& gpuOptions) {
  Json g = walkReport(gpuWalk);
  g["budget"] = budgetReport(gpuWalk, gpuOptions.budget);
  g["cpuMeshingFrameMs"] = median(cpuWalk.frameMs);
  g["cpuFrameRatio"] = median(gpuWalk.frameMs) / median(cpuWalk.frameMs);
  g["uploadRatio"] = median(gpuWalk.uploadBytes) / median(cpuWalk.uploadBytes);
  g["rebuildTriangles"] = gpuOptions.gpuSettings.rebuildTriangles;
  g["idleRestBytes"] = gpuOptions.gpuSettings.idleRestBytes;
  g["keepFloatVertices"] = gpuOptions.gpuSettings.keepFloatVertices;
  g["bytesPerVertex"] = bytesPerVertex();
  return g;
}

}  // namespace seedwood::bench
