#include "math/noise.h"

#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

namespace seedwood::core {

TEST(Noise, ZeroOnIntegerLattice) {
  for (int i = -5; i <= 5; ++i) {
    EXPECT_EQ(noise1(static_cast<float>(i)), 0.0f);
    EXPECT_EQ(noise2(static_cast<float>(i), static_cast<float>(2 * i)), 0.0f);
  }
}

TEST(Noise, StaysInUnitRangeAndIsNotConstant) {
  float lo = 1, hi = -1;
  for (int i = 0; i < 20000; ++i) {
    const float x = static_cast<float>(i) * 0.0137f - 100.0f;
    const float a = noise1(x), b = noise2(x, 0.37f * x + 3.0f);
    ASSERT_LE(std::fabs(a), 1.0f);
    ASSERT_LE(std::fabs(b), 1.0f);
    lo = std::min(lo, a);
    hi = std::max(hi, a);
  }
  EXPECT_LT(lo, -0.4f);
  EXPECT_GT(hi, 0.4f);
}

TEST(Noise, IsContinuous) {
  // Gradient noise has a bounded derivative: tiny steps give tiny changes.
  for (int i = 0; i < 5000; ++i) {
    const float x = static_cast<float>(i) * 0.01f;
    EXPECT_LT(std::fabs(noise1(x + 1e-3f) - noise1(x)), 0.02f);
    EXPECT_LT(std::fabs(noise2(x, 1.5f + 1e-3f) - noise2(x, 1.5f)), 0.02f);
  }
}

// Golden values: any change to the permutation, fade or gradients shows here.
TEST(Noise, GoldenValues) {
  const float xs[] = {0.25f, 1.5f, 7.75f, -3.3f, 123.456f};
  uint32_t bits = 0;
  for (float x : xs) {
    const float v = noise1(x) + 3.0f * noise2(x, x * 0.5f + 0.1f);
    uint32_t b;
    std::memcpy(&b, &v, 4);
    bits = bits * 16777619u ^ b;
  }
  EXPECT_EQ(bits, 595422973u) << "update the golden value only if the noise changed on purpose";
}

}  // namespace seedwood::core
