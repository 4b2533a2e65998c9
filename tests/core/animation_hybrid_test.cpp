// docs/model.md §7 E4 (hybrid tree: continuity of both switches, consistent forcing) and E5 (grab with wind).
#include <bit>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "animation/animate_tree.h"
#include "forest/forest.h"
#include "test_species.h"
#include "skeleton/centerline.h"

namespace seedwood::core {
namespace {

constexpr TreeId kTree{0};

float maxAbsDiff(const Pose& a, const Pose& b) {
  float m = 0;
  for (size_t i = 0; i < a.theta.size(); ++i) {
    m = std::max(m, std::max(std::fabs(a.theta[i] - b.theta[i]), std::fabs(a.phi[i] - b.phi[i])));
  }
  return m;
}

}  // namespace

// E4: with the consistent forcing (§6.6) a physical tree follows the procedural one.
TEST(Hybrid, DefaultModePhysicalFollowsProceduralWithin2e3) {
  for (Integrator integ : {Integrator::Implicit, Integrator::Symplectic}) {
    ForestSettings phys;
    phys.physicalDepth = kDepthCount;
    phys.params.integrator = integ;
    Forest a(test::modelTreeForest(AnimationMode::Default, glm::vec3(0.825f, 0.3f, 0)), phys);
    Forest b(test::modelTreeForest(AnimationMode::Default, glm::vec3(0.825f, 0.3f, 0)));
    float worst = 0, amplitude = 0;
    const double dt = 1.0 / 60.0;
    for (int k = 0; k <= 600; ++k) {
      a.update(k * dt, k ? dt : 0.0, unculledView(a.desc().camera));
      b.update(k * dt, k ? dt : 0.0, unculledView(b.desc().camera));
      worst = std::max(worst, maxAbsDiff(a.pose(kTree), b.pose(kTree)));
      Pose rest;
      restPose(b.skeleton(kTree), rest);
      amplitude = std::max(amplitude, maxAbsDiff(b.pose(kTree), rest));
    }
    std::printf("integrator %d: max |q_phys - q_proc| over 10 s = %.3g rad (procedural amplitude %.3g)\n",
                static_cast<int>(integ), worst, amplitude);
    EXPECT_LT(worst, 2e-3f);
    EXPECT_EQ(a.physicalStore().size(), a.skeleton(kTree).branches.size());
  }
}

// E4: procedural→physical is instantaneous with the same angle and velocity; physical→procedural
// blends with smoothstep within the §6.4 bound, reversibly, and frees the records at the end.
TEST(Hybrid, SwitchesAreContinuousAndReversible) {
  for (AnimationMode mode : {AnimationMode::Faithful, AnimationMode::Default}) {
    const glm::vec3 force = mode == AnimationMode::Faithful ? glm::vec3(0.05f, 0.02f, 0) : glm::vec3(0.825f, 0.3f, 0);
    Forest f(test::modelTreeForest(mode, force));
    Forest twin(test::modelTreeForest(mode, force));  // always procedural
    const double dt = 1.0 / 60.0;
    const float T_B = f.settings().params.blendTime;
    const Skeleton& s = f.skeleton(kTree);
    const size_t n = s.branches.size();
    Pose prev, twinPrev;
    float maxSwitchJump = 0, maxBlendRatio = 0;
    int frame = 0;
    auto step = [&](int physicalDepth) {
      f.settings().physicalDepth = physicalDepth;
      f.update(frame * dt, frame ? dt : 0.0, unculledView(f.desc().camera));
      twin.update(frame * dt, frame ? dt : 0.0, unculledView(twin.desc().camera));
      ++frame;
    };
    for (int k = 0; k < 90; ++k) step(0);
    prev = f.pose(kTree);
    twinPrev = twin.pose(kTree);
    // Procedural → physical.
    step(kDepthCount);
    EXPECT_EQ(f.pose(kTree), twin.pose(kTree)) << "θ̄ = θ̃ exactly at the switch";
    EXPECT_EQ(f.physicalStore().size(), n);
    float procRate = 0;
    for (size_t i = 0; i < n; ++i) {
      procRate = std::max(procRate, std::fabs(twin.pose(kTree).theta[i] - twinPrev.theta[i]));
      procRate = std::max(procRate, std::fabs(twin.pose(kTree).phi[i] - twinPrev.phi[i]));
    }
    prev = f.pose(kTree);
    twinPrev = twin.pose(kTree);
    step(kDepthCount);
    // The first physical frame moves within 2 max|θ̃̇| Δt. In faithful mode the acceleration jump of stiff
    // twigs (spring against a large uniform-force deviation, docs/model.md W10) exceeds it: checked up to depth 1.
    const int checkedDepth = mode == AnimationMode::Faithful ? 1 : kDepthCount;
    float first = 0, firstAll = 0;
    for (size_t i = 0; i < n; ++i) {
      const float c = std::max(std::fabs(f.pose(kTree).theta[i] - prev.theta[i]), std::fabs(f.pose(kTree).phi[i] - prev.phi[i]));
      firstAll = std::max(firstAll, c);
      if (s.branches[i].depth <= checkedDepth) first = std::max(first, c);
    }
    EXPECT_LE(first, 2.0f * procRate * 1.05f + 1e-6f) << "first physical frame within 2 max|θ̃̇| Δt";
    maxSwitchJump = firstAll;
    for (int k = 0; k < 120; ++k) step(kDepthCount);

    // Physical → procedural, reversed at u ≈ 0.5, then completed.
    for (int k = 0; k < 400; ++k) {
      const int depth = (k >= 45 && k < 70) ? kDepthCount : 0;
      const Pose before = f.pose(kTree);
      const Pose twinBefore = twin.pose(kTree);
      std::vector<PhysicalRecord> records(n);
      for (size_t i = 0; i < n; ++i) {
        const PhysicalRecord* r = f.physicalStore().find(PhysicalKey{0, s.branches[i].id});
        if (r != nullptr) records[i] = *r;
      }
      const bool hadRecords = f.physicalStore().size() == n;
      step(depth);
      if (!hadRecords) continue;
      for (size_t i = 0; i < n; ++i) {
        const Branch& b = s.branches[i];
        const float rest[2] = {restTheta(b), b.phi0};
        (void)rest;
        const float bar[2] = {records[i].first, records[i].second};
        const float barRate[2] = {records[i].firstRate, records[i].secondRate};
        const float tilde[2] = {twinBefore.theta[i], twinBefore.phi[i]};
        const float tildeNow[2] = {twin.pose(kTree).theta[i], twin.pose(kTree).phi[i]};
        const float shown[2] = {before.theta[i], before.phi[i]};
        const float now[2] = {f.pose(kTree).theta[i], f.pose(kTree).phi[i]};
        for (int a = 0; a < 2; ++a) {
          const float bound = std::fabs(barRate[a]) * static_cast<float>(dt) + std::fabs(tildeNow[a] - tilde[a]) +
                              std::fabs(bar[a] - tilde[a]) * 1.5f * static_cast<float>(dt) / T_B;
          const float change = std::fabs(now[a] - shown[a]);
          ASSERT_LE(change, 1.1f * bound + 1e-5f) << "frame " << k << " branch " << i;
          if (bound > 1e-5f) maxBlendRatio = std::max(maxBlendRatio, change / bound);
        }
      }
    }
    EXPECT_EQ(f.physicalStore().size(), 0u) << "records freed after the blend";
    EXPECT_EQ(f.pose(kTree), twin.pose(kTree)) << "back to procedural exactly";
    std::printf("mode %d: first physical frame change %.3g rad (all depths) (2 max|q~'| dt = %.3g); blend change / bound max %.3f\n",
                static_cast<int>(mode), maxSwitchJump, 2 * procRate, maxBlendRatio);
  }
}

// E5: the user pulls a branch while the wind blows; the physical LOD covers its depth; after release the
// tree settles, blends back and the records are freed.
TEST(Hybrid, GrabbedBranchFollowsThePullAndReleaseFreesRecords) {
  for (AnimationMode mode : {AnimationMode::Default, AnimationMode::Faithful}) {
    const glm::vec3 force = mode == AnimationMode::Faithful ? glm::vec3(0.05f, 0, 0) : glm::vec3(0.825f, 0, 0);
    Forest f(test::modelTreeForest(mode, force));
    const Skeleton& s = f.skeleton(kTree);
    const double dt = 1.0 / 60.0;
    int frame = 0;
    auto update = [&] {
      f.update(frame * dt, frame ? dt : 0.0, unculledView(f.desc().camera));
      ++frame;
    };
    for (int k = 0; k < 30; ++k) update();
    BranchIndex g = kNoBranch;  // a depth-2 branch
    for (BranchIndex i = 0; i < s.branches.size(); ++i) {
      if (s.branches[i].depth == 2) {
        g = i;
        break;
      }
    }
    ASSERT_NE(g, kNoBranch);
    const Branch& gb = s.branches[g];
    auto tipOf = [&](BranchIndex i) {
      const BranchFrame& fr = f.frames(kTree)[i];
      return fr.origin + fr.rotation * centerlinePoint(s.branches[i], s.branches[i].length);
    };
    const glm::vec3 tip0 = tipOf(g);
    const glm::vec3 target = tip0 + glm::vec3(0, 1.0f, 0);  // pull 1 m to the right (+y)
    ASSERT_TRUE(f.grab(kTree, g, target));
    float startDistance = glm::length(tipOf(g) - target);
    Pose prevPose = f.pose(kTree);
    float procMotion = 0;
    for (int k = 0; k < 180; ++k) {
      update();
      for (size_t i = 0; i < s.branches.size(); ++i) {
        const BranchMode m = f.branchMode(kTree, static_cast<BranchIndex>(i));
        if (s.branches[i].depth <= gb.depth) {
          ASSERT_EQ(m, BranchMode::Physical);
        } else {
          ASSERT_EQ(m, BranchMode::Procedural);
        }
        if (s.branches[i].depth > gb.depth) {
          procMotion = std::max(procMotion, std::fabs(f.pose(kTree).phi[i] - prevPose.phi[i]));
        }
      }
      prevPose = f.pose(kTree);
    }
    const float endDistance = glm::length(tipOf(g) - target);
    const float moved = glm::dot(tipOf(g) - tip0, glm::vec3(0, 1, 0));
    std::printf("mode %d: grabbed tip distance to target %.3f -> %.3f m, moved %.3f m towards the pull; records %zu\n",
                static_cast<int>(mode), startDistance, endDistance, moved, f.physicalStore().size());
    EXPECT_LT(endDistance, 0.8f * startDistance);
    EXPECT_GT(moved, 0.2f);
    EXPECT_GT(procMotion, 0.0f) << "the wind still moves the procedural levels";
    size_t expected = 0;
    for (const Branch& b : s.branches) expected += b.depth <= gb.depth ? 1 : 0;
    EXPECT_EQ(f.physicalStore().size(), expected);

    f.release();
    int frames = 0;
    while (f.physicalStore().size() > 0 && frames < 60 * 60) {
      update();
      ++frames;
    }
    std::printf("mode %d: records freed %.2f s after release\n", static_cast<int>(mode), frames * dt);
    EXPECT_EQ(f.physicalStore().size(), 0u);
    EXPECT_EQ(f.animation(kTree).grab, GrabPhase::None);
    EXPECT_FALSE(f.grabbedTree().has_value());
  }
}

// The CLI's constant-force pull: the tip moves along the force, the grabbed depth is physical.
TEST(Hybrid, ConstantForcePullMovesTheTipAlongTheForce) {
  ForestDesc d = test::modelTreeForest(AnimationMode::Default, glm::vec3(0.825f, 0, 0));
  d.winds.clear();  // no wind: any motion is the pull's
  Forest f(d);
  const Skeleton& s = f.skeleton(kTree);
  const BranchIndex g = s.branches[0].firstChild;  // a depth-1 limb
  auto tip = [&] {
    const BranchFrame& fr = f.frames(kTree)[g];
    return fr.origin + fr.rotation * centerlinePoint(s.branches[g], s.branches[g].length);
  };
  f.update(0, 0, unculledView(d.camera));
  const glm::vec3 tip0 = tip();
  const glm::vec3 force(0, 0, -40);  // pull the limb down
  ASSERT_TRUE(f.pull(kTree, g, force));
  for (int k = 1; k <= 120; ++k) f.update(k / 60.0, 1 / 60.0, unculledView(d.camera));
  EXPECT_LT(tip().z, tip0.z - 0.05f);
  EXPECT_EQ(f.branchMode(kTree, 0), BranchMode::Physical);
  EXPECT_EQ(f.branchMode(kTree, g), BranchMode::Physical);
  EXPECT_EQ(f.physicalStore().size(), 1u + s.branches[0].childCount);
  f.release();
  for (int k = 121; k <= 900 && f.physicalStore().size() > 0; ++k) f.update(k / 60.0, 1 / 60.0, unculledView(d.camera));
  EXPECT_EQ(f.physicalStore().size(), 0u);
  Pose rest;
  restPose(s, rest);
  EXPECT_EQ(f.pose(kTree), rest) << "no wind: back to the rest pose exactly once procedural";
}

}  // namespace seedwood::core

namespace seedwood::core {

// Animation LOD moves the boundary between mobile and fixed depths as the camera comes and goes; the
// joints past it are written only when the last pose had them moving. Whatever the history, every fixed
// joint must hold exactly its rest angles, bit for bit, and the mobile ones must move.
TEST(Hybrid, FixedJointsHoldTheirRestAnglesExactlyAsTheMobileDepthsChange) {
  Forest f(test::modelTreeForest(AnimationMode::Default, glm::vec3(30, 0, 0)));
  const Skeleton& s = f.skeleton(kTree);
  Camera cam = f.desc().camera;
  int mobileMin = kDepthCount, mobileMax = 0;
  for (int k = 0; k < 480; ++k) {
    // Near (every depth mobile), far (the trunk only), then near again.
    cam.distance = k < 160 ? 10.0f : k < 320 ? 140.0f : 10.0f;
    f.update(k / 30.0, 1 / 30.0, unculledView(cam));
    int mobile = 0;
    for (int d = 0; d < kDepthCount; ++d) mobile += depthMode(f.animation(kTree), d) != BranchMode::Fixed ? 1 : 0;
    mobileMin = std::min(mobileMin, mobile);
    mobileMax = std::max(mobileMax, mobile);
    const Pose& p = f.pose(kTree);
    for (size_t i = 0; i < s.branches.size(); ++i) {
      const Branch& b = s.branches[i];
      if (f.branchMode(kTree, static_cast<BranchIndex>(i)) != BranchMode::Fixed) continue;
      ASSERT_EQ(std::bit_cast<uint32_t>(p.theta[i]), std::bit_cast<uint32_t>(restTheta(b))) << "frame " << k << " branch " << i;
      ASSERT_EQ(std::bit_cast<uint32_t>(p.phi[i]), std::bit_cast<uint32_t>(b.phi0)) << "frame " << k << " branch " << i;
    }
  }
  EXPECT_GE(mobileMax, 3) << "near, several depths move";
  EXPECT_LE(mobileMin, 1) << "far, only the trunk moves";
}

}  // namespace seedwood::core

#include "io/load_scene.h"

namespace seedwood::core {
namespace {

struct TestPull {
  TreeId tree;
  BranchIndex branch = 0;
  glm::vec3 force{0.0f};
  double t0 = 0, t1 = 0;
};

/// Runs `f` at frame step dt with constant pulls over [t0, t1) each (in time order, not overlapping); returns
/// the time from the last release to the frame at which every tree is handed back (grab phase None, no
/// record left), or -1 if that does not happen within `after` seconds.
double handBackTime(Forest& f, const std::vector<TestPull>& pulls, double dt, double after) {
  const double end = pulls.back().t1;
  int held = -1;
  for (long k = 0;; ++k) {
    const double t = static_cast<double>(k) * dt;
    int want = -1;
    for (size_t g = 0; g < pulls.size(); ++g) {
      if (pulls[g].t0 <= t && t < pulls[g].t1) want = static_cast<int>(g);
    }
    if (want != held) {
      if (want >= 0) {
        EXPECT_TRUE(f.pull(pulls[want].tree, pulls[want].branch, pulls[want].force));
      } else {
        f.release();
      }
      held = want;
    }
    f.update(t, k == 0 ? 0.0 : dt, unculledView(f.desc().camera));
    if (t < end) continue;
    bool none = f.physicalStore().size() == 0;
    for (uint32_t i = 0; i < f.treeCount(); ++i) none = none && f.animation(TreeId{i}).grab == GrabPhase::None;
    if (none) return t - end;
    if (t - end > after) return -1;
  }
}

}  // namespace

// Issue: a tree released in wind stayed physical for ever (the default-mode settle criterion never passed,
// and nothing bounded it in time). The settle time is now a deadline in both modes: the hand-back takes at
// most settleTime + blendTime (+ two frames) in any wind, with every integrator.
TEST(Hybrid, ReleaseInStrongWindHandsBackWithinSettlePlusBlendTime) {
  for (AnimationMode mode : {AnimationMode::Default, AnimationMode::Faithful}) {
    for (Integrator integ : {Integrator::Paper, Integrator::Symplectic, Integrator::Implicit}) {
      for (float wind : {0.0f, 1.0f, 30.0f}) {
        const glm::vec3 force = (mode == AnimationMode::Faithful ? 0.05f : 0.825f) * wind * glm::vec3(1, 0.3f, 0);
        ForestSettings settings;
        settings.params.integrator = integ;
        Forest f(test::modelTreeForest(mode, force), settings);
        const Skeleton& s = f.skeleton(kTree);
        const BranchIndex limb = s.branches[0].firstChild;
        const double dt = 1.0 / 60.0;
        const double bound = settings.params.settleTime + settings.params.blendTime + 2 * dt;
        const double t = handBackTime(f, {{kTree, limb, {0, 0, -60}, 1, 3}}, dt, 2 * bound);
        std::printf("mode %d integrator %d wind x%g: handed back %.3f s after release (bound %.3f s)\n",
                    static_cast<int>(mode), static_cast<int>(integ), wind, t, bound);
        EXPECT_GE(t, 0.0);
        EXPECT_LE(t, bound);
      }
    }
  }
}

// The issue's two reproductions: the birch preset pulled at 80 N, and two grabs in the grove.
TEST(Hybrid, PresetGrabsOfTheIssueHandBack) {
  const std::string dir = std::string(SEEDWOOD_SOURCE_DIR) + "/presets/";
  {
    auto scene = loadSceneFile(dir + "species/birch.json");
    ASSERT_TRUE(scene);
    Forest f(scene.value().forest);
    const double t = handBackTime(f, {{TreeId{0}, 3, {0, 0, 80}, 1, 3}}, 0.0083333, 20);
    std::printf("birch: handed back %.3f s after release\n", t);
    EXPECT_GE(t, 0.0);
    EXPECT_LE(t, 3.0 + 1.5 + 0.02);
  }
  {
    auto scene = loadSceneFile(dir + "forests/grove.json");
    ASSERT_TRUE(scene);
    Forest f(scene.value().forest);
    const double dt = 1.0 / 60.0;
    const double t = handBackTime(f, {{TreeId{2}, 3, {0, 40, 0}, 1, 2}, {TreeId{5}, 4, {30, 0, 0}, 4, 5}}, dt, 20);
    std::printf("grove: handed back %.3f s after the last release\n", t);
    EXPECT_GE(t, 0.0);
    EXPECT_LE(t, 3.0 + 1.5 + 2 * dt);
  }
}

}  // namespace seedwood::core
