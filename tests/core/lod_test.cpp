// Tests for core/lod: the paper's claims for geometric LOD (Di Giacomo et al. 2001 §3, docs/model.md §2.7):
// complexity held near a target by the global factor, continuous geometry, culling, pinning, and
// no heap allocation per frame once the buffers are warm.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <malloc.h>
#include <new>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "forest/forest_desc.h"
#include "lod/leaf_thinning.h"
#include "lod/lod_budget.h"
#include "lod/lod_triangle_count.h"
#include "lod/lod_view.h"
#include "lod/select_lod.h"
#include "io/species_io.h"
#include "lod/tree_bounds.h"
#include "mesh/build_mesh.h"
#include "skeleton/generate_skeleton.h"
#include "alloc_counter.h"
#include "mesh_measures.h"
#include "test_frames.h"
#include "test_species.h"

// Counting allocator for the whole test binary: forwards to malloc/free and counts only while enabled.
// The counter is shared with the other suites through alloc_counter.h.
namespace seedwood::core::test {
bool gCountAllocations = false;
size_t gAllocations = 0;
std::atomic<size_t> gLiveBytes{0};
}  // namespace seedwood::core::test
namespace {
using seedwood::core::test::gAllocations;
using seedwood::core::test::gCountAllocations;
using seedwood::core::test::gLiveBytes;
void* liveAlloc(std::size_t n) {
  void* p = std::malloc(n == 0 ? 1 : n);
  if (p != nullptr) gLiveBytes.fetch_add(malloc_usable_size(p), std::memory_order_relaxed);
  return p;
}
void liveFree(void* p) {
  if (p != nullptr) gLiveBytes.fetch_sub(malloc_usable_size(p), std::memory_order_relaxed);
  std::free(p);
}
void* countedAlloc(std::size_t n) {
  if (gCountAllocations) ++gAllocations;
  if (void* p = liveAlloc(n)) return p;
  throw std::bad_alloc();
}
}  // namespace
void* operator new(std::size_t n) { return countedAlloc(n); }
void* operator new[](std::size_t n) { return countedAlloc(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  if (gCountAllocations) ++gAllocations;
  return liveAlloc(n);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  if (gCountAllocations) ++gAllocations;
  return liveAlloc(n);
}
void* operator new(std::size_t n, std::align_val_t a) {
  if (gCountAllocations) ++gAllocations;
  const size_t align = static_cast<size_t>(a);
  void* p = std::aligned_alloc(align, (std::max<size_t>(n, 1) + align - 1) / align * align);
  if (p == nullptr) throw std::bad_alloc();
  gLiveBytes.fetch_add(malloc_usable_size(p), std::memory_order_relaxed);
  return p;
}
void* operator new[](std::size_t n, std::align_val_t a) { return operator new(n, a); }
void operator delete(void* p, std::align_val_t) noexcept { liveFree(p); }
void operator delete[](void* p, std::align_val_t) noexcept { liveFree(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { liveFree(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { liveFree(p); }
void operator delete(void* p) noexcept { liveFree(p); }
void operator delete[](void* p) noexcept { liveFree(p); }
void operator delete(void* p, std::size_t) noexcept { liveFree(p); }
void operator delete[](void* p, std::size_t) noexcept { liveFree(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { liveFree(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { liveFree(p); }

namespace seedwood::core {
namespace {

using test::gAllocations;
using test::gCountAllocations;

constexpr float kWidth = 1280, kHeight = 720;

/// A test forest: 6 × 6 trees of two species on a 10 m grid, rebuilt from seeds every frame, with
/// every per-frame buffer owned here and reused.
struct Forest {
  std::vector<SpeciesParams> species{test::naturalSpecies(), test::regularSpecies()};
  std::vector<TreeInstance> trees;
  std::vector<Skeleton> skeletons;
  std::vector<Pose> poses;
  std::vector<std::vector<BranchFrame>> frames;
  std::vector<std::vector<BranchLod>> lods;
  std::vector<uint8_t> visible;
  Mesh mesh;
  LodSettings settings;

  Forest() {
    for (int y = 0; y < 6; ++y) {
      for (int x = 0; x < 6; ++x) {
        TreeInstance t;
        t.species = static_cast<uint32_t>((x + y) % 2);
        t.seed = static_cast<uint32_t>(1 + x + 6 * y);
        t.transform.position = glm::vec3(10.0f * static_cast<float>(x), 10.0f * static_cast<float>(y), 0.0f);
        t.transform.yaw = 37.0f * static_cast<float>(x + 6 * y);
        trees.push_back(t);
      }
    }
    skeletons.resize(trees.size());
    poses.resize(trees.size());
    frames.resize(trees.size());
    lods.resize(trees.size());
    visible.resize(trees.size());
  }

  /// One frame of the runtime: seeds → skeleton → rest pose → frames → cull → LOD → mesh.
  /// Returns the triangle count.
  size_t draw(const Camera& cam, float factor) {
    const LodView view = makeLodView(cam, kWidth, kHeight);
    mesh.clear();
    for (size_t i = 0; i < trees.size(); ++i) {
      if (!poseAndCull(i, view)) continue;
      selectLod(skeletons[i], frames[i], trees[i].transform.scale, view, factor, settings, {}, lods[i]);
      buildMesh(skeletons[i], frames[i], trees[i].transform.scale, lods[i], mesh);
    }
    return mesh.triangleCount();
  }

  /// Same frame, with the budget fed this frame's own count (lodTriangleCount at the current G) before
  /// meshing, so view changes (trees entering or leaving) are seen without lag: up to three
  /// count-and-correct passes, as Forest::appendMesh does with a budget.
  size_t drawPredicted(const Camera& cam, LodBudget& budget) {
    const LodView view = makeLodView(cam, kWidth, kHeight);
    for (size_t i = 0; i < trees.size(); ++i) poseAndCull(i, view);
    for (int pass = 0; pass < 3; ++pass) {
      size_t predicted = 0;
      for (size_t i = 0; i < trees.size(); ++i) {
        if (!visible[i]) continue;
        selectLod(skeletons[i], frames[i], trees[i].transform.scale, view, budget.factor, settings, {}, lods[i]);
        predicted += lodTriangleCount(skeletons[i], lods[i]);
      }
      const float before = budget.factor;
      if (budget.update(predicted) == before) break;
    }
    mesh.clear();
    for (size_t i = 0; i < trees.size(); ++i) {
      if (!visible[i]) continue;
      selectLod(skeletons[i], frames[i], trees[i].transform.scale, view, budget.factor, settings, {}, lods[i]);
      buildMesh(skeletons[i], frames[i], trees[i].transform.scale, lods[i], mesh);
    }
    return mesh.triangleCount();
  }

  /// Seeds → skeleton → rest pose → frames of tree i, then its frustum test.
  bool poseAndCull(size_t i, const LodView& view) {
    const TreeInstance& t = trees[i];
    generateSkeleton(species[t.species], t.seed, skeletons[i]);
    restPose(skeletons[i], poses[i]);
    forwardKinematics(skeletons[i], poses[i], instanceFrame(t.transform), t.transform.scale, frames[i]);
    const BoundingSphere bounds = treeBounds(skeletons[i], frames[i], t.transform.scale);
    visible[i] = sphereVisible(view, bounds.center, bounds.radius);
    return visible[i] != 0;
  }
};

/// Frame k of a scripted walk: the orbit target crosses the forest `step` metres per frame (0.5 m is
/// a fast 30 m/s at 60 Hz), slightly off the grid's diagonal so trees do not leave the view in
/// symmetric pairs, looking along the walk from 18 m behind the target.
Camera walkCamera(int k, float step = 0.5f) {
  Camera c;
  const float u = step * static_cast<float>(k);
  const float heading = glm::radians(40.0f);  // from +y towards +x, like Camera::yaw
  c.target = glm::vec3(-5.0f + std::sin(heading) * u, -5.0f + std::cos(heading) * u, 3.0f);
  c.yaw = 40.0f;
  c.pitch = 10.0f;
  c.distance = 18.0f;
  return c;
}

double relativeError(size_t c, size_t target) {
  return std::fabs(static_cast<double>(c) / static_cast<double>(target) - 1.0);
}

}  // namespace

TEST(LodBudget, ConvergesWithinFiveFramesOnAStaticViewAndHoldsDuringAWalk) {
  Forest forest;
  // The target is a third of what G = 1 draws, so the loop has real work to do from G_0 = 1.
  const size_t atOne = forest.draw(walkCamera(0), 1.0f);
  LodBudget budget;
  budget.targetTriangles = atOne / 3;
  size_t c = atOne;
  for (int frame = 1; frame <= 5; ++frame) c = forest.draw(walkCamera(0), budget.update(c));
  EXPECT_LT(relativeError(c, budget.targetTriangles), 0.10) << "G " << budget.factor << " C " << c;
  RecordProperty("errorAfter5Frames", std::to_string(relativeError(c, budget.targetTriangles)));
  // The paper's loop sees the previous frame: when a near tree leaves the view (up to 17 % of this small
  // budget, foliage included) the count is off for the frame it leaves, and the loop corrects it within
  // three frames. Forest avoids that lag with same-frame counts (next test, and ForestPerf). The walk runs
  // at 6 m/s here (0.1 m per frame, 40 m).
  double worst = 0;
  int sinceViewChange = 3;
  size_t spikes = 0;
  std::vector<uint8_t> lastVisible = forest.visible;
  for (int k = 1; k <= 400; ++k) {
    c = forest.draw(walkCamera(k, 0.1f), budget.update(c));
    sinceViewChange = forest.visible == lastVisible ? sinceViewChange + 1 : 0;
    lastVisible = forest.visible;
    if (sinceViewChange >= 3) {
      worst = std::max(worst, relativeError(c, budget.targetTriangles));
    } else {
      spikes += relativeError(c, budget.targetTriangles) >= 0.10 ? 1 : 0;
    }
  }
  EXPECT_LT(worst, 0.10);
  EXPECT_LT(spikes, 8u) << "frames off by 10 % or more right after the view changed";
  RecordProperty("spikesAfterViewChanges", std::to_string(spikes));
  RecordProperty("worstWalkError", std::to_string(worst));
}

TEST(LodBudget, SameFrameCountHoldsTheWalkCloserThanThePreviousFrame) {
  Forest forest;
  const size_t atOne = forest.draw(walkCamera(0), 1.0f);
  LodBudget budget;
  budget.targetTriangles = atOne / 3;
  for (int frame = 1; frame <= 5; ++frame) forest.drawPredicted(walkCamera(0), budget);
  double worst = 0;
  for (int k = 1; k <= 80; ++k) {
    const size_t got = forest.drawPredicted(walkCamera(k), budget);
    worst = std::max(worst, relativeError(got, budget.targetTriangles));
  }
  EXPECT_LT(worst, 0.06);
  RecordProperty("worstWalkError", std::to_string(worst));
}

TEST(Lod, TriangleCountIsExactlyWhatTheMesherEmits) {
  Forest forest;
  for (float g : {0.03f, 0.1f, 0.3f, 1.0f, 4.0f}) {
    for (int k : {0, 40}) {
      const size_t drawn = forest.draw(walkCamera(k), g);
      size_t counted = 0;
      for (size_t i = 0; i < forest.trees.size(); ++i) {
        if (forest.visible[i]) counted += lodTriangleCount(forest.skeletons[i], forest.lods[i]);
      }
      EXPECT_EQ(counted, drawn) << "G " << g << " frame " << k;
    }
  }
}

TEST(Lod, DrawnListHoldsExactlyTheBranchesThatEmitAndMeshesTheSameBytes) {
  // Near (everything kept), mid, far (foliage on dropped twigs), too far (nothing), and with a pinned twig.
  const Skeleton s = generateSkeleton(test::naturalSpecies(), 4);
  const std::vector<BranchFrame> frames = test::restFrames(s);
  LeafCache cache;
  cacheLeaves(s, cache);
  std::vector<uint8_t> pinned(s.branches.size(), 0);
  pinned.back() = 1;
  size_t partial = 0;
  for (const float distance : {8.0f, 40.0f, 150.0f, 400.0f, 3000.0f}) {
    for (const bool pin : {false, true}) {
      Camera cam;
      cam.distance = distance;
      cam.farPlane = 10000;
      const LodView view = makeLodView(cam, kWidth, kHeight);
      std::vector<BranchLod> plain, listed;
      std::vector<BranchIndex> drawn{7, 7, 7};  // stale content: must be cleared
      const std::span<const uint8_t> keep = pin ? std::span<const uint8_t>(pinned) : std::span<const uint8_t>();
      selectLod(s, frames, 1.0f, view, 1.0f, LodSettings{}, keep, plain);
      selectLod(s, frames, 1.0f, view, 1.0f, LodSettings{}, keep, listed, drawn);
      ASSERT_EQ(plain, listed) << distance;
      std::vector<BranchIndex> expected;
      for (size_t i = 0; i < s.branches.size(); ++i) {
        if (plain[i].scale > 0.0f || lodLeavesDrawn(s, plain, i) > 0) expected.push_back(static_cast<BranchIndex>(i));
      }
      EXPECT_EQ(drawn, expected) << "distance " << distance << " pinned " << pin;
      partial += !drawn.empty() && drawn.size() < s.branches.size() ? 1 : 0;
      const MeshCounts counts = meshCounts(s, plain);
      ASSERT_EQ(meshCounts(s, plain, drawn), counts) << distance;
      Mesh a, b;
      buildMesh(s, frames, 1.0f, plain, cache, a);
      b.bark.resizeForWrite(counts.barkVertices, counts.barkIndices);
      b.leaves.resizeForWrite(counts.leafVertices, counts.leafIndices);
      writeMesh(s, frames, 1.0f, plain, drawn, cache, MeshCounts{}, b);
      EXPECT_TRUE(test::sameMeshBytes(a, b)) << distance;
    }
  }
  EXPECT_GE(partial, 4u) << "the distances should include views where only some branches draw";
}

TEST(LodBudget, FactorStaysInItsRangeAndTheDeadBandHolds) {
  LodBudget b;
  b.targetTriangles = 1000;
  EXPECT_EQ(b.update(1010), 1.0f);  // inside the 2 % dead band
  for (int i = 0; i < 50; ++i) b.update(1);
  EXPECT_EQ(b.factor, b.maxFactor);
  for (int i = 0; i < 50; ++i) b.update(1000000000);
  EXPECT_EQ(b.factor, b.minFactor);
  // Nothing drawn: open up, by at most maxStep per frame.
  EXPECT_FLOAT_EQ(b.update(0), b.maxStep * b.minFactor);
}

TEST(LodBudget, FaithfulConstantGammaApproachesTheTargetWithoutOvershoot) {
  Forest forest;
  LodBudget budget;
  budget.adaptiveGamma = false;
  const size_t atOne = forest.draw(walkCamera(0), 1.0f);
  budget.targetTriangles = atOne / 2;
  size_t c = atOne;
  double last = static_cast<double>(c) / static_cast<double>(budget.targetTriangles);
  for (int frame = 1; frame <= 60; ++frame) {
    c = forest.draw(walkCamera(0), budget.update(c));
    const double r = static_cast<double>(c) / static_cast<double>(budget.targetTriangles);
    EXPECT_LE(r, last + 1e-9) << frame;
    EXPECT_GT(r, 0.9) << frame;
    last = r;
  }
  EXPECT_LT(relativeError(c, budget.targetTriangles), 0.10);
}

TEST(Lod, SmallCameraStepChangesEveryBranchContinuously) {
  Forest a, b;
  const Camera c0 = walkCamera(20);
  for (float step : {0.01f, 0.001f}) {
    Camera c1 = c0;
    c1.target.x += step;
    const size_t t0 = a.draw(c0, 0.2f), t1 = b.draw(c1, 0.2f);  // a G at which many branches fade
    ASSERT_EQ(a.visible, b.visible) << "the step must not move a tree across the frustum edge";
    float maxScaleJump = 0, maxBaseJump = 0;
    size_t fading = 0;
    for (size_t i = 0; i < a.trees.size(); ++i) {
      if (!a.visible[i]) continue;
      for (size_t j = 0; j < a.lods[i].size(); ++j) {
        const BranchLod& p = a.lods[i][j];
        const BranchLod& q = b.lods[i][j];
        maxScaleJump = std::max(maxScaleJump, std::fabs(p.scale - q.scale));
        maxBaseJump = std::max(maxBaseJump, glm::length(p.base - q.base));
        fading += (p.scale > 0.0f && p.scale < 1.0f) ? 1 : 0;
      }
    }
    EXPECT_GT(fading, 10u) << "the view should hold branches in their fade band";
    // σ is Lipschitz in the camera position: a jump would not shrink with the step.
    EXPECT_LT(maxScaleJump, 2.0f * step) << "step " << step;
    EXPECT_LT(maxBaseJump, 2.0f * step) << "step " << step;
    EXPECT_LT(relativeError(t1, t0), 0.01) << "step " << step;
  }
}

TEST(Lod, GlobalFactorChangesScalesContinuously) {
  Forest a, b;
  a.draw(walkCamera(10), 0.2f);
  b.draw(walkCamera(10), 0.2002f);
  float maxScaleJump = 0;
  for (size_t i = 0; i < a.trees.size(); ++i) {
    for (size_t j = 0; a.visible[i] && j < a.lods[i].size(); ++j) {
      maxScaleJump = std::max(maxScaleJump, std::fabs(a.lods[i][j].scale - b.lods[i][j].scale));
    }
  }
  EXPECT_LT(maxScaleJump, 0.01f);
}

TEST(Lod, FarTreeGetsFarFewerTrianglesThanNearOne) {
  const Skeleton s = generateSkeleton(test::naturalSpecies(), 3);
  Pose pose;
  restPose(s, pose);
  auto trianglesAt = [&](float distance) {
    Camera c;
    c.target = glm::vec3(0, 0, 4);
    c.distance = distance;
    c.farPlane = 5000;
    std::vector<BranchFrame> frames;
    forwardKinematics(s, pose, BranchFrame{}, 1.0f, frames);
    std::vector<BranchLod> lod;
    selectLod(s, frames, 1.0f, makeLodView(c, kWidth, kHeight), 1.0f, LodSettings{}, {}, lod);
    Mesh m;
    buildMesh(s, frames, 1.0f, lod, m);
    return m.triangleCount();
  };
  const size_t near = trianglesAt(15), far = trianglesAt(150), farther = trianglesAt(800);
  const size_t veryFar = trianglesAt(10000);
  // At 150 m most branches sit at their 3-segment floor; from about 300 m the twigs fade, then go.
  EXPECT_LT(far * 3, near) << near << " " << far;
  EXPECT_LT(farther * 10, near) << near << " " << farther;
  EXPECT_EQ(veryFar, 0u);
}

TEST(Lod, LeafDensityForGrowthInvertsTheLargestDrawnGrowth) {
  // Up to 150: beyond about 165 the density would fall under leafThreshold's floor of 1e-4.
  for (float g = 1.05f; g < 150.0f; g *= 1.07f) {
    const float d = leafDensityForGrowth(g);
    EXPECT_LE(leafDrawnGrowth(d), g * 1.001f) << g;
    EXPECT_GE(leafDrawnGrowth(d), g * 0.99f) << g;  // the smallest such density: thinner would exceed g
  }
  EXPECT_EQ(leafDensityForGrowth(1.0f), 1.0f);
  EXPECT_EQ(leafDensityForGrowth(0.5f), 1.0f);
}

TEST(Lod, ACapOnTheDrawnLeafSizeHoldsAtALowFactor) {
  // A low G (a small budget) thins near foliage to a few leaves drawn at about leafFullPx / G on screen;
  // with maxLeafPx no drawn leaf is longer than max(its true projected length, maxLeafPx).
  const auto oak = loadSpeciesFile(std::string(SEEDWOOD_PRESETS_DIR) + "/species/oak.json");
  ASSERT_TRUE(oak.ok());
  const Skeleton s = generateSkeleton(oak.value(), 1);
  const std::vector<BranchFrame> frames = test::restFrames(s);
  Camera c;
  c.target = glm::vec3(0, 0, 6);
  c.distance = 25;
  c.farPlane = 5000;
  const LodView view = makeLodView(c, kWidth, kHeight);
  const float factor = 0.2f, leafSize = s.leaves.front().size;
  // The largest drawn leaf over max(true length, cap), over the branches that draw leaves.
  auto worstOver = [&](const LodSettings& settings, float cap, size_t* drawnLeaves) {
    std::vector<BranchLod> lod;
    selectLod(s, frames, 1.0f, view, factor, settings, {}, lod);
    float worst = 0;
    *drawnLeaves = 0;
    for (size_t i = 0; i < s.branches.size(); ++i) {
      const uint32_t drawn = lodLeavesDrawn(s, lod, i);
      if (drawn == 0) continue;
      *drawnLeaves += drawn;
      const float truePx = leafSize * view.kappa / glm::length(branchMiddle(s.branches[i], frames[i], 1.0f) - view.eye);
      worst = std::max(worst, truePx * leafDrawnGrowth(lod[i].leafDensity) / std::max(truePx, cap));
    }
    return worst;
  };
  const float cap = 12.0f;
  LodSettings capped;
  capped.maxLeafPx = cap;
  size_t plainLeaves = 0, cappedLeaves = 0;
  const float plain = worstOver(LodSettings{}, cap, &plainLeaves);
  const float held = worstOver(capped, cap, &cappedLeaves);
  EXPECT_GT(plain, 1.5f) << "without the cap the thinned leaves are drawn far above " << cap << " px";
  EXPECT_LE(held, 1.001f);
  EXPECT_GT(cappedLeaves, plainLeaves);  // the cap keeps more, smaller leaves
  std::printf("G %.1f: largest leaf %.2fx max(true, %g px) without the cap (%zu leaves), %.3fx with it (%zu leaves)\n",
              factor, plain, cap, plainLeaves, held, cappedLeaves);
}

TEST(Lod, FoliageOutlivesItsTwigsWithItsAreaKept) {
  // The oak preset: 9,000 leaves, so thinning has enough of them to keep the area (a mean over keys).
  const auto oak = loadSpeciesFile(std::string(SEEDWOOD_PRESETS_DIR) + "/species/oak.json");
  ASSERT_TRUE(oak.ok());
  const Skeleton s = generateSkeleton(oak.value(), 1);
  const std::vector<BranchFrame> frames = test::restFrames(s);
  auto leafArea = [](const Mesh& m) { return test::surfaceArea(m.leaves); };
  Mesh full;
  buildMesh(s, frames, 1.0f, MeshDetail{}, full);
  const double fullArea = leafArea(full);
  size_t leafBearing = 0;
  for (const Branch& b : s.branches) leafBearing += b.leafCount > 0 ? 1 : 0;
  size_t mostlyDropped = 0;
  for (float distance : {60.0f, 120.0f, 200.0f}) {
    Camera c;
    c.target = glm::vec3(0, 0, 6);
    c.distance = distance;
    c.farPlane = 5000;
    std::vector<BranchLod> lod;
    selectLod(s, frames, 1.0f, makeLodView(c, kWidth, kHeight), 1.0f, LodSettings{}, {}, lod);
    size_t dropped = 0;
    for (size_t i = 0; i < s.branches.size(); ++i) dropped += s.branches[i].leafCount > 0 && lod[i].scale <= 0.0f;
    mostlyDropped += dropped * 2 > leafBearing ? 1 : 0;
    Mesh m;
    buildMesh(s, frames, 1.0f, lod, m);
    EXPECT_LT(m.leaves.vertices.size(), full.leaves.vertices.size()) << "thinned at " << distance;
    if (distance >= 120.0f) {
      EXPECT_LT(m.leaves.vertices.size() * 4, full.leaves.vertices.size()) << distance;
    }
    // The leaves of dropped twigs stay, grown: the foliage area holds within 15 %.
    EXPECT_NEAR(leafArea(m) / fullArea, 1.0, 0.15) << distance << " m, " << dropped << " of " << leafBearing
                                                     << " leaf-bearing twigs dropped";
  }
  EXPECT_GE(mostlyDropped, 2u) << "the far views must drop most twigs";
}

TEST(Lod, FrustumCullingDropsTreesBehindTheCameraAndKeepsTreesInFront) {
  Camera c;  // yaw 30: looks along (sin 30°, cos 30°) on the ground
  c.target = glm::vec3(0, 0, 2);
  c.pitch = 0;
  const LodView v = makeLodView(c, kWidth, kHeight);
  const glm::vec3 forward(std::sin(glm::radians(30.0f)), std::cos(glm::radians(30.0f)), 0.0f);
  EXPECT_TRUE(sphereVisible(v, c.target, 1.0f));
  EXPECT_TRUE(sphereVisible(v, v.eye + 50.0f * forward, 5.0f));
  EXPECT_FALSE(sphereVisible(v, v.eye - 10.0f * forward, 5.0f));
  EXPECT_FALSE(sphereVisible(v, v.eye - 200.0f * forward, 50.0f));
  EXPECT_TRUE(sphereVisible(v, v.eye - 3.0f * forward, 5.0f));  // the eye is inside the sphere
  EXPECT_FALSE(sphereVisible(v, v.eye + 3000.0f * forward, 5.0f));  // beyond the far plane
  EXPECT_NEAR(v.kappa, kHeight / (2.0f * std::tan(glm::radians(22.5f))), 1e-3f);

  // Trees behind the camera of the walk are culled, and they draw nothing.
  Forest forest;
  Camera walk = walkCamera(100);  // eye at about (18, 18): the first row is behind it
  forest.draw(walk, 1.0f);
  EXPECT_FALSE(forest.visible[0]);
  EXPECT_TRUE(forest.visible[35]);
}

TEST(Lod, BoundsHoldEveryVertexOfTheTree) {
  const Skeleton s = generateSkeleton(test::naturalSpecies(), 5);
  Pose pose;
  restPose(s, pose);
  std::vector<BranchFrame> frames;
  Transform t;
  t.position = glm::vec3(3, -2, 0);
  t.yaw = 40;
  t.scale = 1.7f;
  forwardKinematics(s, pose, instanceFrame(t), t.scale, frames);
  Mesh m;
  buildMesh(s, frames, t.scale, MeshDetail{}, m);
  const BoundingSphere b = treeBounds(s, frames, t.scale);
  for (const MeshPart* part : {&m.bark, &m.leaves}) {
    for (const MeshVertex& v : part->vertices) ASSERT_LE(glm::length(v.position - b.center), b.radius);
  }
  // The runtime's form from cached reaches gives the same sphere, bit for bit.
  std::vector<float> reach;
  branchReach(s, t.scale, maxLeafReach(s), reach);
  EXPECT_EQ(treeBounds(frames, reach), b);
}

TEST(Lod, MustKeepBranchesAndTheirAncestorsAreNeverDropped) {
  const Skeleton s = generateSkeleton(test::naturalSpecies(), 2);
  const std::vector<BranchFrame> frames = test::restFrames(s);
  Camera far;
  far.distance = 1500;
  far.farPlane = 5000;
  std::vector<uint8_t> keep(s.branches.size(), 0);
  const BranchIndex twig = static_cast<BranchIndex>(s.branches.size() - 1);  // a deepest branch
  keep[twig] = 1;
  std::vector<BranchLod> lod;
  selectLod(s, frames, 1.0f, makeLodView(far, kWidth, kHeight), 0.01f, LodSettings{}, keep, lod);
  std::vector<uint8_t> chain(s.branches.size(), 0);
  for (BranchIndex i = twig; i != kNoBranch; i = s.branches[i].parent) chain[i] = 1;
  for (size_t i = 0; i < s.branches.size(); ++i) {
    if (chain[i]) {
      EXPECT_EQ(lod[i].scale, 1.0f) << i;
      EXPECT_EQ(lod[i].pinned, 1) << i;
    } else {
      EXPECT_EQ(lod[i].scale, 0.0f) << i;  // that far, everything else goes
    }
  }
  Mesh m;
  buildMesh(s, frames, 1.0f, lod, m);
  EXPECT_GT(m.bark.indices.size(), 0u);
}

TEST(Lod, LargeFactorKeepsEverythingAtFullDetail) {
  Forest forest;
  forest.draw(walkCamera(0), 1e4f);
  for (size_t i = 0; i < forest.trees.size(); ++i) {
    if (!forest.visible[i]) continue;
    const Skeleton& s = forest.skeletons[i];
    for (size_t j = 0; j < s.branches.size(); ++j) {
      const BranchLod& l = forest.lods[i][j];
      ASSERT_EQ(l.scale, 1.0f);
      ASSERT_EQ(l.leafDensity, 1.0f);
      ASSERT_EQ(l.radial, forest.settings.maxRadial);
      ASSERT_EQ(l.base, forest.frames[i][j].origin);  // bit for bit: nothing moved
    }
  }
}

TEST(Lod, ChildrenOfAFadingBranchShrinkWithItAndStayAttached) {
  Forest forest;
  forest.draw(walkCamera(30), 0.1f);
  size_t checked = 0;
  for (size_t i = 0; i < forest.trees.size(); ++i) {
    if (!forest.visible[i]) continue;
    const Skeleton& s = forest.skeletons[i];
    const auto& f = forest.frames[i];
    const auto& lod = forest.lods[i];
    for (size_t j = 1; j < s.branches.size(); ++j) {
      const BranchIndex p = s.branches[j].parent;
      EXPECT_LE(lod[j].scale, lod[p].scale);
      // The base sits on the mother's centreline scaled by σ_p about her own (moved) base.
      const glm::vec3 want = lod[p].base + lod[p].scale * (f[j].origin - f[p].origin);
      EXPECT_LT(glm::length(lod[j].base - want), 1e-4f);
      checked += lod[p].scale > 0.0f && lod[p].scale < 1.0f;
    }
  }
  EXPECT_GT(checked, 0u);
}

TEST(Lod, NoHeapAllocationPerFrameAfterWarmUp) {
  Forest forest;
  LodBudget budget;
  budget.targetTriangles = 60000;
  size_t c = 0;
  for (int k = 0; k < 20; ++k) c = forest.draw(walkCamera(k), budget.update(c));
  // A runtime reserves head-room once; the measured frames then fit the warm buffers.
  forest.mesh.bark.vertices.reserve(2 * forest.mesh.bark.vertices.capacity());
  forest.mesh.bark.indices.reserve(2 * forest.mesh.bark.indices.capacity());
  forest.mesh.leaves.vertices.reserve(2 * forest.mesh.leaves.vertices.capacity());
  forest.mesh.leaves.indices.reserve(2 * forest.mesh.leaves.indices.capacity());
  gAllocations = 0;
  gCountAllocations = true;
  for (int k = 20; k < 25; ++k) c = forest.draw(walkCamera(k), budget.update(c));
  for (int k = 25; k < 30; ++k) c = forest.drawPredicted(walkCamera(k), budget);
  gCountAllocations = false;
  EXPECT_EQ(gAllocations, 0u);
  EXPECT_GT(c, 0u);
}

}  // namespace seedwood::core
