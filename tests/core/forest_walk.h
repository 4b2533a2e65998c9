#pragma once
// The 256-tree preset forest and the camera walk the forest tests share (forest_perf_test, gpu_forest_test and
// forest_memory_test): the bench's walk and camera (bench/walk.h) on a longer line, at 0.75 m per frame.
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "bench/nearest_tree.h"
#include "bench/walk.h"
#include "forest/forest.h"
#include "io/load_scene.h"
#include "view/camera.h"

namespace seedwood::core::test {

inline constexpr float kWalkWidth = 1280, kWalkHeight = 720;  ///< the view the walk is seen in, px
inline constexpr double kWalkStep = bench::kWalkFrameStep;   ///< s between two frames of the walk

/// presets/forests/forest256.json (an empty forest, with a test failure, if it does not load).
inline ForestDesc forest256() {
  const auto scene = loadSceneFile(std::string(SEEDWOOD_PRESETS_DIR) + "/forests/forest256.json");
  EXPECT_TRUE(scene.ok());
  return scene.ok() ? scene.value().forest : ForestDesc{};
}

/// The tests' walk across forest256: from (−80, −70), outside the forest, towards (+80, +70) (the bench's
/// walkAcross runs from 10 % inside its trees' box, (−56, −56) to (56, 55)).
inline bench::Walk testWalk() { return bench::Walk{glm::vec3(-80.0f, -70.0f, 3.0f), glm::vec3(80.0f, 70.0f, 3.0f), 240}; }

/// Frame k of the tests' walk: the walker 0.75 m per frame along testWalk, the bench's camera behind it.
inline Camera walkCamera(int k) { return testWalk().cameraAt(0.75f * static_cast<float>(k)); }

/// The tree nearest the walker at frame k and one of its depth-2 branches.
inline std::pair<TreeId, BranchIndex> nearTreeBranch(const Forest& f, int k) {
  const TreeId tree = bench::nearestTree(f, walkCamera(k).target);
  const Skeleton& s = f.skeleton(tree);
  for (BranchIndex b = 0; b < s.branches.size(); ++b) {
    if (s.branches[b].depth == 2) return {tree, b};
  }
  return {tree, 0};
}

}  // namespace seedwood::core::test
