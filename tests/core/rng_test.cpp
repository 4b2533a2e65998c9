#include "math/rng.h"

#include <gtest/gtest.h>

namespace seedwood::core {

// Reference SplitMix64 sequence for seed 1234567 (Vigna's splitmix64.c, computed independently).
TEST(Rng, MatchesReferenceSplitMix64Sequence) {
  Rng rng(1234567);
  const uint64_t expected[] = {6457827717110365317ull, 3203168211198807973ull, 9817491932198370423ull,
                               4593380528125082431ull, 16408922859458223821ull};
  for (uint64_t e : expected) EXPECT_EQ(rng.next(), e);
}

TEST(Rng, DiscardSkipsExactlyThatManyValues) {
  for (const uint64_t n : {0ull, 1ull, 6ull, 2399ull}) {
    Rng drawn(42), skipped(42);
    for (uint64_t k = 0; k < n; ++k) (void)drawn.next();
    skipped.discard(n);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(drawn.next(), skipped.next()) << n;
  }
}

TEST(Rng, UniformStaysInHalfOpenUnitInterval) {
  Rng rng(7);
  double sum = 0;
  for (int i = 0; i < 100000; ++i) {
    const float u = rng.uniform();
    ASSERT_GE(u, 0.0f);
    ASSERT_LT(u, 1.0f);
    sum += u;
  }
  EXPECT_NEAR(sum / 100000.0, 0.5, 0.01);
}

TEST(Rng, BelowCoversRangeUniformly) {
  Rng rng(99);
  int counts[6] = {};
  for (int i = 0; i < 60000; ++i) {
    const uint32_t v = rng.below(6);
    ASSERT_LT(v, 6u);
    ++counts[v];
  }
  for (int c : counts) EXPECT_NEAR(c, 10000, 500);
}

TEST(Rng, DerivedStreamsAreIndependentOfSiblingCount) {
  // Child n's stream depends only on (parent, n): adding child n+1 cannot change it.
  EXPECT_EQ(deriveSeed(42, 3), deriveSeed(42, 3));
  EXPECT_NE(deriveSeed(42, 3), deriveSeed(42, 4));
  EXPECT_NE(deriveSeed(42, 3), deriveSeed(43, 3));
}

}  // namespace seedwood::core
