// The `seedwood` executable as a user runs it: exit codes, messages, files written.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "app/app.h"
#include "io/forest_io.h"
#include "io/seed_pack.h"
#include "run_command.h"
#include <nlohmann/json.hpp>

namespace {

using seedwood_test::Outcome;
using seedwood_test::preset;
using seedwood_test::runSeedwood;

std::filesystem::path tempDir() {
  auto dir = std::filesystem::temp_directory_path() / ("seedwood_cli_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace

TEST(Cli, UnknownCommandIsAUsageError) {
  const Outcome r = runSeedwood("frobnicate");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("unknown command"), std::string::npos);
}

TEST(Cli, MissingArgumentIsAUsageError) { EXPECT_EQ(runSeedwood("render").code, 2); }

TEST(Cli, ValidateAcceptsEveryPreset) {
  std::string args = "validate";
  for (const auto& e : std::filesystem::recursive_directory_iterator(SEEDWOOD_PRESETS_DIR))
    if (e.path().extension() == ".json") args += " '" + e.path().string() + "'";
  const Outcome r = runSeedwood(args);
  EXPECT_EQ(r.code, 0) << r.out;
}

TEST(Cli, ValidatePrintsFilePointerAndMessageAndExitsOne) {
  const auto dir = tempDir();
  const auto bad = dir / "bad.json";
  std::ofstream(bad) << R"({"format": "seedwood.species", "version": 1, "trunk": {"length": -3}})";
  const Outcome r = runSeedwood("validate '" + bad.string() + "'");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find(bad.string() + ": /trunk/length: "), std::string::npos) << r.out;
}

TEST(Cli, InfoJsonReportsCountsSizesAndHashes) {
  const Outcome r = runSeedwood("info '" + preset("species/oak.json") + "' --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["kind"], "species");
  EXPECT_LE(j["species"][0]["binaryBytes"].get<int>(), 1024);
  EXPECT_GT(j["trees"][0]["branches"].get<int>(), 50);
  EXPECT_EQ(j["trees"][0]["skeletonHash"].get<std::string>().size(), 16u);
  // Same seed, same hash: a second run agrees bit for bit.
  const auto again = nlohmann::json::parse(runSeedwood("info '" + preset("species/oak.json") + "' --json").out);
  EXPECT_EQ(again["trees"][0]["skeletonHash"], j["trees"][0]["skeletonHash"]);
  const auto other = nlohmann::json::parse(runSeedwood("info '" + preset("species/oak.json") + "' --json --seed 2").out);
  EXPECT_NE(other["trees"][0]["skeletonHash"], j["trees"][0]["skeletonHash"]);
}

TEST(Cli, RenderWritesAPng) {
  const auto out = tempDir() / "oak.png";
  const Outcome r = runSeedwood("render '" + preset("species/oak.json") + "' -o '" + out.string() + "' --width 160 --height 120");
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream f(out, std::ios::binary);
  char sig[8] = {};
  f.read(sig, 8);
  EXPECT_EQ(std::string(sig + 1, 3), "PNG");
}

TEST(Cli, RenderOfABadFileFailsWithoutWriting) {
  const auto dir = tempDir();
  const auto bad = dir / "truncated.json";
  std::ofstream(bad) << R"({"format": "seedwood.species", "vers)";
  const auto out = dir / "never.png";
  const Outcome r = runSeedwood("render '" + bad.string() + "' -o '" + out.string() + "'");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find(bad.string()), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(Cli, ASeedPackTooLargeForFullDetailIsRefusedWithoutWriting) {
  // 2,000 trees of a heavy species (about 50 MB each at full detail, estimated) in a pack: `render` without a
  // budget would build them all at once. The tools refuse it as they refuse such a forest file, naming the file,
  // the field and the limit.
  const std::string heavy =
      R"({"id": "heavy", "params": {"levels": [{"children": 12}, {"children": 12}, {"children": 12}],
          "leaves": {"perBranch": 40}}})";
  const auto parsed = seedwood::core::parseForest(
      R"({"format": "seedwood.forest", "version": 1, "species": [)" + heavy + R"(], "trees": [{"species": "heavy"}]})",
      "f.json", "");
  ASSERT_TRUE(parsed) << seedwood::core::formatErrors(parsed.errors());
  seedwood::core::ForestDesc f = parsed.value();
  for (uint32_t i = 1; i < 2000; ++i) {
    seedwood::core::TreeInstance t;
    t.seed = i + 1;
    t.transform.position = glm::vec3(static_cast<float>(i % 50) * 20.0f, static_cast<float>(i / 50) * 20.0f, 0.0f);
    f.trees.push_back(t);
  }
  const auto dir = tempDir();
  const auto pack = dir / "heavy.pack";
  const std::vector<std::byte> bytes = seedwood::core::writePack(f);
  std::ofstream(pack, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  const auto out = dir / "never.png";
  const Outcome r = runSeedwood("render '" + pack.string() + "' -o '" + out.string() + "' --width 64 --height 48");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find(pack.string() + ": /trees: this forest would need up to"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(limit 4096 MB"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_EQ(runSeedwood("validate '" + pack.string() + "'").code, 1);
}

TEST(Cli, EditRunsTheForestOnTheThreadsAskedAndReportsThem) {
  const auto dir = tempDir();
  const auto json = dir / "bench.json";
  for (const unsigned threads : {0u, 1u, 3u}) {
    const std::string option = threads > 0 ? " --threads " + std::to_string(threads) : "";
    const Outcome r = runSeedwood("edit '" + preset("forests/grove.json") + "' --headless --width 320 --height 240 "
                                  "--frames 3 --bench-json '" + json.string() + "'" + option);
    ASSERT_EQ(r.code, 0) << r.out;
    std::ifstream in(json);
    const auto j = nlohmann::json::parse(in);
    EXPECT_EQ(j.at("threads").get<unsigned>(), threads > 0 ? threads : seedwood::editor::editorThreads()) << option;
  }
  EXPECT_EQ(runSeedwood("edit '" + preset("forests/grove.json") + "' --headless --frames 1 --threads 0").code, 2);
}

TEST(Cli, FormatCheckPassesOnShippedPresets) {
  const Outcome r = runSeedwood("fmt --check '" + preset("species/oak.json") + "' '" + preset("forests/grove.json") + "'");
  EXPECT_EQ(r.code, 0) << r.out;
}

TEST(Cli, SimulateTraceIsDeterministicAndRecordsReturnToZero) {
  const auto dir = tempDir();
  const std::string base = "simulate '" + preset("species/oak.json") + "' --duration 9 --grab 0:7:0,20,0@1-3 --json";
  const Outcome a = runSeedwood(base + " --trace '" + (dir / "a.csv").string() + "'");
  const Outcome b = runSeedwood(base + " --trace '" + (dir / "b.csv").string() + "'");
  ASSERT_EQ(a.code, 0) << a.out;
  ASSERT_EQ(b.code, 0) << b.out;
  auto slurp = [](const std::filesystem::path& p) {
    std::ifstream f(p);
    return std::string(std::istreambuf_iterator<char>(f), {});
  };
  const std::string ta = slurp(dir / "a.csv");
  EXPECT_GT(ta.size(), 1000u);
  EXPECT_EQ(ta, slurp(dir / "b.csv")) << "the same simulation twice gives the same trace";
  const auto j = nlohmann::json::parse(a.out);
  EXPECT_FALSE(j["switches"].empty()) << "the grab switches branches to physics and back";
  for (const auto& s : j["switches"]) EXPECT_LT(s["maxFrameJump"].get<double>(), 0.05) << s.dump();
  // Released at 3 s: settled, blended and freed well before 9 s.
  const std::string lastLine = ta.substr(ta.rfind('\n', ta.size() - 2) + 1);
  EXPECT_EQ(lastLine.substr(lastLine.rfind(',') + 1), "0\n") << lastLine;
}

TEST(Cli, SimulateRejectsAMalformedGrab) {
  const Outcome r = runSeedwood("simulate '" + preset("species/oak.json") + "' --grab nonsense");
  EXPECT_NE(r.code, 0);
}

TEST(Cli, PackUnpackPackGivesTheSameBytesAndEveryCommandTakesPacks) {
  const auto dir = tempDir() / "pack";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto pack = dir / "grove.swpack", again = dir / "again.swpack", png = dir / "grove.png";
  Outcome r = runSeedwood("pack '" + preset("forests/grove.json") + "' -o '" + pack.string() + "'");
  ASSERT_EQ(r.code, 0) << r.out;
  r = runSeedwood("unpack '" + pack.string() + "' -o '" + (dir / "out").string() + "'");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "species" / "oak.json")) << r.out;
  r = runSeedwood("pack '" + (dir / "out" / "grove.json").string() + "' -o '" + again.string() + "'");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto bytes = [](const std::filesystem::path& p) {
    std::ifstream f(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  };
  EXPECT_EQ(bytes(pack), bytes(again));

  // info takes several files, packs among them, and reports the same skeletons for the pack.
  r = runSeedwood("info '" + preset("forests/grove.json") + "' '" + pack.string() + "' --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[1]["kind"], "pack");
  EXPECT_EQ(j[1]["fileBytes"], std::filesystem::file_size(pack));
  EXPECT_EQ(j[0]["packBytes"], j[1]["fileBytes"]);
  EXPECT_EQ(j[0]["trees"], j[1]["trees"]);
  EXPECT_EQ(runSeedwood("validate '" + pack.string() + "'").code, 0);
  EXPECT_EQ(runSeedwood("fmt --check '" + pack.string() + "'").code, 0);
  r = runSeedwood("simulate '" + pack.string() + "' --duration 0.2 --json");
  EXPECT_EQ(r.code, 0) << r.out;
  r = runSeedwood("render '" + pack.string() + "' -o '" + png.string() + "' --width 96 --height 64");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(std::filesystem::exists(png));

  // A corrupted pack: one clear error with the byte offset, exit 1, nothing written.
  std::string bad = bytes(pack);
  bad[bad.size() / 2] ^= 0x10;
  std::ofstream(dir / "bad.swpack", std::ios::binary) << bad;
  r = runSeedwood("info '" + (dir / "bad.swpack").string() + "'");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("bad.swpack: byte 14: checksum mismatch"), std::string::npos) << r.out;
  r = runSeedwood("unpack '" + (dir / "bad.swpack").string() + "' -o '" + (dir / "bad").string() + "'");
  EXPECT_EQ(r.code, 1);
  EXPECT_FALSE(std::filesystem::exists(dir / "bad"));
}
