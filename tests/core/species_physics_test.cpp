// The species' physical response (SpeciesParams::physics, core/species/param_table.h group "physics";
// docs/animation.md, "Per-species response"): saved in the JSON file and the binary seed only when a field is
// not its default (older files load with the defaults and keep their bytes), validated with file, pointer and
// range (the binary section's malformations: tests/core/species_binary_test.cpp), and used by the runtime: each tree of a Forest animates with its own species' stiffness, mass,
// damping, grab strength, settle and blend times.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "animation/animate_tree.h"
#include "animation/species_response.h"
#include "forest/forest.h"
#include "io/format_docs.h"
#include "io/read_text_file.h"
#include "io/species_binary.h"
#include "io/species_io.h"
#include "species/param_table.h"
#include "species/validate_species.h"
#include "test_species.h"

namespace seedwood::core {
namespace {

const std::string kOak = std::string(SEEDWOOD_PRESETS_DIR) + "/species/oak.json";

SpeciesParams oak() { return parseSpecies(readTextFile(kOak, kMaxSpeciesFileBytes).value(), "oak.json").value(); }

/// Every physics field of `s`, by key.
std::vector<std::pair<std::string, float*>> physicsFields(SpeciesParams& s) {
  std::vector<std::pair<std::string, float*>> out;
  visitSpeciesFields(s, [&](auto& field, const FieldInfo& info) {
    if constexpr (std::is_same_v<std::remove_cvref_t<decltype(field)>, float>) {
      if (info.group == kPhysicsGroup) out.emplace_back(std::string(info.key), &field);
    }
  });
  return out;
}

TEST(SpeciesPhysics, DefaultsAnimateAsTheModelAndWriteNothing) {
  EXPECT_EQ(speciesAnimationParams(AnimationParams{}, SpeciesPhysics{}), AnimationParams{});
  const std::string text = readTextFile(kOak, kMaxSpeciesFileBytes).value();
  const SpeciesParams s = oak();
  EXPECT_EQ(s.physics, SpeciesPhysics{});
  EXPECT_EQ(writeSpecies(s), text);
  EXPECT_EQ(writeSpecies(s).find("\"physics\""), std::string::npos);
  const Expected<SpeciesParams> back = decodeSpeciesBinary(encodeSpeciesBinary(s), "oak.bin");
  ASSERT_TRUE(back) << formatErrors(back.errors());
  EXPECT_EQ(back.value(), s);
  SpeciesParams probe;
  EXPECT_EQ(physicsFields(probe).size(), 6u);
}

TEST(SpeciesPhysics, EachFieldRoundTripsThroughJsonAndBinaryAlone) {
  const SpeciesParams base = oak();
  const size_t baseBytes = encodeSpeciesBinary(base).size();
  // One short decimal each, not the default, within the field's range.
  const std::vector<std::pair<std::string, float>> values = {{"stiffnessScale", 2.0f}, {"massScale", 0.5f},
                                                             {"dampingTime", 0.2f},   {"grabStrength", 3.0f},
                                                             {"settleTime", 1.0f},    {"blendTime", 0.75f}};
  for (const auto& [key, value] : values) {
    SpeciesParams s = base;
    for (auto& [k, field] : physicsFields(s)) {
      if (k == key) *field = value;
    }
    ASSERT_NE(s.physics, SpeciesPhysics{}) << key;
    ASSERT_TRUE(validateSpecies(s).empty()) << key;
    const std::string json = writeSpecies(s);
    EXPECT_NE(json.find("\"" + key + "\""), std::string::npos) << key;
    const Expected<SpeciesParams> fromJson = parseSpecies(json, "s.json");
    ASSERT_TRUE(fromJson) << formatErrors(fromJson.errors());
    EXPECT_EQ(fromJson.value(), s) << key;
    const std::vector<uint8_t> bin = encodeSpeciesBinary(s);
    // The tag, the mask and one short decimal: a few bytes against the 1 KB promise.
    EXPECT_LE(bin.size(), baseBytes + 4) << key;
    const Expected<SpeciesParams> fromBin = decodeSpeciesBinary(bin, "s.bin");
    ASSERT_TRUE(fromBin) << formatErrors(fromBin.errors());
    EXPECT_EQ(fromBin.value(), s) << key;
  }
  // All six, with curated seeds after them.
  SpeciesParams all = base;
  all.physics = SpeciesPhysics{2.5f, 0.5f, 0.2f, 3, 1, 0.75f};
  all.curatedSeeds = {7, 48213};
  const Expected<SpeciesParams> fromBin = decodeSpeciesBinary(encodeSpeciesBinary(all), "all.bin");
  ASSERT_TRUE(fromBin) << formatErrors(fromBin.errors());
  EXPECT_EQ(fromBin.value(), all);
  const Expected<SpeciesParams> fromJson = parseSpecies(writeSpecies(all), "all.json");
  ASSERT_TRUE(fromJson) << formatErrors(fromJson.errors());
  EXPECT_EQ(fromJson.value(), all);
}

TEST(SpeciesPhysics, APartialPhysicsObjectKeepsTheOtherDefaults) {
  std::string text = readTextFile(kOak, kMaxSpeciesFileBytes).value();
  text.insert(text.find('{') + 1, "\n  \"physics\": {\"settleTime\": 0.5},");
  const Expected<SpeciesParams> s = parseSpecies(text, "oak.json");
  ASSERT_TRUE(s) << formatErrors(s.errors());
  SpeciesPhysics want;
  want.settleTime = 0.5f;
  EXPECT_EQ(s.value().physics, want);
}

TEST(SpeciesPhysics, BadValuesAreRefusedWithFilePointerAndRange) {
  std::string text = readTextFile(kOak, kMaxSpeciesFileBytes).value();
  text.insert(text.find('{') + 1, "\n  \"physics\": {\"settleTime\": 31, \"stiffnessScale\": 0},");
  const Expected<SpeciesParams> s = parseSpecies(text, "oak.json");
  ASSERT_FALSE(s);
  const std::string errors = formatErrors(s.errors());
  EXPECT_NE(errors.find("oak.json: /physics/settleTime: must be in [0, 30], got 31"), std::string::npos) << errors;
  EXPECT_NE(errors.find("oak.json: /physics/stiffnessScale: must be in [0.05, 20], got 0"), std::string::npos) << errors;
  std::string unknown = readTextFile(kOak, kMaxSpeciesFileBytes).value();
  unknown.insert(unknown.find('{') + 1, "\n  \"physics\": {\"springiness\": 2},");
  const Expected<SpeciesParams> u = parseSpecies(unknown, "oak.json");
  ASSERT_TRUE(u);
  ASSERT_EQ(u.warnings.size(), 1u);
  EXPECT_EQ(u.warnings[0].pointer, "/physics/springiness");
}

constexpr TreeId kTree{0};
constexpr double kDt = 1.0 / 60.0;

/// Pulls the first limb of the tree for 1 s, releases it, and returns how long after the release the tree
/// was procedural again (no grab phase, no records), or -1 after 20 s.
double handBack(const SpeciesPhysics& physics) {
  Forest f(test::modelTreeForest(AnimationMode::Faithful, std::nullopt, physics));
  const BranchIndex limb = f.skeleton(kTree).branches[0].firstChild;
  double released = -1;
  for (long k = 0; k < 60 * 30; ++k) {
    const double t = static_cast<double>(k) * kDt;
    if (k == 60) {
      EXPECT_TRUE(f.pull(kTree, limb, {0, 0, -20}));
    }
    if (k == 120) {
      f.release();
      released = f.animation(kTree).releaseTime;  // the time of the last update, when the release counts from
    }
    f.update(t, k == 0 ? 0.0 : kDt, unculledView(f.desc().camera));
    if (released >= 0 && t > released && f.animation(kTree).grab == GrabPhase::None && f.physicalStore().size() == 0) {
      return t - released;
    }
  }
  return -1;
}

// The paper's faithful mode settles for the settle time exactly, then blends for the blend time (§6.4-6.5):
// a species with a shorter settle time hands back sooner by the difference, one with a shorter blend too.
TEST(SpeciesPhysics, AShorterSettleOrBlendTimeHandsBackSoonerByTheDifference) {
  const SpeciesPhysics slow;  // 3 s + 1.5 s
  SpeciesPhysics quickSettle;
  quickSettle.settleTime = 0.5f;
  SpeciesPhysics quickBoth = quickSettle;
  quickBoth.blendTime = 0.4f;
  const double a = handBack(slow), b = handBack(quickSettle), c = handBack(quickBoth);
  std::printf("hand-back after release: settle 3 s blend 1.5 s: %.3f s; settle 0.5 s: %.3f s; and blend 0.4 s: %.3f s\n", a,
              b, c);
  ASSERT_GT(a, 0);
  ASSERT_GT(b, 0);
  ASSERT_GT(c, 0);
  EXPECT_NEAR(a, 3.0 + 1.5, 2 * kDt);
  EXPECT_NEAR(a - b, 2.5, 2 * kDt);
  EXPECT_NEAR(b - c, 1.1, 2 * kDt);
}

/// Largest |q − q_rest| of the tree's joints over `seconds` of the forest's animation.
float largestDeviation(Forest& f, double seconds) {
  const Skeleton& s = f.skeleton(kTree);
  float m = 0;
  for (long k = 0; k * kDt <= seconds; ++k) {
    f.update(static_cast<double>(k) * kDt, k == 0 ? 0.0 : kDt, unculledView(f.desc().camera));
    const Pose& p = f.pose(kTree);
    for (size_t i = 0; i < s.branches.size(); ++i) {
      m = std::max(m, std::fabs(p.theta[i] - restTheta(s.branches[i])));
      m = std::max(m, std::fabs(p.phi[i] - s.branches[i].phi0));
    }
  }
  return m;
}

// The procedural response of faithful mode is linear in l/m (eq. 1-2): twice the mass, half the swing.
TEST(SpeciesPhysics, TwiceTheMassHalvesTheProceduralSwing) {
  SpeciesPhysics heavy;
  heavy.massScale = 2;
  const glm::vec3 wind(0.05f, 0.02f, 0);
  Forest light(test::modelTreeForest(AnimationMode::Faithful, wind));
  Forest twice(test::modelTreeForest(AnimationMode::Faithful, wind, heavy));
  const float a = largestDeviation(light, 4), b = largestDeviation(twice, 4);
  std::printf("largest procedural deviation: mass x1 %.5f rad, mass x2 %.5f rad (ratio %.4f)\n", a, b, b / a);
  ASSERT_GT(a, 1e-4f);
  EXPECT_NEAR(b / a, 0.5f, 1e-3f);
}

// A physical tree held by a small constant pull comes to rest where the springs balance it: twice the
// stiffness, about half the deflection (the joints' geometry is only nearly linear at these angles).
TEST(SpeciesPhysics, TwiceTheStiffnessAboutHalvesAHeldDeflection) {
  auto deflection = [](float stiffnessScale) {
    SpeciesPhysics p;
    p.stiffnessScale = stiffnessScale;
    Forest f(test::modelTreeForest(AnimationMode::Default, std::nullopt, p));
    const BranchIndex limb = f.skeleton(kTree).branches[0].firstChild;
    f.update(0, 0, unculledView(f.desc().camera));
    EXPECT_TRUE(f.pull(kTree, limb, {0, 0, -2}));
    for (long k = 1; k * kDt <= 8; ++k) f.update(static_cast<double>(k) * kDt, kDt, unculledView(f.desc().camera));
    const Branch& b = f.skeleton(kTree).branches[limb];
    const Pose& pose = f.pose(kTree);
    return std::hypot(pose.theta[limb] - restTheta(b), pose.phi[limb] - b.phi0);
  };
  const float one = deflection(1), two = deflection(2);
  std::printf("held deflection of the limb: stiffness x1 %.5f rad, x2 %.5f rad (ratio %.4f)\n", one, two, two / one);
  ASSERT_GT(one, 1e-3f);
  EXPECT_NEAR(two / one, 0.5f, 0.03f);
}

}  // namespace
}  // namespace seedwood::core
