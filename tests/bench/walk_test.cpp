// The bench's walk and tiling (bench/walk.h, bench/tile_forest.h): where the camera goes, what a tiled forest holds.
#include <set>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "bench/tile_forest.h"
#include "bench/walk.h"
#include "../core/forest_walk.h"

namespace seedwood::bench {
namespace {

TEST(BenchWalk, RunsFromTenPercentInsideOneCornerToTenPercentInsideTheOpposite) {
  core::ForestDesc desc;
  for (const glm::vec3 p : {glm::vec3(-50, -20, 0), glm::vec3(50, 80, 0), glm::vec3(0, 0, 2)}) {
    core::TreeInstance t;
    t.transform.position = p;
    desc.trees.push_back(t);
  }
  const Walk w = walkAcross(desc, 11);
  EXPECT_EQ(w.from, glm::vec3(-40.0f, -10.0f, 3.0f));
  EXPECT_EQ(w.to, glm::vec3(40.0f, 70.0f, 3.0f));
  EXPECT_EQ(w.frames, 11);
  EXPECT_EQ(w.camera(0).target, w.from);
  EXPECT_EQ(w.camera(10).target, w.to);
  // The camera looks along the path: its yaw turns +y onto the walk's heading.
  EXPECT_NEAR(w.camera(5).yaw, -45.0f, 1e-4f);
  const float length = glm::length(w.to - w.from);
  EXPECT_LT(glm::length(w.cameraAt(0.5f * length).target - w.camera(5).target), 1e-4f);
}

TEST(BenchWalk, EmptyForestGivesAFiniteCamera) {
  const Walk w = walkAcross(core::ForestDesc{}, 8);
  const core::Camera c = w.camera(3);
  EXPECT_EQ(c.target, glm::vec3(0.0f, 0.0f, 3.0f));
  EXPECT_EQ(c.yaw, 0.0f);
}

TEST(BenchWalk, TheTestsWalkIsTheBenchCameraOnItsLine) {
  // tests/core/forest_walk.h: frame k is the walker 0.75 m per frame from (−80, −70) towards (80, 70).
  const core::Camera c = core::test::walkCamera(40);
  const glm::vec3 dir = glm::normalize(glm::vec3(160.0f, 140.0f, 0.0f));
  EXPECT_LT(glm::length(c.target - (glm::vec3(-80.0f, -70.0f, 3.0f) + 30.0f * dir)), 1e-4f);
  const core::Camera b = walkAcross(core::test::forest256(), 240).camera(0);
  EXPECT_EQ(c.pitch, b.pitch);
  EXPECT_EQ(c.distance, b.distance);
  EXPECT_EQ(c.fovY, b.fovY);
  EXPECT_EQ(c.farPlane, b.farPlane);
}

TEST(BenchTileForest, HoldsSideSquaredCopiesWithTheOriginalAtTheCentreAndNewSeeds) {
  const core::ForestDesc base = core::test::forest256();
  ASSERT_FALSE(base.trees.empty());
  EXPECT_EQ(tileForest(base, 1), base);
  const core::ForestDesc tiled = tileForest(base, 4);
  ASSERT_EQ(tiled.trees.size(), 16 * base.trees.size());
  EXPECT_EQ(tiled.winds.size(), 16 * base.winds.size());
  // Tile (1, 1) of 4 × 4 (row-major) is the centre-most: the original trees, unmoved, with their seeds.
  const size_t centre = (1 * 4 + 1) * base.trees.size();
  for (size_t i = 0; i < base.trees.size(); ++i) EXPECT_EQ(tiled.trees[centre + i], base.trees[i]);
  // Every copy has its own seeds (the copy in the first tile once had the original's).
  std::set<uint32_t> seeds;
  for (const core::TreeInstance& t : tiled.trees) seeds.insert(t.seed);
  std::set<uint32_t> baseSeeds;
  for (const core::TreeInstance& t : base.trees) baseSeeds.insert(t.seed);
  EXPECT_EQ(seeds.size(), 16 * baseSeeds.size());
  for (size_t i = 0; i < base.winds.size(); ++i) EXPECT_EQ(tiled.winds[5 * base.winds.size() + i], base.winds[i]);
  // Another tile: the same trees shifted by whole tiles, with other seeds.
  EXPECT_NE(tiled.trees[0].seed, base.trees[0].seed);
  EXPECT_EQ(tiled.trees[0].species, base.trees[0].species);
  EXPECT_LT(tiled.trees[0].transform.position.x, base.trees[0].transform.position.x);
}

}  // namespace
}  // namespace seedwood::bench
