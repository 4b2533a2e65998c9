#include <cmath>
#include <numbers>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "wind/trajectory.h"
#include "wind/wind_field.h"

namespace seedwood::core {
namespace {

Trajectory path(std::initializer_list<TrajectoryKey> keys, Interpolation interp = Interpolation::Linear,
                Wrap wrap = Wrap::Clamp) {
  Trajectory t;
  t.keys = keys;
  t.interpolation = interp;
  t.wrap = wrap;
  return t;
}

WindPrimitive disk(float radius, glm::vec3 force, float omega) {
  WindPrimitive w;
  w.radius = radius;
  w.force = force;
  w.pulsation = omega;
  return w;
}

}  // namespace

TEST(Trajectory, LinearInterpolatesAndClamps) {
  const Trajectory t = path({{0, {0, 0}}, {2, {10, 0}}, {4, {10, 20}}});
  EXPECT_EQ(trajectoryCenter(t, 1.0), glm::vec2(5, 0));
  EXPECT_EQ(trajectoryCenter(t, 3.0), glm::vec2(10, 10));
  EXPECT_EQ(trajectoryCenter(t, -5.0), glm::vec2(0, 0));
  EXPECT_EQ(trajectoryCenter(t, 99.0), glm::vec2(10, 20));
  EXPECT_EQ(trajectoryCenter(Trajectory{}, 3.0), glm::vec2(0, 0));
}

TEST(Trajectory, LoopWrapsAndSpeedScalesTime) {
  Trajectory t = path({{0, {0, 0}}, {2, {10, 0}}}, Interpolation::Linear, Wrap::Loop);
  EXPECT_NEAR(trajectoryCenter(t, 3.0).x, 5.0f, 1e-5f);
  EXPECT_NEAR(trajectoryCenter(t, 4.5).x, 2.5f, 1e-5f);
  t.speed = 2;
  EXPECT_NEAR(trajectoryCenter(t, 0.5).x, 5.0f, 1e-5f);
}

TEST(Trajectory, CatmullRomPassesThroughKeysAndIsSmooth) {
  const Trajectory t = path({{0, {0, 0}}, {1, {4, 2}}, {2, {6, 8}}, {3, {12, 9}}}, Interpolation::CatmullRom);
  for (int k = 0; k < 4; ++k) {
    const glm::vec2 c = trajectoryCenter(t, k);
    EXPECT_NEAR(c.x, t.keys[k].center.x, 1e-5f);
    EXPECT_NEAR(c.y, t.keys[k].center.y, 1e-5f);
  }
  // C¹ at an inner key: one-sided slopes agree.
  const double h = 1e-3;
  const glm::vec2 left = (trajectoryCenter(t, 1.0) - trajectoryCenter(t, 1.0 - h)) / static_cast<float>(h);
  const glm::vec2 right = (trajectoryCenter(t, 1.0 + h) - trajectoryCenter(t, 1.0)) / static_cast<float>(h);
  EXPECT_NEAR(left.x, right.x, 0.05f);
  EXPECT_NEAR(left.y, right.y, 0.05f);
  // Collinear, evenly spaced keys: Catmull-Rom is the straight line.
  const Trajectory line = path({{0, {0, 0}}, {1, {1, 0}}, {2, {2, 0}}, {3, {3, 0}}}, Interpolation::CatmullRom);
  EXPECT_NEAR(trajectoryCenter(line, 1.5).x, 1.5f, 1e-5f);
}

TEST(Wind, FaithfulDiskIsHardEdgedSinusoid) {
  const WindPrimitive w = disk(10, {2, 0, 1}, 3);
  const double t = 0.4;
  const WindForce in = sampleWind(w, AnimationMode::Faithful, {0, 0}, {9.9f, 0}, 123.0f, t);
  EXPECT_FLOAT_EQ(in.force.x, 2.0f * static_cast<float>(std::sin(3 * t)));
  EXPECT_FLOAT_EQ(in.force.z, 1.0f * static_cast<float>(std::sin(3 * t)));
  EXPECT_FLOAT_EQ(in.rate.x, 2.0f * static_cast<float>(3 * std::cos(3 * t)));
  EXPECT_FLOAT_EQ(in.accel.x, -9.0f * in.force.x);
  const WindForce out = sampleWind(w, AnimationMode::Faithful, {0, 0}, {10.1f, 0}, 1.0f, t);
  EXPECT_EQ(out.force, glm::vec3(0.0f));
  // Zero at t = 0: the tree starts at rest.
  EXPECT_EQ(sampleWind(w, AnimationMode::Faithful, {0, 0}, {1, 1}, 1.0f, 0.0).force, glm::vec3(0.0f));
}

TEST(Wind, DefaultDiskHasSmoothEdgeAndDragScaling) {
  WindPrimitive w = disk(10, {1, 0, 0}, 2);
  w.edgeSoftness = 0.25f;
  const double t = 0.7;
  const float inner = sampleWind(w, AnimationMode::Default, {0, 0}, {0, 7.4f}, 1.0f, t).force.x;
  const float a2 = sampleWind(w, AnimationMode::Default, {0, 0}, {0, 7.4f}, 2.0f, t).force.x;
  EXPECT_FLOAT_EQ(a2, 2.0f * inner);
  EXPECT_EQ(sampleWind(w, AnimationMode::Default, {0, 0}, {0, 10.0f}, 1.0f, t).force, glm::vec3(0.0f));
  float previous = inner;
  for (float y = 7.5f; y <= 10.0f; y += 0.05f) {  // fades monotonically, no jump
    const float f = sampleWind(w, AnimationMode::Default, {0, 0}, {0, y}, 1.0f, t).force.x;
    EXPECT_LE(std::fabs(f), std::fabs(previous) + 1e-6f);
    EXPECT_LT(std::fabs(f - previous), 0.05f * std::fabs(inner) + 1e-6f);
    previous = f;
  }
}

TEST(Wind, DefaultGustHasMeanAndTravels) {
  WindPrimitive w = disk(1000, {1, 0, 0}, 2);
  w.mean = 0.5f;
  // The mean part survives averaging over a period.
  double sum = 0;
  const int n = 400;
  for (int k = 0; k < n; ++k) {
    sum += sampleWind(w, AnimationMode::Default, {0, 0}, {0, 0}, 1.0f, k * std::numbers::pi / n).force.x;
  }
  EXPECT_NEAR(sum / n, 0.5, 1e-3);
  // A point downwind sees the same gust later: f(p + c·τ·x̂, t + τ) = f(p, t).
  const float tau = 0.3f;
  const float a = sampleWind(w, AnimationMode::Default, {0, 0}, {1, 2}, 1.0f, 1.0).force.x;
  const float b = sampleWind(w, AnimationMode::Default, {0, 0}, {1 + kGustSpeed * tau, 2}, 1.0f, 1.0 + tau).force.x;
  EXPECT_NEAR(a, b, 1e-5f);
}

TEST(Wind, AnalyticDerivativesMatchFiniteDifferences) {
  for (AnimationMode mode : {AnimationMode::Faithful, AnimationMode::Default}) {
    WindPrimitive w = disk(50, {1.5f, -0.5f, 0.2f}, 2.5f);
    w.mean = 0.3f;
    w.turbulence = mode == AnimationMode::Default ? 0.4f : 0.0f;
    const glm::vec2 p(3, 4);
    const double h = 1e-3;
    for (double t : {0.3, 1.7, 5.2}) {
      const WindForce f0 = sampleWind(w, mode, {0, 0}, p, 1.0f, t - h);
      const WindForce f1 = sampleWind(w, mode, {0, 0}, p, 1.0f, t);
      const WindForce f2 = sampleWind(w, mode, {0, 0}, p, 1.0f, t + h);
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(f1.rate[k], (f2.force[k] - f0.force[k]) / (2 * h), 0.02 + 0.01 * std::fabs(f1.rate[k]));
        EXPECT_NEAR(f1.accel[k], (f2.rate[k] - f0.rate[k]) / (2 * h), 0.1 + 0.02 * std::fabs(f1.accel[k]));
      }
    }
  }
}

TEST(Wind, WhirlwindIsTangentialAndBlastRadial) {
  WindPrimitive whirl = disk(10, {2, 0, 0}, 1);
  whirl.kind = WindKind::Whirlwind;
  WindPrimitive blast = whirl;
  blast.kind = WindKind::Blast;
  const glm::vec2 c(5, 5), p(8, 7);
  const glm::vec3 rel(p.x - c.x, p.y - c.y, 0);
  const double t = 1.5;  // sin(ωt − κ·p) > 0 at p
  const glm::vec3 fw = sampleWind(whirl, AnimationMode::Default, c, p, 1.0f, t).force;
  const glm::vec3 fb = sampleWind(blast, AnimationMode::Default, c, p, 1.0f, t).force;
  EXPECT_NEAR(glm::dot(fw, rel), 0.0f, 1e-5f);
  EXPECT_GT(glm::cross(rel, fw).z, 0.0f);  // counter-clockwise
  EXPECT_NEAR(glm::length(glm::cross(fb, rel)), 0.0f, 1e-5f);
  EXPECT_GT(glm::dot(fb, rel), 0.0f);  // outwards
  EXPECT_EQ(sampleWind(whirl, AnimationMode::Default, c, c, 1.0f, t).force, glm::vec3(0.0f));
  EXPECT_EQ(sampleWind(blast, AnimationMode::Default, c, c, 1.0f, t).force, glm::vec3(0.0f));
}

TEST(Wind, FieldSumsPrimitivesAndGlobalWind) {
  const WindPrimitive prims[2] = {disk(10, {1, 0, 0}, 1), disk(10, {0, 2, 0}, 1)};
  GlobalWind global;
  const WindField field{prims, &global, AnimationMode::Faithful};
  glm::vec2 centers[2];
  windCenters(field, 0.0, centers);
  const uint32_t both[2] = {0, 1};
  const WindForce f = sampleWindField(field, centers, both, {1, 1}, 1.0f, 0.5);
  const float s = static_cast<float>(std::sin(0.5));
  EXPECT_FLOAT_EQ(f.force.x, s);
  EXPECT_FLOAT_EQ(f.force.y, 2 * s);
  global.enabled = true;
  const WindForce g = sampleWindField(field, centers, {}, {1, 1}, 1.0f, 0.5);
  EXPECT_NE(g.force, glm::vec3(0.0f));
  EXPECT_FLOAT_EQ(windCoverage(prims[0], {0, 0}, {0, 0}, 5), 1.0f);
  EXPECT_FLOAT_EQ(windCoverage(prims[0], {0, 0}, {15, 0}, 10), 0.25f);
  EXPECT_FLOAT_EQ(windCoverage(prims[0], {0, 0}, {30, 0}, 5), 0.0f);
}

}  // namespace seedwood::core
