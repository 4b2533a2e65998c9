// docs/model.md §7 E1 (procedural animation with LOD) and E2 (no wind → no cost).
#include <cmath>
#include <cstdio>
#include <numbers>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "animation/animation_lod.h"
#include "animation/procedural_response.h"
#include "animation/animate_tree.h"
#include "forest/forest.h"
#include "test_species.h"
#include "skeleton/centerline.h"
#include "skeleton/generate_skeleton.h"

namespace seedwood::core {
namespace {

ForestDesc oneTree(AnimationMode mode, glm::vec3 force, glm::vec2 windAt = {0, 0}) {
  ForestDesc d;
  d.species.push_back(SpeciesEntry{"t", "", test::modelTree()});
  d.trees.push_back(TreeInstance{0, 1, Transform{}});
  WindPrimitive w;
  w.radius = 30;
  w.force = force;
  w.pulsation = 2.0f * std::numbers::pi_v<float> * 0.5f;
  w.trajectory.keys = {TrajectoryKey{0, windAt}};
  d.winds.push_back(w);
  d.animationMode = mode;
  d.camera.target = {0, 0, 4};
  d.camera.distance = 10;
  return d;
}

Pose restOf(const Forest& f, TreeId t) {
  Pose p;
  restPose(f.skeleton(t), p);
  return p;
}

float maxDeviation(const Pose& a, const Pose& b) {
  float m = 0;
  for (size_t i = 0; i < a.theta.size(); ++i) {
    m = std::max(m, std::max(std::fabs(a.theta[i] - b.theta[i]), std::fabs(a.phi[i] - b.phi[i])));
  }
  return m;
}

}  // namespace

TEST(Procedural, NoWindGivesTheRestPoseBitForBit) {
  ForestDesc d = oneTree(AnimationMode::Default, {1, 0, 0});
  d.winds.clear();
  Forest forest(d);
  const Pose rest = restOf(forest, TreeId{0});
  for (int k = 0; k < 120; ++k) {
    forest.update(k / 60.0, 1 / 60.0, unculledView(d.camera));
    ASSERT_EQ(forest.pose(TreeId{0}), rest);
    ASSERT_EQ(forest.evaluatedJoints(), 0u);
  }
}

// Faithful mode holds the paper's linear response within ±faithfulLimit (π) of rest: the forces are small
// enough for every joint to stay below it (with the uniform force a twig swings far more than the trunk, W10:
// the former 0.3 / 0.6 swung a twig 3.3 / 6.7 rad).
TEST(Procedural, ResponseIsLinearInTheForce) {
  Forest one(oneTree(AnimationMode::Faithful, {0.09f, 0.03f, 0}));
  Forest two(oneTree(AnimationMode::Faithful, {0.18f, 0.06f, 0}));
  const TreeId t{0};
  const Pose rest = restOf(one, t);
  for (int k = 1; k < 60; ++k) {
    one.update(k / 30.0, 1 / 30.0, unculledView(one.desc().camera));
    two.update(k / 30.0, 1 / 30.0, unculledView(two.desc().camera));
    for (size_t i = 0; i < rest.theta.size(); ++i) {
      ASSERT_NEAR(two.pose(t).theta[i] - rest.theta[i], 2.0f * (one.pose(t).theta[i] - rest.theta[i]), 2e-5f);
      ASSERT_NEAR(two.pose(t).phi[i] - rest.phi[i], 2.0f * (one.pose(t).phi[i] - rest.phi[i]), 2e-5f);
    }
  }
}

TEST(Procedural, WindAlongTheBranchAxisGivesNoMotion) {
  const Skeleton s = generateSkeleton(test::modelTree(), 1);
  ProceduralRest rest;
  buildProceduralRest(s, BranchFrame{}, 1.0f, AnimationParams{}, rest);
  Pose pose;
  restPose(s, pose);
  std::vector<BranchFrame> frames;
  forwardKinematics(s, pose, BranchFrame{}, 1.0f, frames);
  for (size_t i = 0; i < s.branches.size(); ++i) {
    const glm::vec3 z = frames[i].rotation[2];
    EXPECT_NEAR(glm::dot(rest.gainFirst[i], z), 0.0f, 1e-6f * glm::length(rest.gainFirst[i]) + 1e-9f);
    EXPECT_NEAR(glm::dot(rest.gainSecond[i], z), 0.0f, 1e-6f * glm::length(rest.gainSecond[i]) + 1e-9f);
  }
  // A vertical wind does not move the (vertical) trunk at all.
  Forest f(oneTree(AnimationMode::Faithful, {0, 0, 0.5f}));
  f.update(0.5, 0.5, unculledView(f.desc().camera));
  EXPECT_EQ(f.pose(TreeId{0}).theta[0], 0.0f);
  EXPECT_EQ(f.pose(TreeId{0}).phi[0], 0.0f);
}

TEST(Procedural, TipsMoveWithTheForce) {
  const glm::vec3 force(0.4f, 0.2f, 0);
  Forest f(oneTree(AnimationMode::Default, force));
  const TreeId t{0};
  std::vector<BranchFrame> rest(f.frames(t).begin(), f.frames(t).end());
  const Skeleton& s = f.skeleton(t);
  // At t = 0.5 s the travelling gust sin(πt − κ·x) is positive over the whole crown (|κ x| < 1.3).
  for (double time : {0.5}) {
    f.update(time, time, unculledView(f.desc().camera));
    for (size_t i = 0; i < s.branches.size(); ++i) {
      const Branch& b = s.branches[i];
      const glm::vec3 tip = f.frames(t)[i].origin + f.frames(t)[i].rotation * centerlinePoint(b, b.length);
      const glm::vec3 tip0 = rest[i].origin + rest[i].rotation * centerlinePoint(b, b.length);
      EXPECT_GT(glm::dot(tip - tip0, force), 0.0f) << "branch " << i << " t " << time;
    }
  }
}

TEST(Procedural, OutsideTheDiskTheTreeStaysAtRestAndTheDiskFollowsItsKeys) {
  ForestDesc d = oneTree(AnimationMode::Faithful, {0.3f, 0, 0});
  d.winds[0].radius = 10;
  d.winds[0].trajectory.keys = {TrajectoryKey{0, {100, 0}}, TrajectoryKey{4, {0, 0}}};
  Forest f(d);
  const Pose rest = restOf(f, TreeId{0});
  f.update(0.25, 0.25, unculledView(d.camera));  // disk at x = 93.75: far away
  EXPECT_EQ(f.pose(TreeId{0}), rest);
  EXPECT_EQ(f.evaluatedJoints(), 0u);
  for (int k = 1; k <= 40; ++k) f.update(0.25 + k * 0.1, 0.1, unculledView(d.camera));  // disk arrives at t = 4
  EXPECT_GT(maxDeviation(f.pose(TreeId{0}), rest), 1e-3f);
}

TEST(Procedural, TreesOutsideEveryWindEvaluateZeroJoints) {
  ForestDesc d = oneTree(AnimationMode::Default, {0.8f, 0, 0});
  d.trees.push_back(TreeInstance{0, 2, Transform{{200, 0, 0}, 0, 1}});
  d.trees.push_back(TreeInstance{0, 3, Transform{{0, 300, 0}, 0, 1}});
  Forest f(d);
  const Pose rest1 = restOf(f, TreeId{1}), rest2 = restOf(f, TreeId{2});
  for (int k = 1; k <= 30; ++k) {
    f.update(k / 30.0, 1 / 30.0, unculledView(d.camera));
    ASSERT_EQ(f.pose(TreeId{1}), rest1);
    ASSERT_EQ(f.pose(TreeId{2}), rest2);
    // Only the windy tree counts: at most its 53 joints per update.
    ASSERT_LE(f.evaluatedJoints(), f.skeleton(TreeId{0}).branches.size());
    ASSERT_GT(f.evaluatedJoints(), 0u);
  }
  EXPECT_EQ(f.animation(TreeId{1}).lod.depth, 0);
  EXPECT_EQ(f.animation(TreeId{0}).lod.depth, 4);
}

// docs/model.md §3.3(b) and §9: with drag scaling the amplitude is about P l / (c_m d̄) at every depth
// (0.030, 0.034, 0.048, 0.061 rad for the test tree and P = 0.83), instead of growing as 1/d̄².
TEST(Procedural, DragScalingGivesComparableAmplitudesAtEveryDepth) {
  const float expected[] = {0.030f, 0.034f, 0.048f, 0.061f};
  Forest f(oneTree(AnimationMode::Default, {0.825f, 0, 0}));
  const TreeId t{0};
  const Skeleton& s = f.skeleton(t);
  const Pose rest = restOf(f, t);
  float amplitude[4] = {0, 0, 0, 0};
  for (int k = 0; k <= 400; ++k) {
    f.update(k * 0.01, 0.01, unculledView(f.desc().camera));
    for (size_t i = 0; i < s.branches.size(); ++i) {
      const int d = s.branches[i].depth;
      amplitude[d] = std::max(amplitude[d], std::max(std::fabs(f.pose(t).theta[i] - rest.theta[i]),
                                                      std::fabs(f.pose(t).phi[i] - rest.phi[i])));
    }
  }
  for (int d = 0; d < 4; ++d) {
    std::printf("depth %d: procedural amplitude %.4f rad (MODEL §9: %.3f)\n", d, amplitude[d], expected[d]);
    EXPECT_NEAR(amplitude[d], expected[d], 0.25f * expected[d]);
  }
}

TEST(AnimationLod, CriterionFollowsWindAndDistance) {
  const AnimationParams p;
  EXPECT_EQ(animationDepthTarget(0.0f, 5.0f, 4, p), 0);
  EXPECT_EQ(animationDepthTarget(1.0f, 5.0f, 4, p), 4);
  EXPECT_EQ(animationDepthTarget(1.0f, 500.0f, 4, p), 1);
  EXPECT_LT(animationDepthTarget(1.0f, 100.0f, 4, p), 4);
  EXPECT_LE(animationDepthTarget(0.2f, 5.0f, 4, p), animationDepthTarget(1.0f, 5.0f, 4, p));
}

TEST(AnimationLod, AlphaIsLinearReversibleAndHonoursHysteresis) {
  AnimationParams p;
  AnimationLod lod;
  const float dt = 0.05f;
  updateAnimationLod(lod, 2, 0, dt, p);
  EXPECT_EQ(lod.depth, 0) << "hysteresis: not applied yet";
  for (int k = 0; k < 6; ++k) updateAnimationLod(lod, 2, 0, dt, p);
  EXPECT_EQ(lod.depth, 2);
  const float a0 = lod.alpha[0];
  updateAnimationLod(lod, 2, 0, dt, p);
  EXPECT_NEAR(lod.alpha[0] - a0, dt / p.lodTransition, 1e-6f);
  EXPECT_NEAR(lod.rate[0], 1.0f / p.lodTransition, 1e-6f);
  EXPECT_EQ(lod.alpha[2], 0.0f);
  // Reverse mid-way: α stays continuous, only its slope flips.
  const float before = lod.alpha[1];
  for (int k = 0; k < 7; ++k) updateAnimationLod(lod, 0, 0, dt, p);
  EXPECT_EQ(lod.depth, 0);
  updateAnimationLod(lod, 0, 0, dt, p);
  EXPECT_LT(lod.alpha[1], before + 8 * dt / p.lodTransition);
  EXPECT_NEAR(lod.rate[1], -1.0f / p.lodTransition, 1e-6f);
  // A physical minimum applies at once.
  AnimationLod forced;
  updateAnimationLod(forced, 0, 3, dt, p);
  EXPECT_GT(forced.alpha[2], 0.0f);
}

// E1(d): per-frame change of the applied angle obeys |Δθ| ≤ |θ̇_w| Δt + |θ_w − θ0| Δt/T_L (to second order),
// also when the transition reverses; doubling T_L halves the ramp term.
TEST(Procedural, FixedMobileTransitionObeysThePerFrameBound) {
  const Skeleton s = generateSkeleton(test::modelTree(), 1);
  ProceduralRest rest;
  AnimationParams p;
  buildProceduralRest(s, BranchFrame{}, 1.0f, p, rest);
  WindPrimitive w;
  w.radius = 100;
  w.force = {0.8f, 0.3f, 0};
  w.pulsation = std::numbers::pi_v<float>;
  const WindField field{std::span<const WindPrimitive>(&w, 1), nullptr, AnimationMode::Default};
  const glm::vec2 centers[1] = {{0, 0}};
  const uint32_t active[1] = {0};
  float alphaAt[2] = {0, 0};
  for (float tl : {1.0f, 2.0f}) {
    p.lodTransition = tl;
    p.lodHysteresis = 0;
    AnimationLod lod;
    const size_t n = s.branches.size();
    std::vector<JointMotion> prev(n), cur(n), full(n);
    const double dt = 1.0 / 60.0;
    float maxRamp = 0;
    for (int k = 0; k <= 240; ++k) {
      const int target = (k < 40 || k > 70) && k < 150 ? 4 : 0;  // on, reverse at k = 40..70, on, off
      updateAnimationLod(lod, target, 0, static_cast<float>(dt), p);
      if (k == 30) alphaAt[tl == 1.0f ? 0 : 1] = lod.alpha[0];
      ProceduralInput in{&field, centers, active, k * dt, lod.alpha, lod.rate, p.softClamp};
      evaluateProcedural(s, rest, in, cur);
      const std::array<float, kDepthCount> ones{1, 1, 1, 1, 1};
      const std::array<float, kDepthCount> zeros{};
      ProceduralInput fullIn{&field, centers, active, k * dt, ones, zeros, p.softClamp};
      evaluateProcedural(s, rest, fullIn, full);
      if (k > 0) {
        for (size_t i = 0; i < n; ++i) {
          for (int a = 0; a < 2; ++a) {
            const float change = std::fabs(cur[i].dev[a] - prev[i].dev[a]);
            const float ramp = std::fabs(full[i].dev[a]) * static_cast<float>(dt) / tl;
            const float bound = std::fabs(full[i].rate[a]) * static_cast<float>(dt) + ramp +
                                0.5f * std::fabs(full[i].accel[a]) * static_cast<float>(dt * dt) + 1e-6f;
            ASSERT_LE(change, bound) << "frame " << k << " branch " << i;
            if (lod.rate[s.branches[i].depth] != 0.0f) maxRamp = std::max(maxRamp, ramp);
          }
        }
      }
      std::swap(prev, cur);
    }
    RecordProperty(tl == 1.0f ? "max_ramp_TL1" : "max_ramp_TL2", std::to_string(maxRamp));
  }
  EXPECT_NEAR(alphaAt[1], 0.5f * alphaAt[0], 1e-5f) << "doubling T_L halves the ramp";
}

}  // namespace seedwood::core
