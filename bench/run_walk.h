#pragma once
/// One scripted walk through a fresh forest, every frame's CPU cost and counts recorded (docs/performance.md,
/// "Measured"; docs/model.md §7 E2, E6). Timings are reported, never asserted.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <seedwood/forest/forest.h>
#include <seedwood/parallel/job_system.h>

// Internal: the GPU path is not part of the installed API (docs/gpu-path.md).
#include "forest/gpu_forest.h"

#include "bench/walk.h"

namespace seedwood::bench {

/// How a walk draws its forest.
struct WalkOptions {
  bool lod = true;               ///< geometric LOD + budget + animation LOD; false: full detail, all depths mobile
  bool cull = true;              ///< frustum culling; false: every tree animated and meshed (the paper's no LOD)
  bool regenerate = false;       ///< ForestSettings::regenerateEveryFrame
  size_t budget = 200000;        ///< triangles
  bool hash = false;             ///< hash poses and meshes of every frame (identity check; not timed)
  bool gpu = false;              ///< the GPU path (docs/gpu-path.md): rest meshes + palettes instead of meshing
  core::ForestMemorySettings memory;  ///< ForestSettings::memory
  core::GpuForestSettings gpuSettings;  ///< GpuForest::settings() of the GPU path
};

/// Per frame of a walk (one entry per frame in each vector) and what it held.
struct WalkResult {
  std::vector<double> updateMs, lodMs, meshMs, frameMs;  ///< Forest::update, LOD selection, meshing (GPU: prepare), sum
  std::vector<double> triangles, vertices, bytesPerSecond;  ///< drawn; mesh bytes written per second of meshing
  std::vector<double> physical, procedural, fixed;  ///< branches of the animated trees by mode (blending counts physical)
  std::vector<double> culledTrees, physicsSteps, physicalBranchSteps;
  std::vector<size_t> trianglesPerFrame;
  std::vector<double> uploadBytes, meshUploadBytes, paletteBytes;  ///< what a renderer sends
  std::vector<double> rebuiltTrees, rebuiltVertices;  ///< the GPU path's rest meshes rebuilt, and their vertices
  std::vector<core::ForestBuildStats> builds;  ///< what the forest built (Forest::buildStats)
  std::vector<double> memoryBytes;  ///< Forest::memoryUse().total() + output mesh (+ rest meshes), capacities
  core::ForestMemory steadyMemory;  ///< memoryUse() after the last frame
  core::ForestMemory peakMemory;    ///< memoryUse() after the frame of the largest total
  size_t peakMeshBytes = 0;         ///< the output mesh (and rest meshes) after that frame
  int peakFrame = -1;
  size_t peakAnimated = 0, peakMeshed = 0;  ///< trees animated and meshed in that frame
  size_t steadyMeshBytes = 0;       ///< the output mesh (and, on the GPU path, the rest meshes) after the last frame
  size_t rssStart = 0, rssPeak = 0, rssEnd = 0;  ///< process resident bytes before the forest, peak, after the walk
  uint64_t hash = 0;                ///< of every pose and mesh byte (WalkOptions::hash), core::Hasher
  size_t trees = 0;
};

/// Plays `walk` on a fresh Forest of `desc` on `jobs` (not owned; null: the calling thread): frame k at
/// t = k/30 s seen in 1920 × 1080; a depth-2 branch of the tree nearest the walker is grabbed over the second
/// quarter of the walk, its cursor swaying, then released. The hash is the same for any job system.
[[nodiscard]] WalkResult runWalk(const core::ForestDesc& desc, const Walk& walk, const WalkOptions& options,
                                 core::JobSystem* jobs);

}  // namespace seedwood::bench
