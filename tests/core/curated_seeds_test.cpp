// The species' curated seed list (SpeciesParams::curatedSeeds, core/species/param_table.h): saved in the
// JSON file and the binary seed, absent from older files (which load with an empty list and keep their
// exact bytes), validated with the file, pointer and allowed range, and without effect on any tree.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/format_docs.h"
#include "io/read_text_file.h"
#include "io/species_binary.h"
#include "io/species_io.h"
#include "skeleton/generate_skeleton.h"
#include "species/param_table.h"
#include "species/validate_species.h"

namespace seedwood::core {
namespace {

const std::string kOak = std::string(SEEDWOOD_PRESETS_DIR) + "/species/oak.json";

template <class T>
std::string errorsOf(const Expected<T>& r) {
  return formatErrors(r.errors());
}

/// The oak's text with `"curatedSeeds": <json>` inserted as its first field.
std::string oakWith(const std::string& json) {
  std::string text = readTextFile(kOak, kMaxSpeciesFileBytes).value();
  text.insert(text.find('{') + 1, "\n  \"curatedSeeds\": " + json + ",");
  return text;
}

TEST(CuratedSeeds, AFileWithoutThemLoadsEmptyAndKeepsItsBytesInJsonAndBinary) {
  const std::string text = readTextFile(kOak, kMaxSpeciesFileBytes).value();
  const Expected<SpeciesParams> oak = parseSpecies(text, "oak.json");
  ASSERT_TRUE(oak) << errorsOf(oak);
  EXPECT_TRUE(oak.value().curatedSeeds.empty());
  EXPECT_EQ(writeSpecies(oak.value()), text) << "an empty list is not written";
  EXPECT_EQ(writeSpecies(oak.value()).find("curatedSeeds"), std::string::npos);
}

TEST(CuratedSeeds, RoundTripThroughJsonAndBinaryAndChangeNoTree) {
  SpeciesParams oak = loadSpeciesFile(kOak).value();
  const std::vector<uint8_t> before = encodeSpeciesBinary(oak);
  const uint64_t hash = hashSkeleton(generateSkeleton(oak, 7));
  oak.curatedSeeds = {7, 0, 4294967295u, 123456};
  const std::string text = writeSpecies(oak);
  EXPECT_NE(text.find("\"curatedSeeds\": [\n    7,"), std::string::npos) << text;
  const Expected<SpeciesParams> back = parseSpecies(text, "oak.json");
  ASSERT_TRUE(back) << errorsOf(back);
  EXPECT_EQ(back.value(), oak);
  EXPECT_EQ(writeSpecies(back.value()), text);

  const std::vector<uint8_t> bytes = encodeSpeciesBinary(oak);
  // One count byte, then varints: 7 and 0 take 1 byte, 4294967295 takes 5 and 123456 takes 3.
  EXPECT_EQ(bytes.size(), before.size() + 1 + 1 + 1 + 5 + 3);
  const Expected<SpeciesParams> decoded = decodeSpeciesBinary(bytes, "oak.bin");
  ASSERT_TRUE(decoded) << errorsOf(decoded);
  EXPECT_EQ(decoded.value(), oak);
  EXPECT_EQ(hashSkeleton(generateSkeleton(oak, 7)), hash) << "a curated list changes no tree";

  const Expected<SpeciesParams> old = decodeSpeciesBinary(before, "old.bin");
  ASSERT_TRUE(old) << errorsOf(old);
  EXPECT_TRUE(old.value().curatedSeeds.empty());
}

TEST(CuratedSeeds, AFullListStaysFarUnderOneKilobyte) {
  SpeciesParams oak = loadSpeciesFile(kOak).value();
  for (uint32_t i = 0; i < kMaxCuratedSeeds; ++i) oak.curatedSeeds.push_back(4000000000u + i);
  EXPECT_TRUE(validateSpecies(oak).empty());
  EXPECT_EQ(encodeSpeciesBinary(oak).size(), encodeSpeciesBinary(loadSpeciesFile(kOak).value()).size() + 1 + 16 * 5);
  EXPECT_LE(encodeSpeciesBinary(oak).size(), kMaxSpeciesBinaryBytes);
}

TEST(CuratedSeeds, BadListsGiveTheFilePointerAndAllowedRange) {
  EXPECT_EQ(errorsOf(parseSpecies(oakWith("[1, -2]"), "oak.json")),
            "oak.json: /curatedSeeds/1: must be an integer in [0, 4294967295], got -2\n");
  EXPECT_EQ(errorsOf(parseSpecies(oakWith("[4294967296]"), "oak.json")),
            "oak.json: /curatedSeeds/0: must be an integer in [0, 4294967295], got 4294967296\n");
  EXPECT_EQ(errorsOf(parseSpecies(oakWith("[1.5]"), "oak.json")),
            "oak.json: /curatedSeeds/0: must be an integer in [0, 4294967295], got 1.5\n");
  EXPECT_EQ(errorsOf(parseSpecies(oakWith("[\"7\"]"), "oak.json")), "oak.json: /curatedSeeds/0: expected an integer, got string\n");
  EXPECT_EQ(errorsOf(parseSpecies(oakWith("7"), "oak.json")).substr(0, 31), "oak.json: /curatedSeeds: expect");
  EXPECT_EQ(errorsOf(parseSpecies(oakWith("[3, 9, 3]"), "oak.json")),
            "oak.json: /curatedSeeds/2: duplicate seed 3 (also at /curatedSeeds/0)\n");
  std::string many = "[0";
  for (int i = 1; i < 17; ++i) many += ", " + std::to_string(i);
  EXPECT_EQ(errorsOf(parseSpecies(oakWith(many + "]"), "oak.json")),
            "oak.json: /curatedSeeds: must have at most 16 seeds, got 17\n");

  SpeciesParams s;
  for (uint32_t i = 0; i < 17; ++i) s.curatedSeeds.push_back(i);
  EXPECT_EQ(errorsOf(decodeSpeciesBinary(encodeSpeciesBinary(s), "b")),
            "b: /curatedSeeds: byte " + std::to_string(encodeSpeciesBinary(SpeciesParams{}).size() - 4) +
                ": count 17 is more than the 16 allowed\n");
  s.curatedSeeds = {5, 5};
  EXPECT_EQ(errorsOf(decodeSpeciesBinary(encodeSpeciesBinary(s), "b")), "b: /curatedSeeds/1: duplicate seed 5 (also at /curatedSeeds/0)\n");
}

TEST(CuratedSeeds, AreInTheGeneratedFormatReference) {
  const std::string md = seedFormatMarkdown();
  EXPECT_NE(md.find("`curatedSeeds`"), std::string::npos);
  EXPECT_NE(md.find("0 to 16 whole numbers in [0, 4294967295], no duplicates"), std::string::npos);
}

}  // namespace
}  // namespace seedwood::core
