// The bench's walk (bench/run_walk.h) on the grove preset: one entry per frame, the grab it scripts, and the
// identity check it reports (same hash on 1 and 2 threads, CPU meshing and the GPU path). No timings.
#include <string>

#include <gtest/gtest.h>

#include "bench/run_walk.h"
#include "math/hash.h"
#include "io/load_scene.h"
#include "parallel/thread_pool.h"

namespace seedwood::bench {
namespace {

core::ForestDesc grove() {
  const auto scene = core::loadSceneFile(std::string(SEEDWOOD_PRESETS_DIR) + "/forests/grove.json");
  EXPECT_TRUE(scene.ok());
  return scene.ok() ? scene.value().forest : core::ForestDesc{};
}

TEST(BenchRunWalk, RecordsEveryFrameAndGrabsOverTheSecondQuarter) {
  const core::ForestDesc desc = grove();
  const Walk walk = walkAcross(desc, 12);
  const WalkResult r = runWalk(desc, walk, WalkOptions{}, nullptr);
  ASSERT_EQ(r.frameMs.size(), 12u);
  EXPECT_EQ(r.builds.size(), 12u);
  EXPECT_EQ(r.trianglesPerFrame.size(), 12u);
  EXPECT_EQ(r.trees, desc.trees.size());
  EXPECT_GT(r.trianglesPerFrame[0], 0u);
  // Frames 3..5 hold the grab: the grabbed tree's branches turn physical; none before it.
  EXPECT_EQ(r.physical[0], 0.0);
  EXPECT_GT(r.physical[3], 0.0);
  EXPECT_GT(r.physicalBranchSteps[4], 0.0);
  EXPECT_GE(r.peakFrame, 0);
  EXPECT_EQ(r.hash, core::Hasher{}.digest());  // not hashed unless asked
}

TEST(BenchRunWalk, HashIsTheSameOnOneAndTwoThreads_CpuAndGpuPath) {
  const core::ForestDesc desc = grove();
  const Walk walk = walkAcross(desc, 10);
  core::ThreadPool one(1), two(2);
  WalkOptions cpu;
  cpu.hash = true;
  WalkOptions gpu = cpu;
  gpu.gpu = true;
  const uint64_t cpuHash = runWalk(desc, walk, cpu, &one).hash;
  EXPECT_EQ(cpuHash, runWalk(desc, walk, cpu, &two).hash);
  const uint64_t gpuHash = runWalk(desc, walk, gpu, &one).hash;
  EXPECT_EQ(gpuHash, runWalk(desc, walk, gpu, &two).hash);
  EXPECT_NE(cpuHash, gpuHash);  // what each hashes differs: meshes against rest meshes and palettes
  WalkOptions other = cpu;
  other.budget = 50000;
  EXPECT_NE(runWalk(desc, walk, other, &one).hash, cpuHash);  // the hash sees the meshes
}

/// On the GPU path the walk records, per frame, the rest meshes rebuilt and their vertices: the first frame
/// builds every tree it draws, and a later frame rebuilds only trees it draws.
TEST(BenchRunWalk, GpuPathRecordsTheRebuiltVerticesOfEveryFrame) {
  const core::ForestDesc desc = grove();
  const Walk walk = walkAcross(desc, 12);
  WalkOptions gpu;
  gpu.gpu = true;
  const WalkResult r = runWalk(desc, walk, gpu, nullptr);
  ASSERT_EQ(r.rebuiltVertices.size(), 12u);
  ASSERT_EQ(r.rebuiltTrees.size(), 12u);
  EXPECT_GT(r.rebuiltVertices[0], 0.0);
  EXPECT_EQ(r.rebuiltVertices[0], r.vertices[0]) << "the first frame builds every drawn tree";
  for (size_t k = 1; k < r.rebuiltVertices.size(); ++k) {
    EXPECT_EQ(r.rebuiltVertices[k] == 0.0, r.rebuiltTrees[k] == 0.0) << k;
    EXPECT_LE(r.rebuiltVertices[k], r.vertices[k]) << k;
  }
}

}  // namespace
}  // namespace seedwood::bench
