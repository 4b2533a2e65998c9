// Tests of core/io: species and forest files (round trips, defaults, warnings, every error with its
// exact text), the binary seed, atomic saves, and every preset.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "temp_dir.h"
#include "io/forest_io.h"
#include "io/species_binary.h"
#include "io/species_io.h"
#include "species/validate_species.h"

namespace seedwood::core {
namespace {

namespace fs = std::filesystem;

using test::TempDir;

void writeFile(const std::string& path, const std::string& text) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

using test::readAll;

/// A species touching every field with non-default, non-integral values.
SpeciesParams handmadeSpecies() {
  SpeciesParams s;
  s.name = "Weeping test \"willow\"";
  s.trunkLength = 7.25f;
  s.trunkDiameter = 0.33f;
  s.taper = 0.45f;
  s.trunkCurvature = 2.5f;
  s.levels = 2;
  s.level[0] = {5, 1.5f, 0.3f, 0.97f, 0.61f, 0.2f, 0.55f, 62.5f, 12, 137.5f, 7.5f, -12.5f, true};
  s.level[1] = {7, 2, 0.1f, 1, 0.43f, 0.35f, 0.4f, 40, 9, 90, 20, -30, false};
  s.noiseAmplitude = 0.2f;
  s.noiseFrequency = 1.7f;
  s.wobble = 0.05f;
  s.leavesPerBranch = 8;
  s.leafSize = 0.061f;
  s.leafAspect = 0.4f;
  s.leafShape = 0.7f;
  s.leafDroop = 35;
  s.leafColor = {0.1f, 0.52f, 0.07f};
  s.leafColorVar = 0.12f;
  s.barkColor = {0.31f, 0.24f, 0.18f};
  return s;
}

/// Every error of `r`, one "FILE: /pointer: message" per line.
template <class T>
std::string errorsOf(const Expected<T>& r) {
  return formatErrors(r.errors());
}

/// `{"format": …, "version": 1, <body>}` for a species.
std::string speciesText(const std::string& body) {
  return R"({"format": "seedwood.species", "version": 1)" + (body.empty() ? "" : ", " + body) + "}";
}

/// `{"format": …, "version": 1, "species": [oak, embedded], <body>}` for a forest.
std::string forestText(const std::string& body) {
  return R"({"format": "seedwood.forest", "version": 1, "species": [{"id": "oak", "params": {}}])" +
         (body.empty() ? "" : ", " + body) + "}";
}

// ---------------------------------------------------------------------------------------------
// Species JSON

TEST(SpeciesIo, WriteThenParseGivesTheSameSpeciesAndTheSameBytes) {
  const SpeciesParams s = handmadeSpecies();
  const std::string text = writeSpecies(s);
  const Expected<SpeciesParams> r = parseSpecies(text, "handmade.json");
  ASSERT_TRUE(r) << errorsOf(r);
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_EQ(r.value(), s);
  EXPECT_EQ(writeSpecies(r.value()), text);
}

TEST(SpeciesIo, FloatsAreWrittenAsTheirShortestDecimal) {
  const std::string text = writeSpecies(handmadeSpecies());
  EXPECT_NE(text.find("\"diameter\": 0.33,"), std::string::npos) << text;
  EXPECT_NE(text.find("\"size\": 0.061,"), std::string::npos) << text;
  EXPECT_NE(text.find("\"children\": 5,"), std::string::npos) << text;  // integral floats print as integers
  EXPECT_NE(text.find("\"leader\": true"), std::string::npos) << text;
}

TEST(SpeciesIo, TextIsCanonicalTableOrderTwoSpaceIndentTrailingNewline) {
  SpeciesParams s;
  s.levels = 1;
  const std::string text = writeSpecies(s);
  const std::string head =
      "{\n"
      "  \"format\": \"seedwood.species\",\n"
      "  \"version\": 1,\n"
      "  \"name\": \"tree\",\n"
      "  \"trunk\": {\n"
      "    \"length\": 6,\n"
      "    \"diameter\": 0.35,\n"
      "    \"taper\": 0.6,\n"
      "    \"curvature\": 0\n"
      "  },\n"
      "  \"levels\": [\n"
      "    {\n"
      "      \"children\": 4,\n"
      "      \"childrenVariation\": 1,\n"
      "      \"insertMin\": 0.45,\n";
  EXPECT_EQ(text.substr(0, head.size()), head);
  const std::string tail =
      "  \"bark\": {\n"
      "    \"color\": [\n"
      "      0.36,\n"
      "      0.27,\n"
      "      0.2\n"
      "    ]\n"
      "  }\n"
      "}\n";
  ASSERT_GE(text.size(), tail.size());
  EXPECT_EQ(text.substr(text.size() - tail.size()), tail);
  const std::size_t noise = text.find("\"noise\""), levels = text.find("\"levels\""), leaves = text.find("\"leaves\"");
  EXPECT_LT(levels, noise);
  EXPECT_LT(noise, leaves);
}

TEST(SpeciesIo, MissingFieldsTakeTheirDefaults) {
  const Expected<SpeciesParams> empty = parseSpecies(speciesText(""), "empty.json");
  ASSERT_TRUE(empty) << errorsOf(empty);
  EXPECT_EQ(empty.value(), SpeciesParams{});

  const Expected<SpeciesParams> partial =
      parseSpecies(speciesText(R"("trunk": {"length": 8}, "levels": [{"angle": 30}])"), "partial.json");
  ASSERT_TRUE(partial) << errorsOf(partial);
  SpeciesParams expected;
  expected.trunkLength = 8;
  expected.levels = 1;
  expected.level[0].angle = 30;
  EXPECT_EQ(partial.value(), expected);
}

TEST(SpeciesIo, UnknownFieldsAreIgnoredWithAWarningAtTheirPointer) {
  const Expected<SpeciesParams> r = parseSpecies(
      speciesText(R"("colour": 1, "trunk": {"lenght": 8}, "levels": [{}, {"kids": 3}], "bark": {"a/b": 0})"), "w.json");
  ASSERT_TRUE(r) << errorsOf(r);
  EXPECT_EQ(formatErrors(r.warnings),
            "w.json: /colour: unknown field, ignored\n"
            "w.json: /trunk/lenght: unknown field, ignored\n"
            "w.json: /levels/1/kids: unknown field, ignored\n"
            "w.json: /bark/a~1b: unknown field, ignored\n");
  EXPECT_EQ(r.value().levels, 2);
}

/// One malformed input and the exact errors it must give.
struct BadInput {
  const char* what;
  std::string text;
  std::string errors;
};

TEST(SpeciesIo, BadInputsGiveExactErrors) {
  const std::string deep4 = R"({"children": 60}, {"children": 60}, {"children": 60}, {"children": 60})";
  const std::vector<BadInput> cases = {
      {"not JSON", "hello", "s.json: invalid JSON at line 1, column 1 (byte 1): syntax error while parsing value - invalid literal\n"},
      {"empty", "", "s.json: invalid JSON at line 1, column 1 (byte 1): syntax error while parsing value - unexpected end of input; expected '[', '{', or a literal\n"},
      {"truncated", "{\"format\": \"seedwood.species\",\n  \"version\": 1, \"trunk\": {\"length\": 8",
       "s.json: invalid JSON at line 2, column 38 (byte 69): syntax error while parsing object - unexpected end of input; expected '}'\n"},
      {"not an object", "[1, 2]", "s.json: expected an object, got array\n"},
      {"missing format", R"({"version": 1})", "s.json: /format: missing, expected \"seedwood.species\"\n"},
      {"wrong format", R"({"format": "seedwood.forest", "version": 1})",
       "s.json: /format: expected \"seedwood.species\", got \"seedwood.forest\"\n"},
      {"format not a string", R"({"format": 3, "version": 1})", "s.json: /format: expected \"seedwood.species\", got number\n"},
      {"missing version", R"({"format": "seedwood.species"})", "s.json: /version: missing, expected 1\n"},
      {"newer version", R"({"format": "seedwood.species", "version": 2})",
       "s.json: /version: unsupported version 2 (this build reads version 1)\n"},
      {"version not an integer", R"({"format": "seedwood.species", "version": "1"})",
       "s.json: /version: expected the integer 1, got string\n"},
      {"number as string", speciesText(R"("trunk": {"length": "tall"})"), "s.json: /trunk/length: expected a number, got string\n"},
      {"group not an object", speciesText(R"("trunk": 5)"), "s.json: /trunk: expected an object, got number\n"},
      {"bool as number", speciesText(R"("levels": [{"leader": 1}])"), "s.json: /levels/0/leader: expected true or false, got number\n"},
      {"name as number", speciesText(R"("name": 7)"), "s.json: /name: expected a string, got number\n"},
      {"colour too short", speciesText(R"("bark": {"color": [0.1, 0.2]})"),
       "s.json: /bark/color: expected an array of 3 numbers, got 2 elements\n"},
      {"colour channel not a number", speciesText(R"("bark": {"color": [0.1, null, 0.2]})"),
       "s.json: /bark/color/1: expected a number, got null\n"},
      {"out of range", speciesText(R"("levels": [{}, {"children": 80}])"), "s.json: /levels/1/children: must be in [0, 64], got 80\n"},
      {"colour out of range", speciesText(R"("leaves": {"color": [0.1, 1.5, 0.2]})"),
       "s.json: /leaves/color/1: must be in [0, 1], got 1.5\n"},
      {"overflowing number", speciesText(R"("trunk": {"length": 1e999})"),
       "s.json: invalid JSON at line 1, column 70 (byte 70): number overflow parsing '1e999'\n"},
      {"number beyond float", speciesText(R"("trunk": {"length": 1e300})"),
       "s.json: /trunk/length: number does not fit a 32-bit float, got 1e+300\n"},
      {"huge number", speciesText(R"("trunk": {"length": 100000000000000000000000000})"),
       "s.json: /trunk/length: must be in [0.1, 60], got 1e+26\n"},
      {"insert order", speciesText(R"("levels": [{"insertMin": 0.9, "insertMax": 0.2}])"),
       "s.json: /levels/0/insertMax: must be at least insertMin (0.9), got 0.2\n"},
      {"levels not an array", speciesText(R"("levels": {})"), "s.json: /levels: expected an array, got object\n"},
      {"too many levels", speciesText(R"("levels": [{}, {}, {}, {}, {}])"), "s.json: /levels: must have 0 to 4 entries, got 5\n"},
      {"level not an object", speciesText(R"("levels": [3])"), "s.json: /levels/0: expected an object, got number\n"},
      {"exploding branch count", speciesText(R"("levels": [)" + deep4 + "]"),
       "s.json: /levels: this species would make up to 2.4e7 branches (limit 100000): lower /levels/0/children (60), "
       "/levels/1/children (60), /levels/2/children (60), /levels/3/children (60) or the number of levels (4)\n"},
      {"several errors", speciesText(R"("name": 1, "trunk": {"taper": "x"}, "levels": [{"angle": []}])"),
       "s.json: /name: expected a string, got number\n"
       "s.json: /trunk/taper: expected a number, got string\n"
       "s.json: /levels/0/angle: expected a number, got array\n"},
  };
  for (const BadInput& c : cases) {
    const Expected<SpeciesParams> r = parseSpecies(c.text, "s.json");
    EXPECT_FALSE(r) << c.what;
    EXPECT_EQ(errorsOf(r), c.errors) << c.what;
  }
}

TEST(SpeciesIo, FailedLoadLeavesThePreviousValueUntouched) {
  SpeciesParams current = handmadeSpecies();
  const SpeciesParams before = current;
  for (const std::string& bad : {speciesText(R"("trunk": {"length": 8, "taper": 9})"), std::string("{\"format\"")}) {
    Expected<SpeciesParams> r = parseSpecies(bad, "bad.json");
    if (r) current = std::move(r).value();  // how a caller applies a load
    EXPECT_FALSE(r);
    EXPECT_EQ(current, before);
  }
}

TEST(SpeciesIo, LoadSpeciesFileReadsAFileAndNamesItInErrors) {
  TempDir dir;
  const std::string good = dir.file("good.json"), bad = dir.file("bad.json");
  writeFile(good, writeSpecies(handmadeSpecies()));
  writeFile(bad, speciesText(R"("noise": {"amplitude": 2})"));
  const Expected<SpeciesParams> r = loadSpeciesFile(good);
  ASSERT_TRUE(r) << errorsOf(r);
  EXPECT_EQ(r.value(), handmadeSpecies());
  EXPECT_EQ(errorsOf(loadSpeciesFile(bad)), bad + ": /noise/amplitude: must be in [0, 1], got 2\n");
}

TEST(SpeciesIo, UnreadableFilesAreRefusedBeforeReading) {
  TempDir dir;
  const std::string missing = dir.file("missing.json"), big = dir.file("big.json");
  writeFile(big, std::string(kMaxSpeciesFileBytes + 1, ' '));
  EXPECT_EQ(errorsOf(loadSpeciesFile(missing)), missing + ": cannot open: No such file or directory\n");
  EXPECT_EQ(errorsOf(loadSpeciesFile(big)), big + ": file is 65537 bytes, more than the 65536 allowed\n");
  EXPECT_EQ(errorsOf(loadSpeciesFile(dir.str())), dir.str() + ": not a regular file\n");
}

TEST(SpeciesIo, DeeplyNestedJunkIsRefusedWhileParsing) {
  // Issue #11: 110,000 nested arrays in an object member overflowed the stack in nlohmann's
  // ordered-object copy. Refused at the 21st level (the 20th "["), before the DOM holds it.
  const std::string text = "{\"x\": " + std::string(30000, '[') + std::string(30000, ']') + "}";
  const Expected<SpeciesParams> r = parseSpecies(text, "deep.json");
  EXPECT_EQ(errorsOf(r), "deep.json: refused at line 1, column 26 (byte 26): nested deeper than 20 levels\n");
}

// ---------------------------------------------------------------------------------------------
// Binary seed: tests/core/species_binary_test.cpp

// ---------------------------------------------------------------------------------------------
// Forest JSON

/// A forest using both species forms, every wind kind and non-default values everywhere.
ForestDesc handmadeForest() {
  ForestDesc f;
  f.name = "Handmade grove";
  f.animationMode = AnimationMode::Faithful;
  f.camera.target = {1.5f, -2.25f, 3.1f};
  f.camera.yaw = 33.3f;
  f.camera.pitch = -12.5f;
  f.camera.distance = 41.7f;
  f.camera.fovY = 52;
  f.species.push_back({"oak", "../species/oak.json", handmadeSpecies()});
  SpeciesParams birch;
  birch.name = "Embedded birch";
  birch.levels = 1;
  birch.taper = 0.41f;
  f.species.push_back({"birch", "", birch});
  f.trees.push_back({0, 12, {{12.5f, -3.25f, 0}, 0, 1}});
  f.trees.push_back({1, 4294967295u, {{-0.1f, 99999.5f, 0.3f}, 271.3f, 1.2f}});
  f.trees.push_back({0, 0, {{0, 0, 0}, -45, 0.05f}});
  WindPrimitive disk;
  disk.name = "gust";
  disk.radius = 18.5f;
  disk.force = {2.2f, -0.7f, 0.1f};
  disk.pulsation = 2.6f;
  disk.phase = 0.33f;
  disk.edgeSoftness = 0.4f;
  disk.mean = 0.15f;
  disk.turbulence = 0.3f;
  disk.trajectory = {{{0, {-20, 0}}, {2.5f, {0.5f, 3.3f}}, {7.1f, {20, -1.75f}}}, Interpolation::CatmullRom, Wrap::Loop, 1.5f};
  f.winds.push_back(disk);
  WindPrimitive whirl;
  whirl.name = "whirl";
  whirl.kind = WindKind::Whirlwind;
  f.winds.push_back(whirl);
  WindPrimitive blast;
  blast.kind = WindKind::Blast;
  blast.radius = 1000;
  f.winds.push_back(blast);
  f.globalWind = {true, {0.3f, 0.45f, 0}, 0.61f, 1.9f, 0.05f};
  return f;
}

TEST(ForestIo, WriteThenLoadGivesTheSameForestAndTheSameBytes) {
  TempDir dir;
  const ForestDesc f = handmadeForest();
  writeFile(dir.file("species/oak.json"), writeSpecies(f.species[0].params));
  const std::string path = dir.file("forests/handmade.json");
  fs::create_directories(dir.file("forests"));
  const std::string text = writeForest(f);
  writeFile(path, text);

  const Expected<ForestDesc> r = loadForestFile(path);
  ASSERT_TRUE(r) << errorsOf(r);
  EXPECT_TRUE(r.warnings.empty()) << formatErrors(r.warnings);
  EXPECT_EQ(r.value(), f);
  EXPECT_EQ(writeForest(r.value()), text);
  EXPECT_NE(text.find("\"path\": \"../species/oak.json\""), std::string::npos);
  EXPECT_NE(text.find("\"params\": {"), std::string::npos);  // the embedded species stays embedded
  EXPECT_NE(text.find("\"seed\": 4294967295,"), std::string::npos);
}

TEST(ForestIo, MissingFieldsTakeTheirDefaults) {
  const Expected<ForestDesc> r = parseForest(forestText(R"("trees": [{"species": "oak"}], "winds": [{}])"), "f.json", "");
  ASSERT_TRUE(r) << errorsOf(r);
  ForestDesc expected;
  expected.species.push_back({"oak", "", SpeciesParams{}});
  expected.trees.push_back(TreeInstance{});
  expected.winds.push_back(WindPrimitive{});
  EXPECT_EQ(r.value(), expected);
}

TEST(ForestIo, UnknownFieldsAreIgnoredWithAWarningAtTheirPointer) {
  const Expected<ForestDesc> r = parseForest(
      forestText(R"("sky": 1, "trees": [{"species": "oak", "height": 3}], "winds": [{"trajectory": {"keys": [{"t": 0, "z": 1}]}}])"),
      "f.json", "");
  ASSERT_TRUE(r) << errorsOf(r);
  EXPECT_EQ(formatErrors(r.warnings),
            "f.json: /sky: unknown field, ignored\n"
            "f.json: /trees/0/height: unknown field, ignored\n"
            "f.json: /winds/0/trajectory/keys/0/z: unknown field, ignored\n");
}

TEST(ForestIo, BadInputsGiveExactErrors) {
  std::string manyTrees = R"("trees": [)";
  for (std::size_t i = 0; i <= kMaxTrees; ++i) manyTrees += i ? ",{}" : "{}";
  manyTrees += "]";
  std::string manyWinds = R"("winds": [)";
  for (std::size_t i = 0; i <= kMaxWinds; ++i) manyWinds += i ? ",{}" : "{}";
  manyWinds += "]";

  const std::vector<BadInput> cases = {
      {"not JSON", "{forest}", "f.json: invalid JSON at line 1, column 3 (byte 3): syntax error while parsing object key - invalid literal\n"},
      {"wrong format", R"({"format": "seedwood.species", "version": 1})",
       "f.json: /format: expected \"seedwood.forest\", got \"seedwood.species\"\n"},
      {"wrong version", R"({"format": "seedwood.forest", "version": 0})",
       "f.json: /version: unsupported version 0 (this build reads version 1)\n"},
      {"negative seed", forestText(R"("trees": [{"species": "oak", "seed": -1}])"),
       "f.json: /trees/0/seed: must be an integer in [0, 4294967295], got -1\n"},
      {"seed above 32 bits", forestText(R"("trees": [{"species": "oak", "seed": 4294967296}])"),
       "f.json: /trees/0/seed: must be an integer in [0, 4294967295], got 4294967296\n"},
      {"fractional seed", forestText(R"("trees": [{"species": "oak", "seed": 1.5}])"),
       "f.json: /trees/0/seed: must be an integer in [0, 4294967295], got 1.5\n"},
      {"huge seed", forestText(R"("trees": [{"species": "oak", "seed": 1e20}])"),
       "f.json: /trees/0/seed: must be an integer in [0, 4294967295], got 1e+20\n"},
      {"seed as string", forestText(R"("trees": [{"species": "oak", "seed": "12"}])"),
       "f.json: /trees/0/seed: expected an integer, got string\n"},
      {"unknown species id", forestText(R"("trees": [{"species": "oak"}, {"species": "elm"}])"),
       "f.json: /trees/1/species: unknown species id \"elm\"\n"},
      {"tree without species", forestText(R"("trees": [{"seed": 3}])"), "f.json: /trees/0/species: missing, expected a species id\n"},
      {"position far away", forestText(R"("trees": [{"species": "oak", "position": [0, 1e6, 0]}])"),
       "f.json: /trees/0/position/1: must be in [-100000, 100000], got 1000000\n"},
      {"position too short", forestText(R"("trees": [{"species": "oak", "position": [0, 1]}])"),
       "f.json: /trees/0/position: expected an array of 3 numbers, got 2 elements\n"},
      {"zero scale", forestText(R"("trees": [{"species": "oak", "scale": 0}])"),
       "f.json: /trees/0/scale: must be in [0.01, 100], got 0\n"},
      {"zero radius", forestText(R"("winds": [{"radius": 0}])"), "f.json: /winds/0/radius: must be in [0.1, 1000], got 0\n"},
      {"fast pulsation", forestText(R"("winds": [{"pulsation": 101}])"), "f.json: /winds/0/pulsation: must be in [0, 100], got 101\n"},
      {"unknown wind kind", forestText(R"("winds": [{"kind": "tornado"}])"),
       "f.json: /winds/0/kind: expected one of \"disk\", \"whirlwind\", \"blast\", got \"tornado\"\n"},
      {"unsorted keys", forestText(R"("winds": [{"trajectory": {"keys": [{"t": 0}, {"t": 2}, {"t": 2}]}}])"),
       "f.json: /winds/0/trajectory/keys/2/t: keys must be sorted by time: expected more than 2, got 2\n"},
      {"key without time", forestText(R"("winds": [{"trajectory": {"keys": [{"center": [1, 2]}]}}])"),
       "f.json: /winds/0/trajectory/keys/0/t: missing, expected a time in s\n"},
      {"bad camera", R"({"format": "seedwood.forest", "version": 1, "camera": {"pitch": 90, "fovY": 1}})",
       "f.json: /camera/pitch: must be in [-89, 89], got 90\nf.json: /camera/fovY: must be in [5, 120], got 1\n"},
      {"bad animation", R"({"format": "seedwood.forest", "version": 1, "animation": "fast"})",
       "f.json: /animation: expected one of \"default\", \"faithful\", got \"fast\"\n"},
      {"too many trees", forestText(manyTrees), "f.json: /trees: must have at most 20000 entries, got 20001\n"},
      {"too many winds", forestText(manyWinds), "f.json: /winds: must have at most 256 entries, got 257\n"},
      {"embedded species out of range", R"({"format": "seedwood.forest", "version": 1, "species": [{"id": "a", "params": {"trunk": {"taper": 0}}}]})",
       "f.json: /species/0/params/trunk/taper: must be in [0.05, 1], got 0\n"},
      {"duplicate species id", R"({"format": "seedwood.forest", "version": 1, "species": [{"id": "a", "params": {}}, {"id": "a", "params": {}}]})",
       "f.json: /species/1/id: duplicate species id \"a\" (also /species/0)\n"},
      {"both path and params", R"({"format": "seedwood.forest", "version": 1, "species": [{"id": "a", "path": "a.json", "params": {}}]})",
       "f.json: /species/0: has both \"path\" and \"params\", expected one of them\n"},
      {"missing species file", R"({"format": "seedwood.forest", "version": 1, "species": [{"id": "a", "path": "../species/none.json"}]})",
       "f.json: /species/0/path: cannot load \"../species/none.json\": /nonexistent/species/none.json: cannot open: No such file or directory\n"},
  };
  for (const BadInput& c : cases) {
    const Expected<ForestDesc> r = parseForest(c.text, "f.json", "/nonexistent/forests");
    EXPECT_FALSE(r) << c.what;
    EXPECT_EQ(errorsOf(r), c.errors) << c.what;
  }
}

TEST(ForestIo, ErrorsInsideASpeciesFileNameThatFile) {
  TempDir dir;
  writeFile(dir.file("species/bad.json"), speciesText(R"("levels": [{"angle": 500}], "extra": 1)"));
  writeFile(dir.file("forests/f.json"),
            R"({"format": "seedwood.forest", "version": 1, "species": [{"id": "bad", "path": "../species/bad.json"}]})");
  const Expected<ForestDesc> r = loadForestFile(dir.file("forests/f.json"));
  const std::string speciesFile = dir.file("species/bad.json");
  EXPECT_EQ(errorsOf(r), speciesFile + ": /levels/0/angle: must be in [0, 180], got 500\n");
  EXPECT_EQ(formatErrors(r.warnings), speciesFile + ": /extra: unknown field, ignored\n");
}

TEST(ForestIo, FailedLoadLeavesThePreviousForestUntouched) {
  ForestDesc current = handmadeForest();
  const ForestDesc before = current;
  Expected<ForestDesc> r = parseForest(forestText(R"("trees": [{"species": "oak"}, {"species": "elm"}])"), "f.json", "");
  if (r) current = std::move(r).value();
  EXPECT_FALSE(r);
  EXPECT_EQ(current, before);
}

// ---------------------------------------------------------------------------------------------
// Presets (their canonical text is writeSpecies / writeForest output)

std::vector<std::string> jsonFilesIn(const std::string& dir) {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.path().extension() == ".json") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

/// Writes the canonical text of a preset next to the test's working directory, for the fixer.
void saveCanonical(const std::string& preset, const std::string& text) {
  const fs::path out = fs::path("canonical-presets") / fs::path(preset).parent_path().filename() / fs::path(preset).filename();
  fs::create_directories(out.parent_path());
  std::ofstream(out, std::ios::binary) << text;
}

TEST(Presets, EveryPresetLoadsAndSavesToTheSameBytes) {
  const std::string root = SEEDWOOD_PRESETS_DIR;
  const std::vector<std::string> species = jsonFilesIn(root + "/species"), forests = jsonFilesIn(root + "/forests");
  if (species.empty() && forests.empty()) GTEST_SKIP() << "no preset in " << root << "/species or " << root << "/forests";
  const char* hint = " is not in canonical form; the canonical text was written to canonical-presets/ in the test's working directory";
  for (const std::string& path : species) {
    const Expected<SpeciesParams> r = loadSpeciesFile(path);
    ASSERT_TRUE(r) << errorsOf(r);
    EXPECT_TRUE(r.warnings.empty()) << formatErrors(r.warnings);
    const std::string text = writeSpecies(r.value());
    if (text != readAll(path)) saveCanonical(path, text);
    EXPECT_EQ(text, readAll(path)) << path << hint;

    const std::vector<uint8_t> bytes = encodeSpeciesBinary(r.value());
    EXPECT_LE(bytes.size(), kMaxSpeciesBinaryBytes) << path;
    const Expected<SpeciesParams> back = decodeSpeciesBinary(bytes, path);
    ASSERT_TRUE(back) << errorsOf(back);
    EXPECT_EQ(back.value(), r.value()) << path;
  }
  for (const std::string& path : forests) {
    const Expected<ForestDesc> r = loadForestFile(path);
    ASSERT_TRUE(r) << errorsOf(r);
    EXPECT_TRUE(r.warnings.empty()) << formatErrors(r.warnings);
    const std::string text = writeForest(r.value());
    if (text != readAll(path)) saveCanonical(path, text);
    EXPECT_EQ(text, readAll(path)) << path << hint;
  }
}

}  // namespace
}  // namespace seedwood::core
