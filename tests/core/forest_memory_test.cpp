// Tests of a Forest's memory (docs/performance.md, "Memory"): the accounting of Forest::memoryUse against the
// bytes the heap holds for it, and the bound by what is seen (ForestMemorySettings): trees built when first
// needed, idle trees reduced to compact state and rebuilt bit-identical, the grabbed tree and trees holding
// physical records never reduced, identical output for 1 and 2 threads. No timings here.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "alloc_counter.h"
#include "mesh_measures.h"
#include "animation/physical_store.h"
#include "forest/forest.h"
#include "io/load_scene.h"
#include "lod/lod_budget.h"
#include "lod/lod_view.h"
#include "lod/leaf_thinning.h"
#include "lod/select_lod.h"
#include "mesh/build_mesh.h"
#include "mesh/rest_mesh.h"
#include "lod/tree_bounds.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/generate_skeleton.h"
#include "skeleton/pose.h"
#include "skeleton/reach_bound.h"
#include "parallel/thread_pool.h"

#include "forest_walk.h"

namespace seedwood::core {
namespace {

constexpr float kWidth = test::kWalkWidth, kHeight = test::kWalkHeight;
constexpr double kStep = test::kWalkStep;
using test::forest256;

/// Frame k of a walk that goes forward for 30 frames, looks back for 30 (the trees it passed come into view
/// again), then forward again: trees leave the view and come back.
Camera turningCamera(int k) {
  const glm::vec3 from(-60.0f, -50.0f, 3.0f), dir = glm::normalize(glm::vec3(160.0f, 140.0f, 0.0f));
  Camera c;
  c.target = from + 1.0f * static_cast<float>(std::min(k, 30)) * dir;
  c.yaw = glm::degrees(std::atan2(-dir.x, dir.y)) + ((k / 30) % 2 == 1 ? 180.0f : 0.0f);
  c.pitch = 8.0f;
  c.distance = 10.0f;
  c.fovY = 60.0f;
  c.farPlane = 250.0f;
  return c;
}

ForestSettings bounded(size_t idleBytes, size_t leafCacheBytes) {
  ForestSettings s;
  s.memory.boundByView = true;
  s.memory.idleBytes = idleBytes;
  s.memory.leafCacheBytes = leafCacheBytes;
  return s;
}

/// forest256 kept whole (a) and bounded by the view with no idle bytes and 2 MB of leaf caches (b), both on two
/// threads, with budgets that have run before (the bounded forest's first-frame solve, which the other lacks, off).
struct BoundedPair {
  ForestDesc desc = forest256();
  ThreadPool two{2};
  Forest a{desc}, b{desc, bounded(0, size_t{2} << 20)};
  LodBudget ba, bb;
  BoundedPair() {
    a.setJobSystem(&two);
    b.setJobSystem(&two);
    ba.lastFactor = bb.lastFactor = 1.0f;
  }
};

size_t frame(Forest& f, const Camera& cam, double t, LodBudget& budget, Mesh& mesh) {
  const LodView view = makeLodView(cam, kWidth, kHeight);
  f.update(t, kStep, view);
  mesh.clear();
  return f.appendMesh(view, &budget, mesh);
}

size_t meshCapacityBytes(const Mesh& m) {
  return m.bark.vertices.capacity() * sizeof(MeshVertex) + m.bark.indices.capacity() * sizeof(uint32_t) +
         m.leaves.vertices.capacity() * sizeof(MeshVertex) + m.leaves.indices.capacity() * sizeof(uint32_t);
}

/// The heap bytes a forest holds after a few frames of the walk against its own accounting.
void expectAccountingMatchesHeap(const ForestSettings& settings) {
  const ForestDesc desc = forest256();
  Mesh mesh;
  mesh.bark.vertices.reserve(400000), mesh.bark.indices.reserve(1200000);
  mesh.leaves.vertices.reserve(400000), mesh.leaves.indices.reserve(600000);
  LodBudget budget;
  budget.targetTriangles = 100000;
  {
    // One-time statics of the process (first use of some library paths) are not the forest's.
    ForestDesc one = desc;
    one.trees.resize(1);
    Forest warm(one, settings);
    LodBudget b = budget;
    Mesh m;
    frame(warm, turningCamera(0), 0.0, b, m);
  }
  const size_t before = test::gLiveBytes.load();
  auto f = std::make_unique<Forest>(desc, settings);  // on the calling thread: a pool keeps job storage of its own
  for (int k = 0; k < 40; ++k) frame(*f, turningCamera(k), k * kStep, budget, mesh);
  ASSERT_LE(meshCapacityBytes(mesh), size_t{400000} * 2 * sizeof(MeshVertex) + 1800000 * sizeof(uint32_t))
      << "the output mesh grew: it would be counted as the forest's";
  const double live = static_cast<double>(test::gLiveBytes.load() - before);
  const ForestMemory m = f->memoryUse();
  const double accounted = static_cast<double>(m.total() + sizeof(Forest));
  // The heap rounds every block up (malloc_usable_size); the accounting counts capacities. A few per cent.
  EXPECT_GT(live, 0.0);
  EXPECT_NEAR(accounted / live, 1.0, 0.03) << "live " << live << " accounted " << accounted << " skeletons "
                                           << m.skeletons << " leaf caches " << m.leafCaches << " animation "
                                           << m.animation << " mesh " << m.meshBuffers << " other " << m.other;
  EXPECT_LE(accounted, live) << "capacities never exceed what the heap gave";
  EXPECT_EQ(m.trees, desc.trees.size());
  EXPECT_GT(m.skeletons, 0u);
  EXPECT_GT(m.animation, 0u);
  EXPECT_GT(m.meshBuffers, 0u);
  // Releasing the forest gives the accounted bytes back.
  f.reset();
  EXPECT_LE(test::gLiveBytes.load(), before + 65536);
}

TEST(ForestMemory, MemoryUse_MatchesTheHeapBytesOfAForestKeepingEverything) {
  ForestSettings s;
  expectAccountingMatchesHeap(s);
}

TEST(ForestMemory, MemoryUse_MatchesTheHeapBytesOfABoundedForest) {
  expectAccountingMatchesHeap(bounded(size_t{4} << 20, size_t{4} << 20));
}

TEST(ForestMemory, MemoryUse_SplitsByKindFromTheBuffers) {
  Forest f(forest256());
  const ForestMemory m = f.memoryUse();
  size_t skeletons = 0, leafCaches = 0;
  for (uint32_t t = 0; t < f.treeCount(); ++t) {
    const Skeleton& s = f.skeleton(TreeId{t});
    skeletons += s.branches.capacity() * sizeof(Branch) + s.leaves.capacity() * sizeof(Leaf);
    const LeafCache& c = f.leafCache(TreeId{t});
    leafCaches += c.leaves.capacity() * sizeof(LeafLocal) + (c.head.capacity() + c.tail.capacity()) * sizeof(uint32_t);
  }
  EXPECT_EQ(m.leafCaches, leafCaches);
  EXPECT_GT(m.skeletons, skeletons) << "the skeletons' caches count with them";
  EXPECT_LT(m.skeletons, 3 * skeletons);
  EXPECT_EQ(m.residentTrees, f.treeCount());
  EXPECT_EQ(m.leafCachedTrees, f.treeCount());
}

TEST(ForestMemory, Bounded_BuildsNothingUntilAnUpdateNeedsIt) {
  Forest f(forest256(), bounded(0, size_t{4} << 20));
  const ForestMemory empty = f.memoryUse();
  EXPECT_EQ(empty.residentTrees, 0u);
  EXPECT_EQ(empty.skeletons, 0u);
  EXPECT_EQ(empty.leafCaches, 0u);
  LodBudget budget;
  budget.targetTriangles = 100000;
  Mesh mesh;
  frame(f, turningCamera(0), 0.0, budget, mesh);
  const ForestMemory m = f.memoryUse();
  EXPECT_GT(f.animatedTrees(), 0u);
  EXPECT_LT(f.animatedTrees(), f.treeCount() / 2);
  EXPECT_EQ(m.residentTrees, f.animatedTrees()) << "an idle bound of 0: only the trees in view stay built";
  for (uint32_t t = 0; t < f.treeCount(); ++t) {
    EXPECT_EQ(f.treeResident(TreeId{t}), f.treeAnimated(TreeId{t})) << t;
  }
  EXPECT_GT(m.leafCachedTrees, 0u);
  EXPECT_LE(m.leafCaches, size_t{4} << 20);
  Forest eager(forest256());
  EXPECT_LT(3 * m.total(), eager.memoryUse().total());
}

/// A bounded forest against one keeping everything, over the turning walk with a grab: every frame the same
/// triangles, mesh bytes, poses, frames and records, while the bounded one reduces and rebuilds trees.
TEST(ForestMemory, Bounded_ReducedAndRebuiltTreesGiveTheSameFrameBytes) {
  BoundedPair pair;
  const ForestDesc& desc = pair.desc;
  Forest &a = pair.a, &b = pair.b;
  LodBudget &ba = pair.ba, &bb = pair.bb;
  ba.targetTriangles = bb.targetTriangles = 100000;
  Mesh ma, mb;
  std::vector<uint8_t> wasResident(desc.trees.size(), 0), wasReduced(desc.trees.size(), 0);
  std::vector<uint8_t> leafArrayWasDropped(desc.trees.size(), 0);
  size_t rebuilt = 0, droppedLeafArrays = 0, restoredLeafArrays = 0, generatedDraws = 0;
  std::optional<TreeId> held;
  for (int k = 0; k < 90; ++k) {
    const Camera cam = turningCamera(k);
    if (k == 8) {
      // Grab a depth-2 branch of the largest tree in view.
      size_t most = 0;
      for (uint32_t t = 0; t < a.treeCount(); ++t) {
        if (b.treeAnimated(TreeId{t}) && a.skeleton(TreeId{t}).branches.size() > most) {
          most = a.skeleton(TreeId{t}).branches.size();
          held = TreeId{t};
        }
      }
      ASSERT_TRUE(held.has_value());
      const Skeleton& s = a.skeleton(*held);
      BranchIndex br = 0;
      while (br < s.branches.size() && s.branches[br].depth != 2) ++br;
      const glm::vec3 target = a.frames(*held)[br].origin + glm::vec3(0.5f, 0.0f, 0.5f);
      ASSERT_TRUE(a.grab(*held, br, target));
      ASSERT_TRUE(b.grab(*held, br, target));
    }
    if (k == 40) a.release(), b.release();
    const size_t ta = frame(a, cam, k * kStep, ba, ma);
    const size_t tb = frame(b, cam, k * kStep, bb, mb);
    ASSERT_EQ(ta, tb) << "frame " << k;
    ASSERT_EQ(ba.factor, bb.factor) << "frame " << k;
    ASSERT_TRUE(test::sameMeshBytes(ma, mb)) << "frame " << k;
    ASSERT_EQ(a.physicalStore().entries(), b.physicalStore().entries()) << "frame " << k;
    for (uint32_t t = 0; t < a.treeCount(); ++t) {
      const TreeId id{t};
      ASSERT_EQ(a.treeAnimated(id), b.treeAnimated(id)) << "frame " << k << " tree " << t;
      // The sphere an unbuilt tree is culled by holds the tree's bounds in every pose of the walk (the grab too).
      const TreeInstance& inst = desc.trees[t];
      const glm::vec3 root = a.frames(id).empty() ? inst.transform.position : a.frames(id)[0].origin;
      ASSERT_LE(glm::length(a.bounds(id).center - root) + a.bounds(id).radius,
                treeBoundsRadiusBound(desc.species[inst.species].params, inst.transform.scale))
          << "frame " << k << " tree " << t;
      if (b.treeResident(id)) {
        ASSERT_EQ(a.pose(id), b.pose(id)) << "frame " << k << " tree " << t;
        ASSERT_EQ(a.frames(id).size(), b.frames(id).size());
        ASSERT_TRUE(std::equal(a.frames(id).begin(), a.frames(id).end(), b.frames(id).begin(),
                               [](const BranchFrame& x, const BranchFrame& y) {
                                 return x.origin == y.origin && x.rotation == y.rotation;
                               }))
            << "frame " << k << " tree " << t;
        ASSERT_EQ(a.bounds(id).center, b.bounds(id).center);
        ASSERT_EQ(a.bounds(id).radius, b.bounds(id).radius);
        if (wasReduced[t] != 0) ++rebuilt, wasReduced[t] = 0;
        wasResident[t] = 1;
        // A resident tree may hold its first leaf only (its leaf cache holds what it draws, or it is not drawn).
        const size_t leaves = b.skeleton(id).leaves.size();
        ASSERT_EQ(skeletonLeafCount(b.skeleton(id)), a.skeleton(id).leaves.size());
        if (leaves < a.skeleton(id).leaves.size()) {
          ASSERT_EQ(leaves, 1u);
          ASSERT_EQ(b.skeleton(id).leaves.front().size, a.skeleton(id).leaves.front().size);
          droppedLeafArrays += leafArrayWasDropped[t] == 0 ? 1 : 0;
          leafArrayWasDropped[t] = 1;
        } else if (leafArrayWasDropped[t] != 0) {
          ASSERT_EQ(hashSkeleton(a.skeleton(id)), hashSkeleton(b.skeleton(id))) << "frame " << k << " tree " << t;
          ++restoredLeafArrays, leafArrayWasDropped[t] = 0;
        }
      } else {
        ASSERT_FALSE(b.treeAnimated(id));
        if (wasResident[t] != 0) wasReduced[t] = 1;
        if (!b.pose(id).theta.empty()) {
          ASSERT_EQ(a.pose(id), b.pose(id)) << "a reduced tree keeps its pose";
        }
      }
    }
    if (held) {
      ASSERT_TRUE(b.treeResident(*held)) << "frame " << k;
    }
    // Trees drawing more leaves than a cache head holds, their Leaf array never made (built without it) or dropped:
    // the mesher generated the ranks they draw, and the bytes above are those of the forest keeping everything.
    for (const TreeDraw& d : b.drawnTrees()) {
      const LeafCache& cache = b.leafCache(d.tree);
      if (b.skeleton(d.tree).leaves.size() > 1 || (!cache.leaves.empty() && !cache.headOnly())) continue;
      size_t headLeaves = 0;
      for (const Branch& br : b.skeleton(d.tree).branches) headLeaves += std::min(br.leafCount, LeafCache::kHeadRanks);
      generatedDraws += d.leafVertices.count / 4 > headLeaves ? 1 : 0;
    }
  }
  EXPECT_GT(generatedDraws, 10u) << "trees drew leaves generated one by one, with no Leaf array";
  EXPECT_GT(rebuilt, 10u) << "trees were reduced and rebuilt on the walk";
  EXPECT_GT(droppedLeafArrays, 10u) << "resident trees dropped their Leaf arrays";
  EXPECT_EQ(restoredLeafArrays, 0u) << "meshing with LOD makes no Leaf array: it generates the ranks caches lack";
  EXPECT_LT(b.memoryUse().total(), a.memoryUse().total() / 3);
}

/// Meshing at a uniform detail (MeshDetail: every leaf tested against one density, so every rank drawn) reads
/// every tree's whole Leaf array: a bounded forest, whose trees are built without it, makes it first. On the
/// turning walk, frames at full detail, at a thinned detail and with the budget's LOD in turn give the bytes of a
/// forest keeping everything.
TEST(ForestMemory, Bounded_UniformDetailMeshingGivesTheSameBytesAsKeepingEverything) {
  BoundedPair pair;
  Forest &a = pair.a, &b = pair.b;
  LodBudget &ba = pair.ba, &bb = pair.bb;
  ba.targetTriangles = bb.targetTriangles = 100000;
  Mesh ma, mb;
  MeshDetail thinned;
  thinned.leafDensity = 0.3f;
  size_t leafVertices = 0, wholeAfterDetail = 0;
  for (int k = 0; k < 36; ++k) {
    const LodView view = makeLodView(turningCamera(k), kWidth, kHeight);
    a.update(k * kStep, kStep, view);
    b.update(k * kStep, kStep, view);
    ma.clear(), mb.clear();
    if (k % 3 == 0) {
      ASSERT_EQ(a.appendMesh(view, MeshDetail{}, ma), b.appendMesh(view, MeshDetail{}, mb)) << "frame " << k;
    } else if (k % 3 == 1) {
      ASSERT_EQ(a.appendMesh(view, thinned, ma), b.appendMesh(view, thinned, mb)) << "frame " << k;
    } else {
      ASSERT_EQ(a.appendMesh(view, &ba, ma), b.appendMesh(view, &bb, mb)) << "frame " << k;
    }
    ASSERT_TRUE(test::sameMeshBytes(ma, mb)) << "frame " << k;
    leafVertices += mb.leaves.vertices.size();
    // The uniform detail keeps the arrays it read; a LOD frame drops them all (it reads none).
    size_t whole = 0;
    for (uint32_t t = 0; t < b.treeCount(); ++t) {
      const TreeId id{t};
      if (!b.treeResident(id) || a.skeleton(id).leaves.size() <= 1) continue;
      if (b.skeleton(id).leaves.size() == a.skeleton(id).leaves.size()) {
        ASSERT_EQ(hashSkeleton(a.skeleton(id)), hashSkeleton(b.skeleton(id))) << "frame " << k << " tree " << t;
        ++whole;
      }
    }
    if (k % 3 == 2) {
      ASSERT_EQ(whole, 0u) << "frame " << k;
    } else {
      wholeAfterDetail += whole;
    }
  }
  EXPECT_GT(leafVertices, 100000u);
  EXPECT_GT(wholeAfterDetail, 10u) << "the uniform detail made Leaf arrays";
}

/// Building ahead (memory.aheadMargin) changes only when trees are built: the frames are those of a forest keeping
/// everything, bit for bit, on the walk that turns back; trees are built and rebuilt ahead of need, the needed
/// builds of the later frames are fewer than without it, and the memory stays bounded.
TEST(ForestMemory, Bounded_BuildingAheadGivesTheSameFrameBytesWithFewerBuildsInTheFrame) {
  const ForestDesc desc = forest256();
  ThreadPool two(2);
  ForestSettings aheadSettings = bounded(size_t{4} << 20, size_t{2} << 20);
  aheadSettings.memory.aheadMargin = 12.0f;
  aheadSettings.memory.buildsAhead = 3;
  Forest a(desc), b(desc, aheadSettings), c(desc, bounded(size_t{4} << 20, size_t{2} << 20));
  for (Forest* f : {&a, &b, &c}) f->setJobSystem(&two);
  LodBudget ba, bb, bc;
  ba.targetTriangles = bb.targetTriangles = bc.targetTriangles = 100000;
  ba.lastFactor = bb.lastFactor = bc.lastFactor = 1.0f;
  Mesh ma, mb, mc;
  size_t ahead = 0, neededWith = 0, neededWithout = 0;
  for (int k = 0; k < 90; ++k) {
    const Camera cam = turningCamera(k);
    const size_t ta = frame(a, cam, k * kStep, ba, ma);
    ASSERT_EQ(ta, frame(b, cam, k * kStep, bb, mb)) << "frame " << k;
    frame(c, cam, k * kStep, bc, mc);
    ASSERT_EQ(ba.factor, bb.factor) << "frame " << k;
    ASSERT_TRUE(test::sameMeshBytes(ma, mb)) << "frame " << k;
    for (uint32_t t = 0; t < a.treeCount(); ++t) {
      const TreeId id{t};
      ASSERT_EQ(a.treeAnimated(id), b.treeAnimated(id)) << "frame " << k << " tree " << t;
      if (b.treeResident(id)) {
        ASSERT_EQ(a.pose(id), b.pose(id)) << "frame " << k << " tree " << t;
      }
    }
    const ForestBuildStats sb = b.buildStats(), sc = c.buildStats();
    ahead += sb.ahead;
    if (k > 0) {
      neededWith += sb.firstBuilds + sb.rebuilds - sb.ahead;
      neededWithout += sc.firstBuilds + sc.rebuilds;
    }
  }
  EXPECT_GT(ahead, 20u) << "trees built ahead of need";
  EXPECT_LT(neededWith, neededWithout) << "builds a frame needed at once, after the first";
  EXPECT_LT(b.memoryUse().total(), a.memoryUse().total() / 3);
}

/// Building ahead is capped by work (memory.aheadBranches) as well as by count: with a cap below any tree's
/// branches, one tree a frame at most is built ahead, whatever buildsAhead allows; with 1 and 2 threads the frames,
/// the trees built and the memory are the same, and equal to those of a forest keeping everything.
TEST(ForestMemory, Bounded_BuildingAheadIsCappedByBranchesAndSameOnOneAndTwoThreads) {
  const ForestDesc desc = forest256();
  ThreadPool two(2);
  ForestSettings settings = bounded(size_t{4} << 20, size_t{2} << 20);
  settings.memory.aheadMargin = 20.0f;
  settings.memory.buildsAhead = 8;
  settings.memory.aheadBranches = 1;
  ForestSettings wide = settings;
  wide.memory.aheadBranches = 1u << 30;
  Forest a(desc), b(desc, settings), c(desc, settings), d(desc, wide);
  c.setJobSystem(&two);
  d.setJobSystem(&two);
  LodBudget ba, bb, bc, bd;
  ba.targetTriangles = bb.targetTriangles = bc.targetTriangles = bd.targetTriangles = 100000;
  ba.lastFactor = bb.lastFactor = bc.lastFactor = bd.lastFactor = 1.0f;
  Mesh ma, mb, mc, md;
  size_t ahead = 0, aheadWide = 0, framesWithMoreThanOne = 0;
  for (int k = 0; k < 90; ++k) {
    const Camera cam = turningCamera(k);
    const size_t ta = frame(a, cam, k * kStep, ba, ma);
    ASSERT_EQ(ta, frame(b, cam, k * kStep, bb, mb)) << "frame " << k;
    ASSERT_EQ(ta, frame(c, cam, k * kStep, bc, mc)) << "frame " << k;
    ASSERT_EQ(ta, frame(d, cam, k * kStep, bd, md)) << "frame " << k;
    ASSERT_TRUE(test::sameMeshBytes(ma, mb)) << "frame " << k;
    ASSERT_TRUE(test::sameMeshBytes(mb, mc)) << "frame " << k;
    ASSERT_TRUE(test::sameMeshBytes(mb, md)) << "frame " << k;
    ASSERT_EQ(b.buildStats(), c.buildStats()) << "frame " << k;
    for (uint32_t t = 0; t < a.treeCount(); ++t) {
      const TreeId id{t};
      ASSERT_EQ(b.treeResident(id), c.treeResident(id)) << "frame " << k << " tree " << t;
      if (b.treeResident(id)) {
        ASSERT_EQ(a.pose(id), b.pose(id)) << "frame " << k << " tree " << t;
        ASSERT_EQ(b.pose(id), c.pose(id)) << "frame " << k << " tree " << t;
      }
    }
    ASSERT_EQ(b.memoryUse().skeletons, c.memoryUse().skeletons) << "frame " << k;
    ASSERT_EQ(b.memoryUse().leafCaches, c.memoryUse().leafCaches) << "frame " << k;
    ASSERT_LE(b.buildStats().ahead, 1u) << "frame " << k << ": one tree a frame above the branch cap";
    ahead += b.buildStats().ahead;
    aheadWide += d.buildStats().ahead;
    framesWithMoreThanOne += d.buildStats().ahead > 1 ? 1 : 0;
  }
  EXPECT_GT(ahead, 10u) << "trees built ahead of need, one a frame";
  EXPECT_GT(framesWithMoreThanOne, 0u) << "without the cap, buildsAhead allows several a frame";
  EXPECT_GT(aheadWide, ahead);
}

TEST(ForestMemory, ReachBound_HoldsEveryBranchOfEveryPresetSpeciesOverManySeeds) {
  const ForestDesc desc = forest256();
  ASSERT_FALSE(desc.species.empty());
  for (const SpeciesEntry& sp : desc.species) {
    const float bound = skeletonReachBound(sp.params);
    float most = 0;
    for (uint32_t seed = 1; seed <= 60; ++seed) {
      const Skeleton s = generateSkeleton(sp.params, seed);
      Pose pose;
      restPose(s, pose);
      std::vector<BranchFrame> frames;
      forwardKinematics(s, pose, BranchFrame{}, 1.0f, frames);
      std::vector<float> reach;
      branchReach(s, 1.0f, maxLeafReach(s), reach);
      for (size_t i = 0; i < s.branches.size(); ++i) most = std::max(most, glm::length(frames[i].origin) + reach[i]);
      const BoundingSphere b = treeBounds(frames, reach);
      ASSERT_LE(glm::length(b.center) + b.radius, treeBoundsRadiusBound(sp.params, 1.0f)) << seed;
    }
    EXPECT_LE(most, bound);
    EXPECT_GT(most, 0.2f * bound) << "a bound that still culls";
  }
}

TEST(ForestMemory, Bounded_TreesOutOfEveryViewSoFarAreNeverBuilt) {
  // The turning walk starts at the forest's south-west corner looking north-east, then looks back: trees behind
  // the walker at the start are built only once the walk turns (if then seen), and those never seen never are.
  const ForestDesc desc = forest256();
  Forest f(desc, bounded(0, size_t{2} << 20)), every(desc);
  LodBudget budget, eb;
  budget.targetTriangles = eb.targetTriangles = 100000;
  Mesh mesh, em;
  frame(f, turningCamera(0), 0.0, budget, mesh);
  const size_t builtFirst = f.memoryUse().builtTrees;
  EXPECT_GT(builtFirst, 0u);
  EXPECT_LT(builtFirst, desc.trees.size()) << "trees no sphere of the first view reaches are not built";
  std::vector<uint8_t> seen(desc.trees.size(), 0);
  for (int k = 0; k < 45; ++k) {
    frame(f, turningCamera(k), k * kStep, budget, mesh);
    frame(every, turningCamera(k), k * kStep, eb, em);
    for (uint32_t t = 0; t < f.treeCount(); ++t) seen[t] |= every.treeAnimated(TreeId{t}) ? 1 : 0;
  }
  size_t seenCount = 0;
  for (const uint8_t v : seen) seenCount += v;
  const ForestMemory m = f.memoryUse();
  EXPECT_GT(m.builtTrees, builtFirst) << "the turn built the trees behind";
  EXPECT_GE(m.builtTrees, seenCount) << "every tree animated by a forest keeping everything was built";
}

TEST(ForestMemory, Bounded_NeverReducesTheGrabbedTreeOrOneHoldingRecords) {
  Forest f(forest256(), bounded(0, 0));
  LodBudget budget;
  budget.targetTriangles = 100000;
  Mesh mesh;
  frame(f, turningCamera(0), 0.0, budget, mesh);
  TreeId tree{0};
  while (tree.value < f.treeCount() && !f.treeAnimated(tree)) ++tree.value;
  ASSERT_LT(tree.value, f.treeCount());
  const Skeleton& s = f.skeleton(tree);
  BranchIndex br = 0;
  while (br < s.branches.size() && s.branches[br].depth != 2) ++br;
  ASSERT_TRUE(f.grab(tree, br, f.frames(tree)[br].origin + glm::vec3(0.5f, 0.0f, 0.5f)));
  // Looking away from the forest: nothing in view.
  Camera away;
  away.target = glm::vec3(0.0f, -400.0f, 3.0f);
  away.yaw = 180.0f;
  away.distance = 5.0f;
  away.farPlane = 250.0f;
  int k = 1;
  for (; k < 20; ++k) {
    frame(f, away, k * kStep, budget, mesh);
    ASSERT_TRUE(f.treeResident(tree)) << "grabbed, frame " << k;
    ASSERT_EQ(f.memoryUse().residentTrees, 1u);
  }
  f.release();
  bool sawRecords = false;
  for (; k < 400; ++k) {
    frame(f, away, k * kStep, budget, mesh);
    const bool records = f.physicalStore().countTree(tree.value) > 0;
    sawRecords = sawRecords || records;
    if (records) {
      ASSERT_TRUE(f.treeResident(tree)) << "holding physical records, frame " << k;
    } else {
      break;
    }
  }
  EXPECT_TRUE(sawRecords);
  ASSERT_LT(k, 400) << "the records were freed";
  frame(f, away, (k + 1) * kStep, budget, mesh);  // the first update that finds it idle
  EXPECT_FALSE(f.treeResident(tree)) << "out of view, no records, idle bound 0: reduced";
  EXPECT_EQ(f.memoryUse().residentTrees, 0u);
  EXPECT_EQ(f.memoryUse().skeletons, 0u);
}

TEST(ForestMemory, Bounded_ATreeMadeResidentAfterEachUpdateIsNotReducedByTheNext) {
  // An editor reads its selected tree (inspector, overlays) between updates, in view or not: makeResident after
  // each update keeps it, where the idle bound reduces the others (and, left alone, the tree too).
  Forest kept(forest256(), bounded(0, 0)), left(forest256(), bounded(0, 0));
  LodBudget bk, bl;
  bk.targetTriangles = bl.targetTriangles = 100000;
  Mesh mk, ml;
  frame(kept, turningCamera(0), 0.0, bk, mk);
  frame(left, turningCamera(0), 0.0, bl, ml);
  TreeId tree{0};
  while (tree.value < kept.treeCount() && !kept.treeAnimated(tree)) ++tree.value;
  ASSERT_LT(tree.value, kept.treeCount());
  const uint64_t hash = hashSkeleton(kept.skeleton(tree));
  Camera away;  // nothing in view
  away.target = glm::vec3(0.0f, -400.0f, 3.0f);
  away.yaw = 180.0f;
  away.distance = 5.0f;
  away.farPlane = 250.0f;
  kept.makeResident(tree);
  for (int k = 1; k < 10; ++k) {
    frame(kept, away, k * kStep, bk, mk);
    frame(left, away, k * kStep, bl, ml);
    ASSERT_TRUE(kept.treeResident(tree)) << "frame " << k;
    ASSERT_EQ(kept.memoryUse().residentTrees, 1u) << "the other idle trees are reduced, frame " << k;
    ASSERT_FALSE(left.treeResident(tree)) << "not made resident: reduced, frame " << k;
    ASSERT_EQ(hashSkeleton(kept.skeleton(tree)), hash);
    kept.makeResident(tree);
  }
  frame(kept, away, 10 * kStep, bk, mk);  // kept by the last call
  ASSERT_TRUE(kept.treeResident(tree));
  frame(kept, away, 11 * kStep, bk, mk);  // no call since the last update: idle like the others
  EXPECT_FALSE(kept.treeResident(tree));
  EXPECT_EQ(kept.memoryUse().residentTrees, 0u);
}

TEST(ForestMemory, Bounded_OneAndTwoThreadsGiveIdenticalOutputAndMemory) {
  const ForestDesc desc = forest256();
  ThreadPool two(2);
  const ForestSettings settings = bounded(size_t{2} << 20, size_t{3} << 20);
  Forest a(desc, settings), b(desc, settings);
  b.setJobSystem(&two);
  LodBudget ba, bb;
  ba.targetTriangles = bb.targetTriangles = 100000;
  Mesh ma, mb;
  for (int k = 0; k < 70; ++k) {
    const Camera cam = turningCamera(k);
    ASSERT_EQ(frame(a, cam, k * kStep, ba, ma), frame(b, cam, k * kStep, bb, mb)) << k;
    ASSERT_TRUE(test::sameMeshBytes(ma, mb)) << "frame " << k;
    for (uint32_t t = 0; t < a.treeCount(); ++t) {
      ASSERT_EQ(a.treeResident(TreeId{t}), b.treeResident(TreeId{t}));
      ASSERT_EQ(a.pose(TreeId{t}), b.pose(TreeId{t}));
    }
    const ForestMemory x = a.memoryUse(), y = b.memoryUse();
    ASSERT_EQ(x.residentTrees, y.residentTrees);
    ASSERT_EQ(x.leafCachedTrees, y.leafCachedTrees);
    ASSERT_EQ(x.skeletons, y.skeletons);
    ASSERT_EQ(x.leafCaches, y.leafCaches);
    ASSERT_LE(x.leafCaches, size_t{3} << 20);
  }
}

TEST(ForestMemory, Bounded_MakeResidentRebuildsAReducedTreeAsItWas) {
  const ForestDesc desc = forest256();
  Forest a(desc), b(desc, bounded(0, 0));
  LodBudget ba, bb;
  ba.targetTriangles = bb.targetTriangles = 100000;
  ba.lastFactor = bb.lastFactor = 1.0f;  // the same budget path in both forests
  Mesh ma, mb;
  for (int k = 0; k < 45; ++k) {
    frame(a, turningCamera(k), k * kStep, ba, ma);
    frame(b, turningCamera(k), k * kStep, bb, mb);
  }
  size_t checked = 0;
  for (uint32_t t = 0; t < b.treeCount(); ++t) {
    const TreeId id{t};
    if (b.treeResident(id)) continue;
    b.makeResident(id);
    ASSERT_TRUE(b.treeResident(id));
    // Built without its Leaf array (the first leaf only), which a reader makes whole: then the same bits.
    EXPECT_LE(b.skeleton(id).leaves.size(), 1u);
    EXPECT_EQ(skeletonLeafCount(b.skeleton(id)), a.skeleton(id).leaves.size());
    const uint32_t one[] = {t};
    b.restoreLeafArrays(one);
    EXPECT_EQ(hashSkeleton(a.skeleton(id)), hashSkeleton(b.skeleton(id)));
    EXPECT_EQ(a.pose(id), b.pose(id));
    ASSERT_EQ(a.frames(id).size(), b.frames(id).size());
    for (size_t i = 0; i < a.frames(id).size(); ++i) {
      ASSERT_EQ(a.frames(id)[i].origin, b.frames(id)[i].origin);
      ASSERT_EQ(a.frames(id)[i].rotation, b.frames(id)[i].rotation);
    }
    ++checked;
  }
  EXPECT_GT(checked, 100u);
}

TEST(ForestMemory, Bounded_TheFirstFrameHoldsTheBudget) {
  for (const size_t target : {size_t{60000}, size_t{200000}}) {
    Forest f(forest256(), bounded(0, size_t{4} << 20));
    LodBudget budget;
    budget.targetTriangles = target;
    Mesh mesh;
    const size_t first = frame(f, turningCamera(0), 0.0, budget, mesh);
    EXPECT_NEAR(static_cast<double>(first) / static_cast<double>(target), 1.0, 0.10) << target;
    const size_t second = frame(f, turningCamera(1), kStep, budget, mesh);
    EXPECT_NEAR(static_cast<double>(second) / static_cast<double>(target), 1.0, 0.10) << target;
  }
}

/// One updated and meshed frame of `f` from turningCamera(10) at G 0.6: its drawnTrees(), branchLod and
/// leaf caches are then those of a drawn frame.
void meshOneFrame(Forest& f) {
  const LodView view = makeLodView(turningCamera(10), kWidth, kHeight);
  f.update(0.0, kStep, view);
  Mesh all;
  f.appendMesh(view, 0.6f, all);
}

TEST(ForestMemory, LeafCacheHeads_GiveTheSameMeshBytesAsAFullCacheAndNoCache) {
  Forest f(forest256());
  meshOneFrame(f);
  size_t compared = 0, beyondHead = 0;
  for (const TreeDraw& d : f.drawnTrees()) {
    const Skeleton& s = f.skeleton(d.tree);
    const auto lod = f.branchLod(d.tree);
    LeafCache heads;
    cacheLeafHeads(s, heads);
    EXPECT_TRUE(heads.headOnly());
    EXPECT_EQ(heads.leaves.capacity() * sizeof(LeafLocal) + heads.head.capacity() * sizeof(uint32_t),
              leafCacheBytes(s, true));
    const MeshCounts n = meshCounts(s, lod);
    auto write = [&](const LeafCache* cache) {
      Mesh m;
      m.bark.resizeForWrite(n.barkVertices, n.barkIndices);
      m.leaves.resizeForWrite(n.leafVertices, n.leafIndices);
      if (cache != nullptr) {
        writeMesh(s, f.frames(d.tree), f.scale(d.tree), lod, *cache, MeshCounts{}, m);
      } else {
        writeMesh(s, f.frames(d.tree), f.scale(d.tree), lod, MeshCounts{}, m);
      }
      return m;
    };
    const Mesh full = write(&f.leafCache(d.tree)), head = write(&heads), none = write(nullptr);
    ASSERT_TRUE(test::sameMeshBytes(full, head)) << d.tree.value;
    ASSERT_TRUE(test::sameMeshBytes(full, none)) << d.tree.value;
    for (size_t b = 0; b < lod.size(); ++b) beyondHead += lodLeavesDrawn(s, lod, b) > LeafCache::kHeadRanks ? 1 : 0;
    ++compared;
  }
  EXPECT_GT(compared, 10u);
  EXPECT_GT(beyondHead, 0u) << "some branches draw ranks the head does not hold";
}

TEST(ForestMemory, RestMeshes_AreTheSameFromAFullCacheTheHeadOnlyAndNoCache) {
  Forest f(forest256());
  meshOneFrame(f);
  size_t compared = 0, beyondHead = 0;
  for (const TreeDraw& d : f.drawnTrees()) {
    const Skeleton& s = f.skeleton(d.tree);
    const auto lod = f.branchLod(d.tree);
    std::vector<BranchIndex> drawn;
    for (BranchIndex b = 0; b < lod.size(); ++b) {
      if (lod[b].scale > 0.0f || lodLeavesDrawn(s, lod, b) > 0) drawn.push_back(b);
      beyondHead += lodLeavesDrawn(s, lod, b) > LeafCache::kHeadRanks ? 1 : 0;
    }
    LeafCache heads;
    cacheLeafHeads(s, heads);
    auto build = [&](const LeafCache& cache) {
      RestMesh r;
      buildRestMesh(s, f.scale(d.tree), lod, drawn, cache, 4, r);
      return r;
    };
    const RestMesh full = build(f.leafCache(d.tree)), head = build(heads), none = build(LeafCache{});
    ASSERT_TRUE(test::sameMeshBytes(full.mesh, head.mesh)) << d.tree.value;
    ASSERT_TRUE(test::sameMeshBytes(full.mesh, none.mesh)) << d.tree.value;
    ASSERT_EQ(full.leaves.size(), head.leaves.size());
    ASSERT_EQ(full.leaves.size(), none.leaves.size());
    if (full.leaves.empty()) continue;  // memcmp takes no null pointer, even for no bytes
    ASSERT_EQ(0, std::memcmp(full.leaves.data(), head.leaves.data(), full.leaves.size() * sizeof(RestLeaf)));
    ASSERT_EQ(0, std::memcmp(full.leaves.data(), none.leaves.data(), full.leaves.size() * sizeof(RestLeaf)));
    ++compared;
  }
  EXPECT_GT(compared, 10u);
  EXPECT_GT(beyondHead, 0u);
}

}  // namespace
}  // namespace seedwood::core

namespace seedwood::core {
namespace {

/// The Leaf-array bound is the forest's, whichever consumer reads the leaves. Driven as the GPU path drives it (update,
/// then restoreLeafArrays of the trees whose leaves it reads; never appendMesh), a bounded forest holds a tree's Leaf
/// array while it is listed in that frame or the one before (a build makes none), and drops the others': a tree listed on
/// consecutive frames is not regenerated in between, the restored arrays are those of a forest keeping everything, the
/// skeleton bytes fall with the dropped arrays, and 1 and 2 threads hold the same.
TEST(ForestMemory, Bounded_LeafArraysDropAtUpdateWhenNoConsumerUsedThemLately) {
  const ForestDesc desc = forest256();
  ThreadPool two(2);
  const ForestSettings settings = bounded(size_t{4} << 20, size_t{2} << 20);
  Forest a(desc), b(desc, settings), c(desc, settings);
  c.setJobSystem(&two);
  const size_t n = desc.trees.size();
  constexpr int kNever = -100;
  std::vector<int> listedAt(n, kNever);
  std::vector<uint32_t> list;
  size_t dropped = 0, keptListed = 0, regenerated = 0, checkedRestores = 0;
  for (int k = 0; k < 90; ++k) {
    const LodView view = makeLodView(turningCamera(k), kWidth, kHeight);
    a.update(k * kStep, kStep, view);
    b.update(k * kStep, kStep, view);
    c.update(k * kStep, kStep, view);
    // After the update, before anything is read: a Leaf array is whole exactly when its tree was listed by the
    // frame before (a build makes none: only a reader does).
    for (uint32_t t = 0; t < n; ++t) {
      const TreeId id{t};
      ASSERT_EQ(b.treeResident(id), c.treeResident(id)) << "frame " << k << " tree " << t;
      if (!b.treeResident(id)) continue;
      ASSERT_EQ(a.pose(id), b.pose(id)) << "frame " << k << " tree " << t;
      const size_t whole = a.skeleton(id).leaves.size();
      ASSERT_EQ(skeletonLeafCount(b.skeleton(id)), whole);
      ASSERT_EQ(b.skeleton(id).leaves.size(), c.skeleton(id).leaves.size()) << "frame " << k << " tree " << t;
      if (whole <= 1) continue;
      const bool used = listedAt[t] >= k - 1;
      if (used) {
        ASSERT_EQ(b.skeleton(id).leaves.size(), whole) << "frame " << k << " tree " << t << " read lately: kept";
        keptListed += listedAt[t] == k - 1 ? 1 : 0;
      } else {
        ASSERT_EQ(b.skeleton(id).leaves.size(), 1u) << "frame " << k << " tree " << t << " unread: dropped or never made";
        ++dropped;
      }
    }
    // The consumer reads a third of the animated trees this frame (a different third every 20 frames).
    list.clear();
    for (const uint32_t t : b.animatedTreeList()) {
      if ((t + static_cast<uint32_t>(k / 20)) % 3 == 0) list.push_back(t);
    }
    b.restoreLeafArrays(list);
    c.restoreLeafArrays(list);
    regenerated += b.buildStats().leafArrays;
    ASSERT_EQ(b.buildStats(), c.buildStats()) << "frame " << k;
    for (const uint32_t t : list) {
      const TreeId id{t};
      listedAt[t] = k;
      ASSERT_EQ(hashSkeleton(a.skeleton(id)), hashSkeleton(b.skeleton(id))) << "frame " << k << " tree " << t;
      ASSERT_EQ(hashSkeleton(a.skeleton(id)), hashSkeleton(c.skeleton(id))) << "frame " << k << " tree " << t;
      ++checkedRestores;
    }
    const ForestMemory mb = b.memoryUse(), mc = c.memoryUse();
    ASSERT_EQ(mb.skeletons, mc.skeletons) << "frame " << k;
    ASSERT_EQ(mb.residentTrees, mc.residentTrees) << "frame " << k;
  }
  EXPECT_GT(dropped, 100u) << "resident trees nobody read dropped their Leaf arrays";
  EXPECT_GT(keptListed, 100u) << "trees read on consecutive frames kept theirs";
  EXPECT_GT(regenerated, 5u) << "trees read again after a while regenerated theirs";
  EXPECT_GT(checkedRestores, 500u);
  // The skeleton bytes held are below what the resident trees' whole Leaf arrays alone would take.
  size_t wholeLeafBytes = 0, droppedNow = 0;
  for (uint32_t t = 0; t < n; ++t) {
    const TreeId id{t};
    if (!b.treeResident(id)) continue;
    wholeLeafBytes += a.skeleton(id).leaves.size() * sizeof(Leaf);
    droppedNow += b.skeleton(id).leaves.size() < a.skeleton(id).leaves.size() ? 1 : 0;
  }
  EXPECT_GT(droppedNow, 5u);
  size_t branchBytes = 0;
  for (uint32_t t = 0; t < n; ++t) {
    if (b.treeResident(TreeId{t})) branchBytes += a.skeleton(TreeId{t}).branches.size() * sizeof(Branch);
  }
  EXPECT_LT(b.memoryUse().skeletons, wholeLeafBytes + branchBytes) << "the dropped arrays are not held";
}

/// When the LOD factor rises, the far trees a lower one had reduced are needed again at once: a reduced tree in view
/// keeps its branches, rest constants and reach (within a bound per tree of the forest), so it comes back without
/// generating its branches or Leaf array (regenerated only when meshing needs it). Its frames, poses and the mesh bytes
/// are those of a forest keeping everything, and a reduced tree's accessors stay empty.
TEST(ForestMemory, Bounded_FarTreesReducedInViewComeBackFromTheirCompactState) {
  BoundedPair pair;
  const ForestDesc& desc = pair.desc;
  Forest &a = pair.a, &b = pair.b;
  LodBudget &ba = pair.ba, &bb = pair.bb;
  Mesh ma, mb;
  const Camera cam = turningCamera(10);
  const size_t n = desc.trees.size();
  std::vector<uint8_t> wasResident(n, 0), reducedInView(n, 0);
  size_t reduced = 0, fromCompact = 0;
  for (int k = 0; k < 50; ++k) {
    // A low budget first (a small G: the far trees' trunks drop, they are not animated and get reduced), then a high one.
    ba.targetTriangles = bb.targetTriangles = k < 25 ? 20000 : 250000;
    const LodView view = makeLodView(cam, kWidth, kHeight);
    a.update(k * kStep, kStep, view);
    b.update(k * kStep, kStep, view);
    size_t residentBytes = 0;
    for (uint32_t t = 0; t < n; ++t) {
      const TreeId id{t};
      ASSERT_EQ(a.treeAnimated(id), b.treeAnimated(id)) << "frame " << k << " tree " << t;
      if (!b.treeResident(id)) {
        ASSERT_TRUE(b.skeleton(id).branches.empty()) << "a reduced tree shows no skeleton";
        ASSERT_TRUE(b.frames(id).empty());
        if (wasResident[t] != 0 && sphereVisible(view, b.bounds(id).center, b.bounds(id).radius)) reducedInView[t] = 1, ++reduced;
        wasResident[t] = 0;
        continue;
      }
      const Skeleton& s = b.skeleton(id);
      residentBytes += s.branches.capacity() * sizeof(Branch) + s.leaves.capacity() * sizeof(Leaf);
      if (reducedInView[t] != 0) {
        // Rebuilt by this update: from its compact state, its Leaf array not generated.
        if (a.skeleton(id).leaves.size() > 1 && s.leaves.size() == 1) ++fromCompact;
        reducedInView[t] = 0;
      }
      wasResident[t] = 1;
      ASSERT_EQ(a.pose(id), b.pose(id)) << "frame " << k << " tree " << t;
      ASSERT_TRUE(std::equal(a.frames(id).begin(), a.frames(id).end(), b.frames(id).begin(), b.frames(id).end(),
                             [](const BranchFrame& x, const BranchFrame& y) {
                               return x.origin == y.origin && x.rotation == y.rotation;
                             }))
          << "frame " << k << " tree " << t;
      ASSERT_EQ(a.bounds(id).radius, b.bounds(id).radius) << "frame " << k << " tree " << t;
    }
    // What the reduced trees keep is counted with the skeletons, as the resident trees' arrays are.
    ASSERT_GE(b.memoryUse().skeletons, residentBytes);
    ma.clear(), mb.clear();
    ASSERT_EQ(a.appendMesh(view, &ba, ma), b.appendMesh(view, &bb, mb)) << "frame " << k;
    ASSERT_TRUE(test::sameMeshBytes(ma, mb)) << "frame " << k;
  }
  EXPECT_GT(reduced, 10u) << "a low G reduced trees in view";
  EXPECT_GT(fromCompact, 5u) << "a high G brought them back from their compact state";
}

/// A tree a caller lists in restoreLeafArrays keeps its Leaf array through that frame's CPU meshing too, which drops
/// those of the trees it meshed from their leaf caches alone, and the mesh bytes are those of a forest keeping everything.
TEST(ForestMemory, Bounded_AppendMeshKeepsTheLeafArraysACallerRestoredThisFrame) {
  const ForestDesc desc = forest256();
  Forest a(desc), b(desc, bounded(size_t{4} << 20, size_t{8} << 20));
  LodBudget ba, bb;
  ba.targetTriangles = bb.targetTriangles = 100000;
  ba.lastFactor = bb.lastFactor = 1.0f;
  Mesh ma, mb;
  std::vector<uint32_t> list;
  size_t kept = 0, droppedByMeshing = 0;
  for (int k = 0; k < 40; ++k) {
    const LodView view = makeLodView(turningCamera(k), kWidth, kHeight);
    a.update(k * kStep, kStep, view);
    b.update(k * kStep, kStep, view);
    list.clear();
    for (const uint32_t t : b.animatedTreeList()) {
      if (t % 2 == 0) list.push_back(t);
    }
    b.restoreLeafArrays(list);
    ma.clear(), mb.clear();
    ASSERT_EQ(a.appendMesh(view, &ba, ma), b.appendMesh(view, &bb, mb)) << k;
    ASSERT_TRUE(test::sameMeshBytes(ma, mb)) << "frame " << k;
    for (const uint32_t t : b.animatedTreeList()) {
      const TreeId id{t};
      if (!b.treeResident(id) || a.skeleton(id).leaves.size() <= 1) continue;
      if (t % 2 == 0) {
        ASSERT_EQ(b.skeleton(id).leaves.size(), a.skeleton(id).leaves.size()) << "frame " << k << " tree " << t;
        ++kept;
      } else {
        droppedByMeshing += b.skeleton(id).leaves.size() == 1 ? 1 : 0;
      }
    }
  }
  EXPECT_GT(kept, 100u);
  EXPECT_GT(droppedByMeshing, 20u) << "meshing still drops the arrays of the trees nobody listed";
}

}  // namespace
}  // namespace seedwood::core
