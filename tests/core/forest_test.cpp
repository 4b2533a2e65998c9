// docs/model.md §7 E6 (256-tree forest: pick and grab any branch, physics only where grabbed), determinism,
// save/restore and the skeleton cache of the runtime Forest.
#include <cmath>
#include <cstdio>
#include <numbers>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "animation/animate_tree.h"
#include "forest/forest.h"
#include "forest/forest_state.h"
#include "mesh/build_mesh.h"
#include "forest/picking.h"
#include "math/hash.h"
#include "skeleton/centerline.h"
#include "test_species.h"

namespace seedwood::core {
namespace {

ForestDesc gridForest(int side, float spacing) {
  ForestDesc d;
  SpeciesParams sp = test::regularSpecies();
  sp.trunkLength = 5;
  d.species.push_back(SpeciesEntry{"regular", "", sp});
  d.species.push_back(SpeciesEntry{"natural", "", test::naturalSpecies()});
  for (int y = 0; y < side; ++y) {
    for (int x = 0; x < side; ++x) {
      const uint32_t i = static_cast<uint32_t>(y * side + x);
      d.trees.push_back(TreeInstance{i % 2, i + 1, Transform{{x * spacing, y * spacing, 0}, 37.0f * i, 0.8f + 0.05f * (i % 5)}});
    }
  }
  WindPrimitive w;
  w.radius = 25;
  w.force = {0.9f, 0.3f, 0};
  w.pulsation = 2.0f;
  w.mean = 0.3f;
  w.turbulence = 0.2f;
  w.trajectory.keys = {TrajectoryKey{0, {0, 0}}, TrajectoryKey{20, {side * spacing, side * spacing}}};
  w.trajectory.interpolation = Interpolation::CatmullRom;
  d.winds.push_back(w);
  d.camera.target = {side * spacing * 0.5f, side * spacing * 0.5f, 3};
  d.camera.distance = 60;
  return d;
}

uint64_t hashForest(const Forest& f) {
  Hasher h;
  for (uint32_t t = 0; t < f.treeCount(); ++t) {
    for (float v : f.pose(TreeId{t}).theta) h.value(v);
    for (float v : f.pose(TreeId{t}).phi) h.value(v);
  }
  for (const PhysicalEntry& e : f.physicalStore().entries()) {
    h.value(e.key.tree);
    h.value(e.key.branch);
    h.value(e.record);
  }
  return h.digest();
}

/// A scripted session: wind, a grab moved around, a release. Returns one hash per frame.
std::vector<uint64_t> scriptedSession(Forest& f, int fromFrame, int toFrame) {
  std::vector<uint64_t> hashes;
  const double dt = 1.0 / 60.0;
  for (int k = fromFrame; k < toFrame; ++k) {
    if (k == 30) f.grab(TreeId{5}, 7, f.frames(TreeId{5})[7].origin + glm::vec3(0.5f, 0.5f, 0));
    if (k > 30 && k < 120) f.moveGrab(f.frames(TreeId{5})[7].origin + glm::vec3(0.5f, 0.5f + 0.01f * (k - 30), 0));
    if (k == 120) f.release();
    f.update(k * dt, k ? dt : 0.0, unculledView(f.desc().camera));
    hashes.push_back(hashForest(f));
  }
  return hashes;
}

}  // namespace

TEST(Forest, AnyBranchOfA256TreeForestCanBePickedAndGrabbed) {
  Forest f(gridForest(16, 9.0f));
  ASSERT_EQ(f.treeCount(), 256u);
  f.update(0.5, 0.5, unculledView(f.desc().camera));
  uint32_t tried = 0, exact = 0;
  for (uint32_t t = 0; t < 256; t += 17) {
    const Skeleton& s = f.skeleton(TreeId{t});
    for (BranchIndex b = 0; b < s.branches.size(); b += 7) {
      const BranchFrame& fr = f.frames(TreeId{t})[b];
      const Branch& br = s.branches[b];
      const glm::vec3 mid = fr.origin + f.scale(TreeId{t}) * (fr.rotation * centerlinePoint(br, 0.5f * br.length));
      const glm::vec3 side = fr.rotation[0];  // perpendicular to the branch
      const Ray ray{mid + 0.15f * side, -side};
      const auto hit = pickBranch(f, ray, 0.02f);
      ASSERT_TRUE(hit.has_value()) << "tree " << t << " branch " << b;
      EXPECT_EQ(hit->tree.value, t);
      ++tried;
      exact += hit->branch == b ? 1 : 0;
    }
  }
  std::printf("picked %u branches, %u exactly the aimed one (others: a closer branch of the same tree)\n", tried, exact);
  EXPECT_GT(exact, tried * 8 / 10);

  // A camera ray through the screen centre hits something and can be grabbed; only that tree gets records.
  Camera cam = f.desc().camera;
  cam.target = f.frames(TreeId{119})[0].origin + glm::vec3(0, 0, 2);
  cam.distance = 6;
  const auto hit = pickBranch(f, cameraRay(cam, 400, 300, 800, 600));
  ASSERT_TRUE(hit.has_value());
  ASSERT_TRUE(f.grab(hit->tree, hit->branch, hit->point + glm::vec3(0.3f, 0, 0)));
  for (int k = 1; k <= 30; ++k) f.update(0.5 + k / 60.0, 1 / 60.0, unculledView(f.desc().camera));
  EXPECT_GT(f.physicalStore().size(), 0u);
  EXPECT_EQ(f.physicalStore().countTree(hit->tree.value), f.physicalStore().size());
  EXPECT_EQ(f.branchMode(hit->tree, hit->branch), BranchMode::Physical);
  EXPECT_EQ(f.grabbedTree(), hit->tree);
}

TEST(Forest, SameSimulationTwiceGivesTheSameTraceBitForBit) {
  Forest a(gridForest(4, 8.0f)), b(gridForest(4, 8.0f));
  EXPECT_EQ(scriptedSession(a, 0, 400), scriptedSession(b, 0, 400));
}

TEST(Forest, SaveAndRestoreReplaysBitForBit) {
  Forest f(gridForest(4, 8.0f));
  scriptedSession(f, 0, 60);  // mid-grab
  const ForestState saved = f.saveState();
  EXPECT_GT(saved.records.size(), 0u);
  const std::vector<uint64_t> first = scriptedSession(f, 60, 200);
  f.restoreState(saved);
  EXPECT_EQ(scriptedSession(f, 60, 200), first);
}

TEST(Forest, SetDescRegeneratesOnlyChangedTrees) {
  ForestDesc d = gridForest(2, 8.0f);
  Forest f(d);
  f.grab(TreeId{0}, 0, f.frames(TreeId{0})[0].origin + glm::vec3(1, 0, 3));
  for (int k = 0; k < 10; ++k) f.update(k / 60.0, 1 / 60.0, unculledView(d.camera));
  EXPECT_GT(f.physicalStore().countTree(0), 0u);
  const uint64_t h1 = hashSkeleton(f.skeleton(TreeId{1}));
  const uint64_t h3 = hashSkeleton(f.skeleton(TreeId{3}));
  const TreeAnimation anim0 = f.animation(TreeId{0});
  d.trees[3].seed = 999;
  f.setDesc(d);
  EXPECT_EQ(hashSkeleton(f.skeleton(TreeId{1})), h1);
  EXPECT_NE(hashSkeleton(f.skeleton(TreeId{3})), h3);
  EXPECT_EQ(f.animation(TreeId{0}), anim0) << "unchanged trees keep their state";
  d.trees[0].transform.position.x += 1;
  f.setDesc(d);
  EXPECT_EQ(f.physicalStore().countTree(0), 0u) << "a changed tree drops its records";
  EXPECT_FALSE(f.grabbedTree().has_value());
}

TEST(Forest, FramesAreExactlyForwardKinematicsOfThePose) {
  Forest f(gridForest(3, 8.0f));
  for (int k = 0; k < 40; ++k) f.update(k / 30.0, 1 / 30.0, unculledView(f.desc().camera));
  std::vector<BranchFrame> fk;
  for (uint32_t t = 0; t < f.treeCount(); ++t) {
    const TreeId id{t};
    forwardKinematics(f.skeleton(id), f.pose(id), instanceFrame(f.desc().trees[t].transform), f.scale(id), fk);
    ASSERT_EQ(fk.size(), f.frames(id).size());
    for (size_t i = 0; i < fk.size(); ++i) {
      ASSERT_EQ(fk[i].origin, f.frames(id)[i].origin);
      ASSERT_EQ(fk[i].rotation, f.frames(id)[i].rotation);
    }
  }
}

TEST(Forest, MeshesEveryTreeInItsCurrentPose) {
  Forest f(gridForest(2, 8.0f));
  f.update(1.0, 1.0, unculledView(f.desc().camera));
  Mesh all;
  f.appendMesh(unculledView(f.desc().camera), MeshDetail{}, all);
  size_t vertices = 0;
  for (uint32_t t = 0; t < f.treeCount(); ++t) {
    Mesh one;
    buildMesh(f.skeleton(TreeId{t}), f.frames(TreeId{t}), f.scale(TreeId{t}), MeshDetail{}, one);
    vertices += one.vertexCount();
  }
  EXPECT_EQ(all.vertexCount(), vertices);
  EXPECT_GT(all.triangleCount(), 0u);
}

}  // namespace seedwood::core
