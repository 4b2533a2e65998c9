// Tests for the runtime Forest's frame path (docs/performance.md): the triangle budget loop over a
// camera walk (docs/model.md §2.7, §7), output independent of the thread count, no heap allocation per frame
// once warm, physical branches never pruned by LOD (§2.6), and culled trees costing no meshing.
// No timings here: the figures are measured by `seedwood bench`.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "alloc_counter.h"
#include "mesh_measures.h"
#include "animation/animate_tree.h"
#include "forest/forest.h"
#include "mesh/build_mesh.h"
#include "io/load_scene.h"
#include "lod/lod_budget.h"
#include "lod/lod_view.h"
#include "parallel/thread_pool.h"

#include "forest_walk.h"

namespace seedwood::core {
namespace {

constexpr float kWidth = test::kWalkWidth, kHeight = test::kWalkHeight;
constexpr double kStep = test::kWalkStep;
using test::forest256;
using test::walkCamera;
using test::nearTreeBranch;

/// One frame: update the visible trees, then mesh them at the budget's G (same-frame count).
size_t frame(Forest& f, int k, double t, LodBudget& budget, Mesh& mesh) {
  const LodView view = makeLodView(walkCamera(k), kWidth, kHeight);
  f.update(t, kStep, view);
  mesh.clear();
  return f.appendMesh(view, &budget, mesh);
}

TEST(ForestPerf, BudgetLoop_ConvergesInAFewFramesAndHoldsDuringTheWalk) {
  Forest f(forest256());
  LodBudget budget;
  budget.targetTriangles = 120000;
  Mesh mesh;
  std::vector<double> ratio;
  for (int k = 0; k < 160; ++k) ratio.push_back(static_cast<double>(frame(f, k, k * kStep, budget, mesh)) / 120000.0);
  int settled = -1;
  for (int k = 0; k < static_cast<int>(ratio.size()) && settled < 0; ++k) {
    if (std::fabs(ratio[k] - 1.0) <= 0.10) settled = k;
  }
  EXPECT_GE(settled, 0);
  EXPECT_LE(settled, 8) << "frames to reach ±10 % from G = 1";
  double worst = 0;
  for (size_t k = static_cast<size_t>(std::max(settled, 0)); k < ratio.size(); ++k) {
    worst = std::max(worst, std::fabs(ratio[k] - 1.0));
  }
  EXPECT_LE(worst, 0.10) << "largest deviation from the budget after convergence";
  RecordProperty("framesToConverge", settled);
  std::printf("budget: within 10 %% from frame %d, worst deviation after %.1f %%\n", settled, 100.0 * worst);
}

TEST(ForestPerf, OneAndTwoThreads_GiveIdenticalPosesRecordsAndMeshBytes) {
  const ForestDesc desc = forest256();
  ThreadPool two(2);
  Forest a(desc), b(desc);
  b.setJobSystem(&two);
  LodBudget ba, bb;
  ba.targetTriangles = bb.targetTriangles = 100000;
  Mesh ma, mb;
  const auto [tree, branch] = nearTreeBranch(a, 10);
  for (int k = 0; k < 60; ++k) {
    if (k == 10) {
      const glm::vec3 tip = a.frames(tree)[branch].origin + glm::vec3(0.5f, 0.0f, 0.5f);
      ASSERT_TRUE(a.grab(tree, branch, tip));
      ASSERT_TRUE(b.grab(tree, branch, tip));
    }
    if (k == 30) a.release(), b.release();
    const size_t ta = frame(a, k, k * kStep, ba, ma);
    const size_t tb = frame(b, k, k * kStep, bb, mb);
    ASSERT_EQ(ta, tb) << "frame " << k;
    ASSERT_EQ(ba.factor, bb.factor);
    for (uint32_t t = 0; t < a.treeCount(); ++t) ASSERT_EQ(a.pose(TreeId{t}), b.pose(TreeId{t})) << t;
    ASSERT_EQ(a.physicalStore().entries(), b.physicalStore().entries());
    ASSERT_TRUE(test::sameMeshBytes(ma, mb)) << "frame " << k;
  }
  EXPECT_GT(a.physicalStore().size() + a.physicsSteps(), 0u) << "the grab ran physics";
}

TEST(ForestPerf, NoHeapAllocationPerFrameAfterWarmUp) {
  ThreadPool two(2);
  Forest f(forest256());
  f.setJobSystem(&two);
  LodBudget budget;
  budget.targetTriangles = 100000;
  Mesh mesh;
  const auto near = nearTreeBranch(f, 5);
  const TreeId tree = near.first;  // named, not a structured binding: clang 14 cannot capture those
  const BranchIndex branch = near.second;
  // Warm-up: the walk once, with a grab, so every buffer the walk needs has its capacity.
  auto play = [&](double t0, bool count) {
    for (int k = 0; k < 40; ++k) {
      if (k == 5) f.grab(tree, branch, f.frames(tree)[branch].origin + glm::vec3(0.5f, 0.0f, 0.5f));
      if (k == 20) f.release();
      if (count) test::gCountAllocations = true;
      frame(f, k, t0 + k * kStep, budget, mesh);
      test::gCountAllocations = false;
    }
  };
  play(0.0, false);
  mesh.bark.vertices.reserve(2 * mesh.bark.vertices.capacity());
  mesh.bark.indices.reserve(2 * mesh.bark.indices.capacity());
  mesh.leaves.vertices.reserve(2 * mesh.leaves.vertices.capacity());
  mesh.leaves.indices.reserve(2 * mesh.leaves.indices.capacity());
  test::gAllocations = 0;
  play(40 * kStep, true);  // the same walk again: update + LOD + meshing on 2 threads
  EXPECT_EQ(test::gAllocations, 0u);
  EXPECT_GT(mesh.triangleCount(), 0u);
}

TEST(ForestPerf, PhysicalAndBlendingBranches_AreNeverPrunedByLod) {
  Forest f(forest256());
  const auto [tree, branch] = nearTreeBranch(f, 0);
  ASSERT_TRUE(f.grab(tree, branch, f.frames(tree)[branch].origin + glm::vec3(0.5f, 0.0f, 0.5f)));
  // Far behind the tree so it is small on screen, yet inside the frustum.
  Camera cam = walkCamera(0);
  cam.target = f.bounds(tree).center;
  cam.distance = 200.0f;
  const LodView view = makeLodView(cam, kWidth, kHeight);
  Mesh mesh;
  int checkedPhysical = 0, checkedBlending = 0;
  for (int k = 0; k < 150; ++k) {
    if (k == 20) f.release();
    f.update(k * kStep, kStep, view);
    if (k > 20 && f.physicalStore().size() == 0) break;  // records freed: nothing is pinned any more
    mesh.clear();
    f.appendMesh(view, 0.01f, mesh);  // the smallest G: almost everything else drops
    const auto lod = f.branchLod(tree);
    ASSERT_FALSE(lod.empty()) << "the held tree is meshed, frame " << k << " physical records " << f.physicalStore().size();
    const Skeleton& s = f.skeleton(tree);
    for (BranchIndex b = 0; b < s.branches.size(); ++b) {
      const BranchMode m = f.branchMode(tree, b);
      if (m != BranchMode::Physical && m != BranchMode::Blending) continue;
      ASSERT_EQ(lod[b].scale, 1.0f) << "frame " << k << " branch " << b;
      for (BranchIndex p = s.branches[b].parent; p != kNoBranch; p = s.branches[p].parent) ASSERT_EQ(lod[p].scale, 1.0f);
      (m == BranchMode::Physical ? checkedPhysical : checkedBlending)++;
    }
  }
  EXPECT_GT(checkedPhysical, 0);
  EXPECT_GT(checkedBlending, 0) << "the release blended back within the frames run";
}

TEST(ForestPerf, CulledTrees_CostNoAnimationAndNoMeshing) {
  Forest f(forest256());
  Mesh mesh;
  // Looking out of the forest from its edge: nothing in view.
  Camera away;
  away.target = glm::vec3(0.0f, -400.0f, 3.0f);
  away.yaw = 180.0f;  // looking along −y, away from the forest
  away.distance = 5.0f;
  away.farPlane = 250.0f;
  const LodView none = makeLodView(away, kWidth, kHeight);
  f.update(0.0, kStep, none);
  f.appendMesh(none, 1.0f, mesh);
  EXPECT_EQ(f.animatedTrees(), 0u);
  EXPECT_EQ(f.meshedTrees(), 0u);
  EXPECT_EQ(mesh.triangleCount(), 0u);
  EXPECT_EQ(f.evaluatedJoints(), 0u);

  // Inside the walk: the trees outside the view are neither animated nor meshed, and the mesh holds exactly
  // the meshed trees' geometry.
  const LodView view = makeLodView(walkCamera(40), kWidth, kHeight);
  for (int k = 1; k < 4; ++k) f.update(k * kStep, kStep, view);
  mesh.clear();
  f.appendMesh(view, 1.0f, mesh);
  size_t culled = 0, expectedVertices = 0;
  for (uint32_t t = 0; t < f.treeCount(); ++t) {
    const TreeId id{t};
    if (f.branchLod(id).empty()) {
      ++culled;
      continue;
    }
    const MeshCounts c = meshCounts(f.skeleton(id), f.branchLod(id));
    expectedVertices += c.barkVertices + c.leafVertices;
  }
  EXPECT_GT(culled, f.treeCount() / 2);
  EXPECT_LT(f.animatedTrees(), f.treeCount());
  EXPECT_EQ(f.meshedTrees() + culled, f.treeCount());
  EXPECT_EQ(mesh.vertexCount(), expectedVertices);
}

}  // namespace
}  // namespace seedwood::core
