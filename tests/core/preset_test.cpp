// Every shipped species preset: loads, validates, stays under 1 KB as a binary seed, keeps the
// skeleton invariants, and generates exactly the golden skeleton (determinism across runs and builds).
#include <filesystem>
#include <fstream>
#include <sstream>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "io/species_binary.h"
#include "io/species_io.h"
#include "skeleton/generate_skeleton.h"
#include "species/validate_species.h"

namespace seedwood::core {
namespace {

std::map<std::string, SpeciesParams> loadPresets() {
  std::map<std::string, SpeciesParams> out;
  for (const auto& e : std::filesystem::directory_iterator(std::string(SEEDWOOD_PRESETS_DIR) + "/species")) {
    if (e.path().extension() != ".json") continue;
    auto sp = loadSpeciesFile(e.path().string());
    EXPECT_TRUE(sp.ok()) << formatErrors(sp.errors());
    if (sp) out[e.path().stem().string()] = sp.value();
  }
  return out;
}

// Golden hashSkeleton values for seed 1. Update only when generation changes on purpose, and say so
// in the commit message: every shipped tree changes shape with it.
const std::map<std::string, uint64_t> kGolden = {
    {"birch", 0x739053e9550a5e40ull},
    {"bush", 0x51d32b3b5f0c7c1cull},
    {"oak", 0x42a60bbefd6263d9ull},
    {"pine", 0xa3aee0bac6cf02f5ull},
    {"willow", 0xcb01203d30453904ull},
    {"winter", 0xc73a3c0b32052b7ull},
};

}  // namespace

TEST(Presets, AtLeastSixSpeciesShip) { EXPECT_GE(loadPresets().size(), 6u); }

TEST(Presets, ValidAndUnderOneKilobyteAsBinarySeeds) {
  for (const auto& [name, sp] : loadPresets()) {
    EXPECT_TRUE(validateSpecies(sp).empty()) << name;
    EXPECT_LE(encodeSpeciesBinary(sp).size(), 1024u) << name;
  }
}

TEST(Presets, GoldenSkeletonHashes) {
  for (const auto& [name, sp] : loadPresets()) {
    const uint64_t h = hashSkeleton(generateSkeleton(sp, 1));
    const auto it = kGolden.find(name);
    const uint64_t expected = it == kGolden.end() ? 0 : it->second;
    EXPECT_EQ(h, expected) << name << ": actual 0x" << std::hex << h;
  }
}

TEST(Presets, SkeletonInvariantsHoldForManySeeds) {
  for (const auto& [name, sp] : loadPresets()) {
    for (uint32_t seed = 1; seed <= 8; ++seed) {
      const Skeleton s = generateSkeleton(sp, seed);
      ASSERT_FALSE(s.branches.empty());
      EXPECT_LE(static_cast<double>(s.branches.size()), estimateMaxCounts(sp).branches) << name;
      EXPECT_LE(static_cast<double>(s.leaves.size()), estimateMaxCounts(sp).leaves) << name;
      for (size_t i = 1; i < s.branches.size(); ++i) {
        const Branch& b = s.branches[i];
        const Branch& m = s.branches[b.parent];
        const float dm = m.baseDiameter + (m.tipDiameter - m.baseDiameter) * (b.offset / m.length);
        ASSERT_LT(b.parent, i) << name;
        ASSERT_LE(b.offset, m.length * (1 + 1e-6f)) << name;
        ASSERT_LE(b.baseDiameter, dm * (1 + 1e-6f)) << name;
        ASSERT_LE(b.phi0, maxBranchAngle(b.baseDiameter / dm) + 1e-4f) << name;  // dm rounds differently here
      }
    }
  }
}

TEST(Presets, SeedFormatDocListsTheTrueSizes) {
  std::ifstream f(std::string(SEEDWOOD_SOURCE_DIR) + "/docs/seed-format.md");
  std::stringstream text;
  text << f.rdbuf();
  const std::string doc = text.str();
  for (const auto& [name, sp] : loadPresets()) {
    const std::string path = std::string(SEEDWOOD_PRESETS_DIR) + "/species/" + name + ".json";
    const std::string row = "| " + name + " | " + std::to_string(std::filesystem::file_size(path)) + " | " +
                            std::to_string(encodeSpeciesBinary(sp).size()) + " |";
    EXPECT_NE(doc.find(row), std::string::npos) << "docs/seed-format.md should have the row: " << row;
  }
}

}  // namespace seedwood::core
