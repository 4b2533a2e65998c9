#pragma once
// The 256-tree preset forest and the camera walk the forest tests share (the bench's walk, slower):
// forest_perf_test, gpu_forest_test and forest_memory_test.
#include <cmath>
#include <string>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <gtest/gtest.h>

#include "forest/forest.h"
#include "io/load_scene.h"
#include "view/camera.h"

namespace seedwood::core::test {

inline constexpr float kWalkWidth = 1280, kWalkHeight = 720;  ///< the view the walk is seen in, px
inline constexpr double kWalkStep = 1.0 / 30.0;              ///< s between two frames of the walk

/// presets/forests/forest256.json (an empty forest, with a test failure, if it does not load).
inline ForestDesc forest256() {
  const auto scene = loadSceneFile(std::string(SEEDWOOD_PRESETS_DIR) + "/forests/forest256.json");
  EXPECT_TRUE(scene.ok());
  return scene.ok() ? scene.value().forest : ForestDesc{};
}

/// Frame k of a walk across the forest from (−80, −70) towards (+80, +70), 0.75 m per frame, looking
/// along the path from 10 m behind, fog at 250 m.
inline Camera walkCamera(int k) {
  const glm::vec3 from(-80.0f, -70.0f, 3.0f), dir = glm::normalize(glm::vec3(160.0f, 140.0f, 0.0f));
  Camera c;
  c.target = from + 0.75f * static_cast<float>(k) * dir;
  c.yaw = glm::degrees(std::atan2(-dir.x, dir.y));
  c.pitch = 8.0f;
  c.distance = 10.0f;
  c.fovY = 60.0f;
  c.farPlane = 250.0f;
  return c;
}

/// The tree nearest the walker at frame k and one of its depth-2 branches.
inline std::pair<TreeId, BranchIndex> nearTreeBranch(const Forest& f, int k) {
  const glm::vec3 p = walkCamera(k).target;
  uint32_t best = 0;
  float bestD = 1e30f;
  for (uint32_t t = 0; t < f.treeCount(); ++t) {
    const float d = glm::length(glm::vec2(f.desc().trees[t].transform.position - p));
    if (d < bestD) bestD = d, best = t;
  }
  const Skeleton& s = f.skeleton(TreeId{best});
  for (BranchIndex b = 0; b < s.branches.size(); ++b) {
    if (s.branches[b].depth == 2) return {TreeId{best}, b};
  }
  return {TreeId{best}, 0};
}

}  // namespace seedwood::core::test
