// The GPU path over a forest walk (docs/gpu-path.md): the posed rest meshes equal the CPU mesher's output for
// the same pose and LOD, the output is the same for 1 and 2 threads, rest meshes are rebuilt only past the
// hysteresis, and the first frame already holds the budget. No timings: `seedwood bench` measures them.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "forest/forest.h"
#include "forest/gpu_forest.h"
#include "io/load_scene.h"
#include "lod/lod_budget.h"
#include "lod/lod_view.h"
#include "mesh/packed_rest_mesh.h"
#include "mesh/pose_rest_mesh.h"
#include "skeleton/generate_skeleton.h"
#include "parallel/thread_pool.h"

#include "forest_walk.h"

namespace seedwood::core {
namespace {

constexpr float kWidth = test::kWalkWidth, kHeight = test::kWalkHeight;
constexpr double kStep = test::kWalkStep;
using test::forest256;
using test::walkCamera;
using test::nearTreeBranch;

size_t gpuFrame(Forest& f, GpuForest& g, int k, LodBudget& budget) {
  const LodView view = makeLodView(walkCamera(k), kWidth, kHeight);
  f.update(k * kStep, kStep, view);
  return g.prepare(f, view, budget);
}

bool sameBytes(const void* a, const void* b, size_t n) { return n == 0 || std::memcmp(a, b, n) == 0; }

/// A forest's settings with the memory bound by the view (ForestSettings::memory at its defaults).
ForestSettings boundedByView() {
  ForestSettings s;
  s.memory.boundByView = true;
  return s;
}

TEST(GpuForest, OneAndTwoThreads_GiveIdenticalRestMeshesAndPalettes) {
  const ForestDesc desc = forest256();
  ThreadPool two(2);
  Forest a(desc), b(desc);
  GpuForest ga, gb;
  b.setJobSystem(&two);
  gb.setJobSystem(&two);
  LodBudget ba, bb;
  ba.targetTriangles = bb.targetTriangles = 100000;
  const auto [tree, branch] = nearTreeBranch(a, 10);
  size_t rebuilt = 0, drawn = 0;
  for (int k = 0; k < 40; ++k) {
    if (k == 10) {
      const glm::vec3 tip = a.frames(tree)[branch].origin + glm::vec3(0.5f, 0.0f, 0.5f);
      ASSERT_TRUE(a.grab(tree, branch, tip));
      ASSERT_TRUE(b.grab(tree, branch, tip));
    }
    if (k == 25) a.release(), b.release();
    ASSERT_EQ(gpuFrame(a, ga, k, ba), gpuFrame(b, gb, k, bb)) << k;
    ASSERT_EQ(ba.factor, bb.factor);
    ASSERT_TRUE(std::equal(ga.drawn().begin(), ga.drawn().end(), gb.drawn().begin(), gb.drawn().end()));
    ASSERT_EQ(ga.palette().size(), gb.palette().size());
    ASSERT_TRUE(sameBytes(ga.palette().data(), gb.palette().data(), ga.palette().size_bytes())) << k;
    for (const uint32_t i : ga.drawn()) {
      // The packed vertices GpuForest keeps by default (the float ones released).
      const PackedRestMesh& ra = ga.packedRestMesh(TreeId{i});
      const PackedRestMesh& rb = gb.packedRestMesh(TreeId{i});
      ASSERT_EQ(ga.restVersion(TreeId{i}), gb.restVersion(TreeId{i}));
      ASSERT_EQ(ra.bark.size(), rb.bark.size());
      ASSERT_EQ(ra.leaves.size(), rb.leaves.size());
      ASSERT_EQ(ra.indices16, rb.indices16);
      ASSERT_EQ(ra.indices32, rb.indices32);
      ASSERT_GT(ra.bark.size() + ra.leaves.size(), 0u);
      ASSERT_EQ(ra.bark.size(), ga.restMesh(TreeId{i}).counts.barkVertices);
      ASSERT_TRUE(sameBytes(ra.bark.data(), rb.bark.data(), ra.bark.size() * sizeof(PackedBarkVertex)));
      ASSERT_TRUE(sameBytes(ra.leaves.data(), rb.leaves.data(), ra.leaves.size() * sizeof(PackedLeaf)));
      ASSERT_EQ(ga.restMesh(TreeId{i}).mesh.vertexCount(), 0u) << "float vertices released by default";
    }
    if (k >= 10) rebuilt += ga.rebuiltTrees(), drawn += ga.drawn().size();
  }
  // The hysteresis: a walk rebuilds a small share of the drawn trees per frame, not all of them.
  EXPECT_GT(drawn, 0u);
  EXPECT_LT(rebuilt * 4, drawn) << rebuilt << " rebuilds over " << drawn << " drawn trees";
}

TEST(GpuForest, PosedRestMeshesEqualTheCpuMeshOfTheSamePoseDuringAWalkWithAGrab) {
  Forest f(forest256());
  GpuForest g;
  g.settings().keepFloatVertices = true;
  LodBudget budget;
  budget.targetTriangles = 60000;
  const auto [tree, branch] = nearTreeBranch(f, 5);
  float worst = 0;
  size_t compared = 0;
  for (int k = 0; k < 24; ++k) {
    if (k == 5) {
      ASSERT_TRUE(f.grab(tree, branch, f.frames(tree)[branch].origin + glm::vec3(0.6f, 0.0f, 0.4f)));
    }
    gpuFrame(f, g, k, budget);
    if (k % 6 != 5) continue;
    for (const uint32_t i : g.drawn()) {
      const TreeId t{i};
      const RestMesh& rest = g.restMesh(t);
      // The packed form kept is packRestMesh of the float one.
      PackedRestMesh packed;
      packRestMesh(rest, packed);
      const PackedRestMesh& kept = g.packedRestMesh(t);
      ASSERT_TRUE(packed.bark.size() == kept.bark.size() && packed.leaves.size() == kept.leaves.size() &&
                  packed.indices16 == kept.indices16 && packed.indices32 == kept.indices32 &&
                  sameBytes(packed.bark.data(), kept.bark.data(), packed.bark.size() * sizeof(PackedBarkVertex)) &&
                  sameBytes(packed.leaves.data(), kept.leaves.data(), packed.leaves.size() * sizeof(PackedLeaf)))
          << "tree " << i;
      Mesh gpu, cpu;
      poseRestMesh(rest, g.palette().subspan(g.paletteOffset(t), rest.boneCount), gpu);
      std::vector<BranchLod> lod;
      rebaseLod(f.skeleton(t), f.frames(t), rest.lod, lod);
      buildMesh(f.skeleton(t), f.frames(t), f.scale(t), lod, f.leafCache(t), cpu);
      ASSERT_EQ(gpu.bark.indices, cpu.bark.indices);
      ASSERT_EQ(gpu.leaves.indices, cpu.leaves.indices);
      for (const auto part : {&Mesh::bark, &Mesh::leaves}) {
        const MeshPart& x = gpu.*part;
        const MeshPart& y = cpu.*part;
        ASSERT_EQ(x.vertices.size(), y.vertices.size());
        for (size_t v = 0; v < x.vertices.size(); ++v) {
          worst = std::max(worst, glm::length(x.vertices[v].position - y.vertices[v].position));
        }
      }
      ++compared;
    }
  }
  EXPECT_GT(compared, 20u);
  EXPECT_LT(worst, 2e-4f) << "m, over " << compared << " posed trees";  // world coordinates up to 100 m
}

TEST(GpuForest, FirstFrameHoldsTheBudget) {
  for (const size_t target : {60000u, 200000u}) {
    Forest f(forest256());
    GpuForest g;
    LodBudget budget;
    budget.targetTriangles = target;
    const size_t drawn = gpuFrame(f, g, 0, budget);
    EXPECT_NEAR(static_cast<double>(drawn) / static_cast<double>(target), 1.0, 0.10) << target;
  }
}

/// The rest meshes follow G only past the hysteresis: G is solved on each frame's predicted count, so the drawn
/// triangles hold the budget every frame of the walk, and follow a new budget at once (the editor changes it as
/// its frame cost moves). The old loop on the lagging drawn count drew 24,600 triangles at a 40,000 target.
TEST(GpuForest, HoldsTheBudgetEveryFrameOfAWalkAndFollowsANewOne) {
  Forest f(forest256());
  GpuForest g;
  LodBudget budget;
  size_t within5 = 0, within10 = 0, frames = 0, rebuilt = 0;
  for (int k = 0; k < 90; ++k) {
    budget.targetTriangles = k < 45 ? 40000 : 80000;
    const size_t drawn = gpuFrame(f, g, k, budget);
    const double ratio = static_cast<double>(drawn) / static_cast<double>(budget.targetTriangles);
    // A near tree's rest mesh is a step of several thousand triangles: a frame may miss by that step.
    EXPECT_NEAR(ratio, 1.0, 0.20) << "frame " << k << ": " << drawn << " triangles for " << budget.targetTriangles;
    within5 += std::fabs(ratio - 1.0) <= 0.05 ? 1 : 0;
    within10 += std::fabs(ratio - 1.0) <= 0.10 ? 1 : 0;
    rebuilt += g.rebuiltTrees();
    ++frames;
  }
  EXPECT_GE(within10, frames * 9 / 10) << "frames within 10 %";
  EXPECT_GE(within5, frames * 3 / 4) << "frames within 5 %";
  EXPECT_LT(rebuilt, frames * f.treeCount() / 20) << "the hysteresis still keeps most rest meshes";
}

/// A forest bounded by the view drops Leaf arrays at CPU meshing (a tree whose leaf cache holds what it draws). The
/// GPU path drawn after CPU frames restores those of the trees it rebuilds: its rest meshes are those of a forest
/// keeping everything, leaf for leaf (it used to miss the leaves whose ranks no cache held).
TEST(GpuForest, AfterCpuFramesABoundedForestGivesTheRestMeshesOfOneKeepingEverything) {
  const ForestDesc desc = forest256();
  ForestSettings boundedSettings = boundedByView();
  boundedSettings.memory.leafCacheBytes = size_t{1} << 20;  // heads for most trees: their Leaf arrays dropped
  Forest a(desc), b(desc, boundedSettings);
  LodBudget ca, cb;
  ca.targetTriangles = cb.targetTriangles = 80000;
  ca.lastFactor = cb.lastFactor = 1.0f;  // both forests' first frames alike
  Mesh ma, mb;
  for (int k = 0; k < 20; ++k) {
    const LodView view = makeLodView(walkCamera(k), kWidth, kHeight);
    a.update(k * kStep, kStep, view);
    b.update(k * kStep, kStep, view);
    ma.clear(), mb.clear();
    ASSERT_EQ(a.appendMesh(view, &ca, ma), b.appendMesh(view, &cb, mb)) << k;
  }
  size_t dropped = 0;
  for (uint32_t t = 0; t < b.treeCount(); ++t) {
    const TreeId id{t};
    if (b.treeResident(id) && b.skeleton(id).leaves.size() == 1 && a.skeleton(id).leaves.size() > 1) ++dropped;
  }
  ASSERT_GE(dropped, 3u) << "CPU frames dropped Leaf arrays";
  GpuForest ga, gb;
  ga.settings().keepFloatVertices = gb.settings().keepFloatVertices = true;
  LodBudget ba, bb;
  ba.targetTriangles = bb.targetTriangles = 120000;  // more detail than the CPU frames drew: more ranks
  size_t leaves = 0;
  for (int k = 20; k < 40; ++k) {
    ASSERT_EQ(gpuFrame(a, ga, k, ba), gpuFrame(b, gb, k, bb)) << k;
    ASSERT_TRUE(std::equal(ga.drawn().begin(), ga.drawn().end(), gb.drawn().begin(), gb.drawn().end())) << k;
    for (const uint32_t i : gb.rebuilt()) {
      const RestMesh& ra = ga.restMesh(TreeId{i});
      const RestMesh& rb = gb.restMesh(TreeId{i});
      ASSERT_EQ(ra.leaves.size(), rb.leaves.size()) << "frame " << k << " tree " << i;
      ASSERT_TRUE(sameBytes(ra.leaves.data(), rb.leaves.data(), ra.leaves.size() * sizeof(RestLeaf)))
          << "frame " << k << " tree " << i;
      leaves += rb.leaves.size();
    }
  }
  EXPECT_GT(leaves, 10000u);
}

/// A rebuild allowance spreads the optional rebuilds of a walk over frames: some are deferred, a deferred tree is
/// drawn with the rest mesh it had, the budget still holds, the output is the same on 1 and 2 threads, and once
/// the camera stops every deferred rebuild catches up.
TEST(GpuForest, RebuildAllowance_DefersOptionalRebuildsThatCatchUpOnceTheCameraStops) {
  const ForestDesc desc = forest256();
  ThreadPool two(2);
  Forest a(desc), b(desc);
  GpuForest ga, gb;
  b.setJobSystem(&two);
  gb.setJobSystem(&two);
  ga.settings().rebuildTriangles = gb.settings().rebuildTriangles = 4000;
  LodBudget ba, bb;
  ba.targetTriangles = bb.targetTriangles = 80000;
  size_t deferred = 0;
  std::vector<uint32_t> versions(desc.trees.size());
  for (int k = 0; k < 110; ++k) {
    const int at = std::min(k, 70);  // the camera stops at frame 70
    for (uint32_t i = 0; k > 0 && i < versions.size(); ++i) versions[i] = ga.restVersion(TreeId{i});
    const size_t drawn = gpuFrame(a, ga, at, ba);
    ASSERT_EQ(drawn, gpuFrame(b, gb, at, bb)) << k;
    ASSERT_TRUE(std::equal(ga.deferred().begin(), ga.deferred().end(), gb.deferred().begin(), gb.deferred().end()));
    ASSERT_TRUE(sameBytes(ga.palette().data(), gb.palette().data(), ga.palette().size_bytes())) << k;
    if (k > 0) {
      EXPECT_NEAR(static_cast<double>(drawn) / 80000.0, 1.0, 0.20) << "frame " << k;
    }
    for (const uint32_t i : ga.deferred()) {
      EXPECT_EQ(ga.restVersion(TreeId{i}), versions[i]) << "a deferred tree keeps its rest mesh";
      EXPECT_TRUE(std::binary_search(ga.drawn().begin(), ga.drawn().end(), i)) << "and is drawn with it";
      EXPECT_GT(ga.restMesh(TreeId{i}).triangleCount(), 0u);
    }
    if (k < 70) deferred += ga.deferred().size();
    if (k >= 100) {
      EXPECT_TRUE(ga.deferred().empty()) << "frame " << k << ": still deferring at a still camera";
    }
  }
  EXPECT_GT(deferred, 10u) << "the walk defers rebuilds";
}

bool sameGeometry(const RestMesh& a, const RestMesh& b) {
  const auto same = [](const auto& x, const auto& y) {
    using T = typename std::decay_t<decltype(x)>::value_type;
    return x.size() == y.size() && sameBytes(x.data(), y.data(), x.size() * sizeof(T));
  };
  return same(a.mesh.bark.vertices, b.mesh.bark.vertices) && same(a.mesh.bark.indices, b.mesh.bark.indices) &&
         same(a.mesh.leaves.vertices, b.mesh.leaves.vertices) && same(a.mesh.leaves.indices, b.mesh.leaves.indices) &&
         same(a.barkBranch, b.barkBranch) && same(a.leaves, b.leaves) && a.lod == b.lod;
}

/// The rest meshes of trees not drawn are bounded (GpuForestSettings::idleRestBytes, least recently drawn dropped
/// first), and a tree dropped and drawn again is rebuilt bit for bit: a forest dropping every idle rest mesh draws
/// the same rest meshes as one keeping all, every frame of a walk (at a fixed G, hysteresis 1 and no scale
/// tolerance, so that a kept rest mesh is what a rebuild would give). The accounting matches the capacities.
TEST(GpuForest, IdleRestMeshesAreDroppedWithinTheirBudgetAndComeBackBitIdentical) {
  const ForestDesc desc = forest256();
  ThreadPool two(2);
  Forest f(desc);
  f.setJobSystem(&two);
  GpuForest keep, drop, bounded;
  for (GpuForest* g : {&keep, &drop, &bounded}) {
    g->settings().keepFloatVertices = true;
    g->settings().hysteresis = 1.0f;
    g->settings().scaleTolerance = 0.0f;
  }
  drop.setJobSystem(&two);
  keep.settings().idleRestBytes = SIZE_MAX;
  drop.settings().idleRestBytes = 0;
  const size_t budget = size_t{3} << 20;
  bounded.settings().idleRestBytes = budget;
  std::vector<uint8_t> dropped(desc.trees.size(), 0);
  size_t comeBack = 0, largestKept = 0, largestDrop = 0;
  for (int frame = 0; frame < 48; ++frame) {  // 2.25 m a frame forwards, then back: trees leave the view and return
    const int k = 3 * (frame < 24 ? frame : 47 - frame);
    const LodView view = makeLodView(walkCamera(k), kWidth, kHeight);
    f.update(frame * kStep, kStep, view);
    constexpr float kG = 0.4f;  // about what the walk's budget gives
    const size_t a = keep.prepare(f, view, kG);
    ASSERT_EQ(a, drop.prepare(f, view, kG)) << k;
    ASSERT_EQ(a, bounded.prepare(f, view, kG)) << k;
    ASSERT_TRUE(std::equal(keep.drawn().begin(), keep.drawn().end(), drop.drawn().begin(), drop.drawn().end()));
    std::vector<uint8_t> drawnNow(desc.trees.size(), 0);
    size_t drawnBytes = 0;
    for (const uint32_t i : drop.drawn()) {
      const TreeId t{i};
      drawnNow[i] = 1;
      ASSERT_TRUE(sameGeometry(keep.restMesh(t), drop.restMesh(t))) << "frame " << k << " tree " << i;
      ASSERT_TRUE(sameGeometry(keep.restMesh(t), bounded.restMesh(t))) << "frame " << k << " tree " << i;
      drawnBytes += drop.restMesh(t).capacityBytes() + drop.packedRestMesh(t).capacityBytes();
      if (dropped[i] != 0) ++comeBack, dropped[i] = 0;
    }
    // What each holds: the drawn trees' rest meshes, and idle ones within the budget, by their capacities.
    size_t all = 0, idle = 0;
    for (uint32_t i = 0; i < f.treeCount(); ++i) {
      const size_t bytes = bounded.restMesh(TreeId{i}).capacityBytes() + bounded.packedRestMesh(TreeId{i}).capacityBytes();
      all += bytes;
      if (drawnNow[i] == 0) idle += bytes;
      if (drawnNow[i] != 0) continue;
      ASSERT_EQ(drop.restMesh(TreeId{i}).capacityBytes(), 0u) << "frame " << k << ": idle tree " << i << " kept";
      if (drop.restVersion(TreeId{i}) > 0) dropped[i] = 1;  // built once, not drawn now: dropped
    }
    size_t kept = 0;
    for (uint32_t i = 0; i < f.treeCount(); ++i) {
      kept += keep.restMesh(TreeId{i}).capacityBytes() + keep.packedRestMesh(TreeId{i}).capacityBytes();
    }
    EXPECT_EQ(keep.restMeshBytes(), kept) << k;
    EXPECT_EQ(drop.restMeshBytes(), drawnBytes) << k;
    EXPECT_EQ(bounded.restMeshBytes(), all) << k;
    EXPECT_LE(idle, budget) << k;
    largestKept = std::max(largestKept, keep.restMeshBytes());
    largestDrop = std::max(largestDrop, drop.restMeshBytes());
  }
  EXPECT_GT(comeBack, 3u) << "trees dropped and drawn again";
  EXPECT_LT(largestDrop, largestKept) << "dropping idle rest meshes bounds the memory";
}

bool samePacked(const PackedRestMesh& a, const PackedRestMesh& b) {
  return a.boxMin == b.boxMin && a.boxExtent == b.boxExtent && a.droopSin == b.droopSin && a.droopCos == b.droopCos &&
         a.leafReach == b.leafReach && a.bark.size() == b.bark.size() && a.leaves.size() == b.leaves.size() &&
         a.indices16 == b.indices16 && a.indices32 == b.indices32 &&
         sameBytes(a.bark.data(), b.bark.data(), a.bark.size() * sizeof(PackedBarkVertex)) &&
         sameBytes(a.leaves.data(), b.leaves.data(), a.leaves.size() * sizeof(PackedLeaf));
}

/// A GpuForest that only packs (the default: no float leaf quads, the largest build written into a buffer kept
/// between frames) gives the packed bytes of one keeping the float vertices, every frame of a walk with rebuilds;
/// and each kept float rest mesh packed whole (packRestMesh) gives them too.
TEST(GpuForest, PackingOnlyGivesThePackedBytesOfTheFloatRestMeshes) {
  Forest f(forest256());
  GpuForest packed, floats;
  floats.settings().keepFloatVertices = true;
  LodBudget ba, bb;
  ba.targetTriangles = bb.targetTriangles = 150000;
  size_t rebuilt = 0, large = 0;
  for (int k = 0; k < 40; ++k) {
    const LodView view = makeLodView(walkCamera(k), kWidth, kHeight);
    f.update(k * kStep, kStep, view);
    ASSERT_EQ(packed.prepare(f, view, ba), floats.prepare(f, view, bb)) << k;
    ASSERT_TRUE(std::equal(packed.rebuilt().begin(), packed.rebuilt().end(), floats.rebuilt().begin(),
                           floats.rebuilt().end())) << k;
    for (const uint32_t i : packed.rebuilt()) {
      const TreeId t{i};
      ASSERT_TRUE(samePacked(packed.packedRestMesh(t), floats.packedRestMesh(t))) << "frame " << k << " tree " << i;
      PackedRestMesh whole;
      packRestMesh(floats.restMesh(t), whole);
      ASSERT_TRUE(samePacked(whole, floats.packedRestMesh(t))) << "frame " << k << " tree " << i;
      EXPECT_EQ(packed.restMesh(t).mesh.vertexCount(), 0u);
      ++rebuilt;
      if (packed.restMesh(t).vertexCount() >= 16384) ++large;
    }
  }
  EXPECT_GT(rebuilt, 40u);
  EXPECT_GT(large, 2u) << "builds through the kept buffer";
}

/// A forest bounded by the view, drawn through the GPU path only: a far tree's rebuild reads the head of its leaf
/// cache (Forest::prepareLeaves), a near tree's the ranks its cache lacks generated leaf by leaf, never a whole
/// Leaf array, which the forest then drops; the packed rest meshes are those of a forest keeping everything,
/// every frame.
TEST(GpuForest, ABoundedForestBuildsFromHeadsAndGeneratedLeavesWithTheSameBytes) {
  const ForestDesc desc = forest256();
  Forest a(desc), b(desc, boundedByView());
  GpuForest ga, gb;
  LodBudget ba, bb;
  ba.targetTriangles = bb.targetTriangles = 150000;
  size_t compared = 0, regenerated = 0;
  for (int k = 0; k < 40; ++k) {
    ASSERT_EQ(gpuFrame(a, ga, k, ba), gpuFrame(b, gb, k, bb)) << k;
    regenerated += b.buildStats().leafArrays;
    ASSERT_TRUE(std::equal(ga.drawn().begin(), ga.drawn().end(), gb.drawn().begin(), gb.drawn().end())) << k;
    for (const uint32_t i : gb.rebuilt()) {
      ASSERT_TRUE(samePacked(ga.packedRestMesh(TreeId{i}), gb.packedRestMesh(TreeId{i}))) << "frame " << k << " tree " << i;
      ++compared;
    }
  }
  // Near trees too: the ranks their caches lack are generated leaf by leaf (Forest::leafSource), so the GPU path
  // never brings a dropped Leaf array back.
  EXPECT_EQ(regenerated, 0u) << "Leaf arrays regenerated for rest-mesh rebuilds";
  size_t headsWithoutArrays = 0;
  for (const uint32_t i : gb.drawn()) {
    const TreeId t{i};
    if (b.leafCache(t).headOnly() && !b.leafCache(t).leaves.empty() && b.skeleton(t).leaves.size() == 1) {
      ++headsWithoutArrays;
    }
  }
  EXPECT_GT(compared, 100u);
  EXPECT_GT(headsWithoutArrays, 10u) << "drawn trees built from their heads, their Leaf arrays dropped";
}

/// A far tree whose Leaf array the bound dropped gets the head of its leaf cache without the array coming back:
/// each head leaf is regenerated alone (BranchLeafGenerator), and the head is the one its full skeleton gives.
TEST(GpuForest, AHeadIsBuiltWithoutRegeneratingADroppedLeafArray) {
  const ForestDesc desc = forest256();
  Forest f(desc, boundedByView());
  GpuForest g;
  LodBudget budget;
  budget.targetTriangles = 150000;
  for (int k = 0; k < 30; ++k) gpuFrame(f, g, k, budget);
  std::vector<uint32_t> dropped;
  for (uint32_t i = 0; i < f.treeCount(); ++i) {
    const TreeId t{i};
    if (f.treeResident(t) && f.skeleton(t).leaves.size() == 1 && skeletonLeafCount(f.skeleton(t)) > 1 &&
        f.leafCache(t).leaves.empty()) {
      dropped.push_back(i);
    }
  }
  ASSERT_GT(dropped.size(), 3u) << "resident trees whose Leaf array was dropped and which hold no cache";
  const std::vector<uint32_t> ranks(dropped.size(), 2);  // far trees: two leaf ranks a branch at most
  const ForestBuildStats before = f.buildStats();
  f.prepareLeaves(dropped, ranks);
  EXPECT_EQ(f.buildStats().leafArrays, before.leafArrays) << "no Leaf array regenerated";
  for (const uint32_t i : dropped) {
    const TreeId t{i};
    const TreeInstance& tree = desc.trees[i];
    const Skeleton full = generateSkeleton(desc.species[tree.species].params, tree.seed);
    LeafCache expected;
    cacheLeafHeads(full, expected);
    const LeafCache& head = f.leafCache(t);
    EXPECT_EQ(f.skeleton(t).leaves.size(), 1u) << i;
    ASSERT_TRUE(head.headOnly()) << i;
    ASSERT_EQ(head.head, expected.head) << i;
    ASSERT_EQ(head.leaves.size(), expected.leaves.size()) << i;
    ASSERT_TRUE(sameBytes(head.leaves.data(), expected.leaves.data(), head.leaves.size() * sizeof(LeafLocal))) << i;
  }
}

/// A game uploads a rest mesh once and may drop the CPU copy (GpuForest::releaseRestVertices): the trees keep
/// drawing with the same palettes, counts and rebuild decisions as with the vertices kept.
TEST(GpuForest, ReleasedRestVerticesKeepTheSamePalettesAndDecisions) {
  const ForestDesc desc = forest256();
  Forest a(desc), b(desc);
  GpuForest ga, gb;
  // Every rest mesh kept: an idle budget would drop other trees from the lighter one.
  ga.settings().idleRestBytes = gb.settings().idleRestBytes = SIZE_MAX;
  ga.settings().keepFloatVertices = gb.settings().keepFloatVertices = true;
  LodBudget ba, bb;
  ba.targetTriangles = bb.targetTriangles = 80000;
  size_t released = 0;
  for (int k = 0; k < 40; ++k) {
    ASSERT_EQ(gpuFrame(a, ga, k, ba), gpuFrame(b, gb, k, bb)) << k;
    ASSERT_EQ(ba.factor, bb.factor) << k;
    ASSERT_TRUE(std::equal(ga.rebuilt().begin(), ga.rebuilt().end(), gb.rebuilt().begin(), gb.rebuilt().end())) << k;
    ASSERT_EQ(ga.palette().size(), gb.palette().size());
    ASSERT_TRUE(sameBytes(ga.palette().data(), gb.palette().data(), ga.palette().size_bytes())) << k;
    for (const uint32_t i : gb.rebuilt()) {
      ASSERT_TRUE(sameGeometry(ga.restMesh(TreeId{i}), gb.restMesh(TreeId{i})));
      gb.releaseRestVertices(TreeId{i});  // "uploaded"
      ASSERT_EQ(gb.restMesh(TreeId{i}).mesh.vertexCount(), 0u);
      ASSERT_EQ(gb.packedRestMesh(TreeId{i}).capacityBytes(), 0u);
      ASSERT_EQ(gb.restMesh(TreeId{i}).vertexCount(), ga.restMesh(TreeId{i}).mesh.vertexCount());
      ++released;
    }
    ASSERT_LE(gb.restMeshBytes(), ga.restMeshBytes());
  }
  EXPECT_GT(released, 20u);
  EXPECT_LT(gb.restMeshBytes() * 2, ga.restMeshBytes());
}

}  // namespace
}  // namespace seedwood::core
