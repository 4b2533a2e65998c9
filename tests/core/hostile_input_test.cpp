// Hostile files (issue #11, section 3): each finding reproduced as a test. Limits and path rules:
// docs/reliability.md.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <type_traits>

#include "core/temp_dir.h"
#include "io/forest_io.h"
#include "io/json_reader.h"
#include "io/load_scene.h"
#include "io/seed_pack.h"
#include "io/species_io.h"
#include "species/param_table.h"
#include "species/validate_species.h"

namespace seedwood::core {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

std::string errorsOf(const std::vector<LoadError>& errors) { return formatErrors(errors); }
template <class T>
std::string errorsOf(const Expected<T>& r) {
  return formatErrors(r.errors());
}

std::string speciesText(const std::string& body) {
  return R"({"format": "seedwood.species", "version": 1)" + (body.empty() ? "" : ", " + body) + "}";
}

std::string forestText(const std::string& body) {
  return R"({"format": "seedwood.forest", "version": 1, "species": [{"id": "oak", "params": {}}])" +
         (body.empty() ? "" : ", " + body) + "}";
}

std::string nested(std::size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); }

// ---------------------------------------------------------------------------------------------
// Parsing limits

TEST(HostileJson, NestingIsLimitedAtTwentyLevels) {
  EXPECT_TRUE(parseJsonText(nested(20), "d.json"));
  EXPECT_EQ(errorsOf(parseJsonText(nested(21), "d.json")),
            "d.json: refused at line 1, column 21 (byte 21): nested deeper than 20 levels\n");
  // The 220 KB file of issue #11 (110,000 arrays in an object member) is refused, not a crash.
  const std::string deep = "{\"a\": " + nested(110000) + "}";
  EXPECT_EQ(errorsOf(parseJsonText(deep, "d.json")),
            "d.json: refused at line 1, column 26 (byte 26): nested deeper than 20 levels\n");
}

std::string objectWithKeys(std::size_t n) {
  std::string s = "{";
  for (std::size_t i = 0; i < n; ++i) s += (i ? ",\"k" : "\"k") + std::to_string(i) + "\":0";
  return s + "}";
}

TEST(HostileJson, KeysPerObjectAreLimited) {
  EXPECT_TRUE(parseJsonText(objectWithKeys(256), "k.json"));
  const Expected<Json> r = parseJsonText(objectWithKeys(257), "k.json");
  ASSERT_FALSE(r);
  EXPECT_NE(errorsOf(r).find("refused at line 1"), std::string::npos) << errorsOf(r);
  EXPECT_NE(errorsOf(r).find("an object has more than 256 keys"), std::string::npos) << errorsOf(r);
  // 200,000 keys (2.3 MB) took 41 s of CPU in nlohmann's ordered object; refused at key 257 now.
  EXPECT_FALSE(parseJsonText(objectWithKeys(200000), "k.json"));
}

TEST(HostileJson, ValuesAreLimitedPerFormat) {
  std::string many = "[0";
  for (int i = 1; i < 5000; ++i) many += ",0";
  many += "]";
  const Expected<SpeciesParams> r = parseSpecies(speciesText("\"x\": " + many), "s.json");
  ASSERT_FALSE(r);
  EXPECT_NE(errorsOf(r).find("more than 4096 values"), std::string::npos) << errorsOf(r);
  // The same array is fine in a forest, whose limit is larger (still bounded).
  EXPECT_TRUE(parseForest(forestText("\"x\": " + many), "f.json", ""));
}

TEST(HostileJson, EmptyObjectsCannotAmplifyMemory) {
  // 22 million empty objects (63 MB) took 3.35 GB; the forest value limit stops them at 2^20.
  std::string text = "[{}";
  for (std::size_t i = 1; i <= kMaxForestJsonValues; ++i) text += ",{}";
  text += "]";
  const Expected<ForestDesc> r = parseForest(text, "f.json", "");
  ASSERT_FALSE(r);
  EXPECT_NE(errorsOf(r).find("more than 1048576 values"), std::string::npos) << errorsOf(r);
}

TEST(HostileJson, DuplicateKeysAreAnError) {
  // nlohmann keeps the last of two equal keys silently: a file would mean two things.
  EXPECT_EQ(errorsOf(parseSpecies(R"({"format": "seedwood.species", "version": 1, "version": 1})", "s.json")),
            "s.json: refused at line 1, column 54 (byte 54): duplicate key \"version\"\n");
  EXPECT_FALSE(parseForest(forestText(R"("trees": [{"species": "oak", "seed": 1, "seed": 2}])"), "f.json", ""));
}

TEST(HostileJson, FileSizeLimitsAreWhatTheFormatsNeed) {
  TempDir dir;
  // Every preset fits many times over; a larger species is refused unread.
  const std::string text = speciesText("\"name\": \"" + std::string(kMaxSpeciesFileBytes, 'a') + "\"");
  const std::string big = dir.write("big.json", text);
  const std::string size = std::to_string(text.size());
  EXPECT_EQ(errorsOf(loadSpeciesFile(big)), big + ": file is " + size + " bytes, more than the 65536 allowed\n");
  // Through the scene loader (which parses once with the forest's limits) the species limit holds too.
  EXPECT_EQ(errorsOf(loadSceneFile(big)), big + ": species file is " + size + " bytes, more than the 65536 allowed\n");
}

// ---------------------------------------------------------------------------------------------
// Forest size and value ranges

/// A forest file of `trees` trees of a heavy but valid species (about 50 MB per tree by the estimate): three levels
/// of 12 children and 40 leaves per twig.
std::string heavyForestText(int trees) {
  const std::string heavy =
      R"({"id": "heavy", "params": {"levels": [{"children": 12}, {"children": 12}, {"children": 12}],
          "leaves": {"perBranch": 40}}})";
  std::string list;
  for (int i = 0; i < trees; ++i) list += std::string(i ? "," : "") + R"({"species": "heavy", "seed": )" + std::to_string(i) + "}";
  return R"({"format": "seedwood.forest", "version": 1, "species": [)" + heavy + R"(], "trees": [)" + list + "]}";
}

TEST(HostileForest, AForestOverTheMemoryBudgetIsRefusedAtLoad) {
  const std::string text = heavyForestText(2000);
  const Expected<ForestDesc> r = parseForest(text, "f.json", "");
  ASSERT_FALSE(r);
  ASSERT_EQ(r.errors().size(), 1u) << errorsOf(r);
  EXPECT_EQ(r.errors()[0].pointer, "/trees");
  EXPECT_NE(r.errors()[0].message.find("this forest would need up to"), std::string::npos) << errorsOf(r);
  EXPECT_NE(r.errors()[0].message.find("(limit 4096 MB"), std::string::npos) << errorsOf(r);
}

TEST(HostileForest, ASeedPackOverTheMemoryBudgetIsRefusedByTheToolsAndReadByTheRuntime) {
  // The heavy forest above, 50 trees as a file (within the budget), then 2,000 in memory, written as a pack: the
  // pack format has no budget of its own (a game's runtime bounded by the view reads it), but the tools' loader
  // holds it to the forest files' one (`render` without a budget built 10,000 trees to std::bad_alloc).
  const std::string text = heavyForestText(50);
  const Expected<ForestDesc> small = parseForest(text, "f.json", "");
  ASSERT_TRUE(small) << errorsOf(small);
  ASSERT_LT(estimateForestBytes(small.value()), kMaxForestBytes);
  ForestDesc big = small.value();
  for (uint32_t i = 50; i < 2000; ++i) {
    TreeInstance t;
    t.seed = i;
    big.trees.push_back(t);
  }
  ASSERT_GT(estimateForestBytes(big), kMaxForestBytes);

  const TempDir dir;
  const auto bytesOf = [](const std::vector<std::byte>& b) { return std::string(reinterpret_cast<const char*>(b.data()), b.size()); };
  const std::string fits = dir.write("fits.pack", bytesOf(writePack(small.value())));
  const Expected<Scene> opened = loadSceneFile(fits);
  ASSERT_TRUE(opened) << errorsOf(opened);
  EXPECT_EQ(opened.value().forest.trees.size(), 50u);

  const std::vector<std::byte> packed = writePack(big);
  const std::string over = dir.write("big.pack", bytesOf(packed));
  const Expected<Scene> refused = loadSceneFile(over);
  ASSERT_FALSE(refused);
  ASSERT_EQ(refused.errors().size(), 1u) << errorsOf(refused);
  EXPECT_EQ(refused.errors()[0].file, over);
  EXPECT_EQ(refused.errors()[0].pointer, "/trees");
  EXPECT_NE(refused.errors()[0].message.find("this forest would need up to"), std::string::npos) << errorsOf(refused);
  EXPECT_NE(refused.errors()[0].message.find("(limit 4096 MB"), std::string::npos) << errorsOf(refused);
  EXPECT_NE(refused.errors()[0].message.find("loadPack"), std::string::npos) << errorsOf(refused);
  const Expected<ForestDesc> runtime = loadPack(packed, "big.pack");
  ASSERT_TRUE(runtime) << errorsOf(runtime);
  EXPECT_EQ(runtime.value().trees.size(), 2000u);
}

TEST(HostileForest, ThePresetForestsAreWithinTheBudget) {
  for (const char* name : {"grove", "forest256"}) {
    const Expected<ForestDesc> r = loadForestFile(std::string(SEEDWOOD_PRESETS_DIR) + "/forests/" + name + ".json");
    ASSERT_TRUE(r) << errorsOf(r);
    EXPECT_LT(estimateForestBytes(r.value()), kMaxForestBytes) << name;
    EXPECT_GT(estimateForestBytes(r.value()), 0) << name;
  }
}

TEST(HostileForest, TransformFieldsHaveSensibleRanges) {
  // A 1e-15 scale was accepted and made the physics go NaN (issue #11, section 2).
  EXPECT_EQ(errorsOf(parseForest(forestText(R"("trees": [{"species": "oak", "scale": 1e-15}])"), "f.json", "")),
            "f.json: /trees/0/scale: must be in [0.01, 100], got 1e-15\n");
  EXPECT_EQ(errorsOf(parseForest(forestText(R"("trees": [{"species": "oak", "yaw": 1e6}])"), "f.json", "")),
            "f.json: /trees/0/yaw: must be in [-360, 360], got 1000000\n");
  EXPECT_EQ(errorsOf(parseForest(forestText(R"("winds": [{"force": [1e4, 0, 0]}])"), "f.json", "")),
            "f.json: /winds/0/force/0: must be in [-100, 100], got 10000\n");
  // Each bound itself is accepted.
  EXPECT_TRUE(parseForest(forestText(R"("trees": [{"species": "oak", "scale": 0.01, "yaw": -360}, {"species": "oak", "scale": 100, "yaw": 360}])"),
                          "f.json", ""));
}

// ---------------------------------------------------------------------------------------------
// What error messages may quote

TEST(HostileMessages, ForeignContentIsNeverEchoed) {
  TempDir dir;
  const std::string secret = dir.write("secret.txt", "root:x:0:0:secret-password-line\nmore\n");
  const std::string e1 = errorsOf(loadSceneFile(secret));
  EXPECT_EQ(e1.find("secret"), e1.rfind("secret")) << e1;  // only the file's name says "secret"
  EXPECT_EQ(e1.find("root:x"), std::string::npos) << e1;
  EXPECT_EQ(e1.find("password"), std::string::npos) << e1;
  // A JSON file of another program: its "format" value is not quoted back.
  const std::string other = dir.write("other.json", R"({"format": "top-secret-format", "version": 1})");
  const std::string e2 = errorsOf(loadSceneFile(other));
  EXPECT_EQ(e2.find("top-secret"), std::string::npos) << e2;
  EXPECT_NE(e2.find("/format: expected \"seedwood.forest\", got a format this build does not know"), std::string::npos) << e2;
  // Our own values are quoted short and escaped: control characters, invalid UTF-8, length.
  EXPECT_EQ(quoteForMessage("a\nb\x01\xff"), "\"a\\u000ab\\u0001\\xff\"");
  EXPECT_EQ(quoteForMessage(std::string(50, 'x')), "\"" + std::string(40, 'x') + "\"…");
  const std::string e3 = errorsOf(parseForest(forestText(R"("animation": "fa\u001bst")"), "f.json", ""));
  EXPECT_EQ(e3, "f.json: /animation: expected one of \"default\", \"faithful\", got \"fa\\u001bst\"\n");
  // Foreign keys in pointers are escaped too.
  const Expected<SpeciesParams> w = parseSpecies(speciesText(R"("\u001b[31m": 1)"), "s.json");
  ASSERT_TRUE(w);
  EXPECT_EQ(errorsOf(w.warnings), "s.json: /\\u001b[31m: unknown field, ignored\n");
}

TEST(HostileMessages, ADocumentWhoseContentDoesNotMatchItsLabelIsRefused) {
  TempDir dir;
  // The grove labelled as a species validated as a default species, and fmt shrank it to one.
  std::string grove = test::readAll(std::string(SEEDWOOD_PRESETS_DIR) + "/forests/grove.json");
  const std::size_t at = grove.find("seedwood.forest");
  ASSERT_NE(at, std::string::npos);
  grove.replace(at, 15, "seedwood.species");
  const std::string path = dir.write("forests/grove.json", grove);
  const Expected<Scene> r = loadSceneFile(path);
  ASSERT_FALSE(r);
  EXPECT_NE(errorsOf(r).find(path + ": /camera: a forest field in a document labelled \"seedwood.species\""), std::string::npos)
      << errorsOf(r);
  EXPECT_NE(errorsOf(r).find(path + ": /trees: a forest field"), std::string::npos) << errorsOf(r);
  // And the other way round.
  const std::string species = dir.write("s.json", R"({"format": "seedwood.forest", "version": 1, "trunk": {"length": 3}})");
  EXPECT_EQ(errorsOf(loadSceneFile(species)), species + ": /trunk: a species field in a document labelled \"seedwood.forest\"\n");
}

// ---------------------------------------------------------------------------------------------
// FIFOs, devices and species paths

TEST(HostileFiles, AFifoIsRefusedWithoutBlocking) {
  TempDir dir;
  const std::string fifo = dir.file("pipe.json");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(errorsOf(loadSceneFile(fifo)), fifo + ": not a regular file\n");
  EXPECT_EQ(errorsOf(loadSpeciesFile(fifo)), fifo + ": not a regular file\n");
  // As a species path of a forest.
  const std::string forest = dir.write("f.json", R"({"format": "seedwood.forest", "version": 1, "species": [{"id": "a", "path": "pipe.json"}]})");
  EXPECT_EQ(errorsOf(loadForestFile(forest)),
            forest + ": /species/0/path: cannot load \"pipe.json\": " + dir.file("pipe.json") + ": not a regular file\n");
  EXPECT_EQ(errorsOf(loadSceneFile("/dev/zero")), "/dev/zero: not a regular file\n");
}

class SpeciesPaths : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string species = R"({"format": "seedwood.species", "version": 1})";
    dir_.write("project/species/oak.json", species);
    dir_.write("project/forests/local.json", species);
    dir_.write("outside/secret.json", species);
    dir_.write("presets/species/pine.json", species);
  }
  Expected<ForestDesc> load(const std::string& path, const SpeciesPathRules& rules = {}) {
    nlohmann::ordered_json entry = {{"id", "a"}, {"path", path}};
    const nlohmann::ordered_json top = {{"format", "seedwood.forest"}, {"version", 1}, {"species", {entry}}};
    const std::string forest = dir_.write("project/forests/f.json", top.dump());
    return loadForestFile(forest, rules);
  }
  std::string refusal(const std::string& path, const std::string& why) {
    return dir_.file("project/forests/f.json") + ": /species/0/path: cannot load " + quoteForMessage(path) + ": " + why + "\n";
  }
  TempDir dir_;
};

TEST_F(SpeciesPaths, TheForestsFolderAndTheSpeciesFolderBesideItAreAllowed) {
  EXPECT_TRUE(load("local.json")) << errorsOf(load("local.json"));
  EXPECT_TRUE(load("../species/oak.json"));
  EXPECT_TRUE(load("./../forests/../species/oak.json"));  // ".." that stays inside is fine
}

TEST_F(SpeciesPaths, DotDotEscapesAreRefused) {
  const std::string outside = (fs::path(dir_.file("project/forests")) / "../../outside/secret.json").lexically_normal().string();
  EXPECT_EQ(errorsOf(load("../../outside/secret.json")),
            refusal("../../outside/secret.json", outside + ": outside the folders species may be read from (the forest's folder, "
                                                          "the \"species\" folder beside it)"));
  EXPECT_FALSE(load("../../../../../../../../etc/passwd"));
}

TEST_F(SpeciesPaths, AbsolutePathsAreRefused) {
  EXPECT_EQ(errorsOf(load(dir_.file("project/species/oak.json"))),
            refusal(dir_.file("project/species/oak.json"), "absolute paths are not allowed: give it relative to the forest's folder"));
  EXPECT_FALSE(load("/etc/passwd"));
}

TEST_F(SpeciesPaths, SymlinksOutOfTheAllowedFoldersAreRefused) {
  fs::create_symlink(dir_.file("outside/secret.json"), dir_.file("project/forests/link.json"));
  fs::create_directory_symlink(dir_.file("outside"), dir_.file("project/species/linked"));
  const Expected<ForestDesc> r1 = load("link.json");
  ASSERT_FALSE(r1);
  EXPECT_NE(errorsOf(r1).find("outside the folders species may be read from"), std::string::npos) << errorsOf(r1);
  EXPECT_FALSE(load("../species/linked/secret.json"));
  // A symlink that stays inside is fine.
  fs::create_symlink(dir_.file("project/species/oak.json"), dir_.file("project/forests/oak-link.json"));
  EXPECT_TRUE(load("oak-link.json"));
}

TEST_F(SpeciesPaths, AnEmbeddedNulIsRefused) {
  // "oak.json\u0000junk" loaded oak.json.
  EXPECT_EQ(errorsOf(load(std::string("local.json\0junk", 15))),
            refusal(std::string("local.json\0junk", 15), "the path holds a NUL character"));
}

TEST_F(SpeciesPaths, ExtraRootsAreAllowedByTheCaller) {
  const std::string presets = dir_.file("presets");
  EXPECT_FALSE(load("../../presets/species/pine.json"));
  EXPECT_TRUE(load("../../presets/species/pine.json", SpeciesPathRules{{presets}}));
}

}  // namespace
}  // namespace seedwood::core

namespace seedwood::core {
namespace {

// ---------------------------------------------------------------------------------------------
// Inclusive bounds

/// Range errors of parsing the default species with the field at `group`/`key` (of level 0 when
/// `group` is "level") set to the JSON number `number`, at that field's pointer only (not the
/// cross-field rules such as insertMin ≤ insertMax).
std::string errorsAtField(std::string_view group, std::string_view key, const std::string& number, bool color) {
  Json top = speciesToJson(SpeciesParams{}, true);
  const Json value = color ? Json::parse("[" + number + "," + number + "," + number + "]") : Json::parse(number);
  std::string pointer;
  if (group == "level") {
    top["levels"][0][std::string(key)] = value;
    pointer = "/levels/0/" + std::string(key);
  } else if (group.empty()) {
    top[std::string(key)] = value;
    pointer = "/" + std::string(key);
  } else {
    top[std::string(group)][std::string(key)] = value;
    pointer = "/" + std::string(group) + "/" + std::string(key);
  }
  std::string out;
  const Expected<SpeciesParams> r = parseSpecies(top.dump(), "s.json");
  for (const LoadError& e : r.errors()) {
    if (e.pointer.rfind(pointer, 0) == 0 && e.message.find("must be in") != std::string::npos) out += e.format() + "\n";
  }
  return out;
}

TEST(InclusiveBounds, EveryTableBoundIsAcceptedAtItsMinimumAndMaximum) {
  // "/trunk/diameter must be in [0.005, 4], got 0.005": the float read from the file was compared
  // with the double bound. Each documented bound, written as the docs print it, is accepted; the
  // next float outside it is refused.
  int checked = 0;
  const auto check = [&](const auto& field, const FieldInfo& info) {
    using T = std::remove_cvref_t<decltype(field)>;
    if constexpr (std::is_same_v<T, float> || std::is_same_v<T, Color>) {
      const bool color = std::is_same_v<T, Color>;
      for (const double bound : {info.min, info.max}) {
        EXPECT_EQ(errorsAtField(info.group, info.key, formatDouble(bound), color), "") << info.key << " at " << bound;
      }
      const float below = std::nextafter(static_cast<float>(info.min), -1e30f);
      const float above = std::nextafter(static_cast<float>(info.max), 1e30f);
      EXPECT_NE(errorsAtField(info.group, info.key, formatFloat(below), color), "") << info.key << " below";
      EXPECT_NE(errorsAtField(info.group, info.key, formatFloat(above), color), "") << info.key << " above";
      ++checked;
    }
  };
  SpeciesParams s;
  visitSpeciesFields(s, check);
  visitLevelFields(s.level[0], check);
  EXPECT_GT(checked, 25);
  // The ones the issue names.
  EXPECT_EQ(errorsAtField("trunk", "diameter", "0.005", false), "");
  EXPECT_EQ(errorsAtField("leaves", "size", "0.005", false), "");
  EXPECT_EQ(errorsAtField("level", "lengthRatio", "0.01", false), "");
  EXPECT_EQ(errorsAtField("noise", "wobble", "0.3", false), "");
}

TEST(InclusiveBounds, ForestBoundsAreAcceptedAtTheirMinimumAndMaximum) {
  const auto tree = [](const std::string& fields) {
    return parseForest(forestText(R"("trees": [{"species": "oak", )" + fields + "}]"), "f.json", "");
  };
  EXPECT_TRUE(tree(R"("scale": 0.01)"));
  EXPECT_TRUE(tree(R"("scale": 100)"));
  EXPECT_FALSE(tree(R"("scale": 0.0099999)"));
  const auto wind = [](const std::string& fields) { return parseForest(forestText(R"("winds": [{)" + fields + "}]"), "f.json", ""); };
  EXPECT_TRUE(wind(R"("radius": 0.1, "edgeSoftness": 1, "turbulence": 10, "pulsation": 100)"));
  EXPECT_TRUE(wind(R"("radius": 1000, "edgeSoftness": 0, "turbulence": 0, "pulsation": 0, "mean": -10)"));
  EXPECT_FALSE(wind(R"("radius": 0.0999999)"));
  const auto camera = [](const std::string& fields) {
    return parseForest(R"({"format": "seedwood.forest", "version": 1, "camera": {)" + fields + "}}", "f.json", "");
  };
  EXPECT_TRUE(camera(R"("distance": 0.01, "fovY": 5, "pitch": -89)"));
  EXPECT_TRUE(camera(R"("distance": 100000, "fovY": 120, "pitch": 89)"));
}

}  // namespace
}  // namespace seedwood::core
