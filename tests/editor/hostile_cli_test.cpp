// The `seedwood` executable against hostile paths and numbers (issue #11, section 3): output
// paths, fmt's data and links, CLI numbers. Rules: docs/reliability.md.
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "run_command.h"

#include "platform/atomic_file.h"

namespace {

namespace fs = std::filesystem;

using seedwood_test::Outcome;
using seedwood_test::preset;
using seedwood_test::runSeedwood;

std::string readAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void writeAll(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

/// A fresh folder per test.
class HostileCli : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("seedwood-hostile-cli-" + std::to_string(::getpid()) + "-" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  [[nodiscard]] std::string q(const fs::path& p) const { return "'" + p.string() + "'"; }
  fs::path dir_;
};

// ---------------------------------------------------------------------------------------------
// Output paths

TEST_F(HostileCli, RenderRefusesAnOutputThatIsNotARegularFile) {
  // As root, `render -o /dev/full` replaced the device node with a PNG.
  const Outcome r = runSeedwood("render " + q(preset("species/bush.json")) + " -o /dev/full --width 32 --height 32");
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("/dev/full: not a regular file"), std::string::npos) << r.out;
  struct stat st {};
  ASSERT_EQ(::stat("/dev/full", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  // A FIFO as output: refused at once (no writer blocks on it).
  const fs::path fifo = dir_ / "out.png";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(runSeedwood("render " + q(preset("species/bush.json")) + " -o " + q(fifo) + " --width 32 --height 32").code, 1);
}

TEST_F(HostileCli, RenderNeverWritesThroughAPlantedSymlink) {
  // `render -o OUT` wrote OUT.tmp and followed a symlink placed there, overwriting another file.
  const fs::path victim = dir_ / "victim.txt";
  writeAll(victim, "precious\n");
  const fs::path out = dir_ / "out.png";
  fs::create_symlink(victim, dir_ / "out.png.tmp");
  const Outcome r = runSeedwood("render " + q(preset("species/bush.json")) + " -o " + q(out) + " --width 32 --height 32");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(readAll(victim), "precious\n");
  EXPECT_EQ(readAll(out).substr(1, 3), "PNG");
  // A symlink at OUT itself is replaced by the image, never written through.
  const fs::path link = dir_ / "link.png";
  fs::create_symlink(victim, link);
  EXPECT_EQ(runSeedwood("render " + q(preset("species/bush.json")) + " -o " + q(link) + " --width 32 --height 32").code, 0);
  EXPECT_EQ(readAll(victim), "precious\n");
  EXPECT_FALSE(fs::is_symlink(link));
}

TEST_F(HostileCli, StaleTemporariesOfADeadWriterAreRemovedByTheNextSave) {
  const fs::path out = dir_ / "out.json";
  const std::string prefix = seedwood::editor::temporaryPrefix(out.string());
  // A pid that cannot be running: above the kernel's pid_max (4194304 at most).
  const fs::path stale = prefix + "99999999-0123456789abcdef";
  const fs::path live = prefix + std::to_string(::getpid()) + "-0123456789abcdef";  // ours: kept
  writeAll(stale, "half");
  writeAll(live, "half");
  std::string error;
  ASSERT_TRUE(seedwood::editor::saveTextFileAtomic(out.string(), "whole\n", &error)) << error;
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_EQ(readAll(out), "whole\n");
}

// ---------------------------------------------------------------------------------------------
// fmt

TEST_F(HostileCli, FmtKeepsPermissions) {
  const fs::path f = dir_ / "oak.json";
  writeAll(f, readAll(preset("species/oak.json")) + "\n\n");  // not canonical
  ASSERT_EQ(::chmod(f.c_str(), 0640), 0);
  const Outcome r = runSeedwood("fmt " + q(f));
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(readAll(f), readAll(preset("species/oak.json")));
  struct stat st {};
  ASSERT_EQ(::stat(f.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0640u);
}

TEST_F(HostileCli, FmtNeverDropsUnknownFields) {
  const fs::path f = dir_ / "oak.json";
  std::string text = readAll(preset("species/oak.json"));
  text.insert(text.find("\"name\""), "\"notes\": \"keep me\",\n  ");
  writeAll(f, text);
  const Outcome r = runSeedwood("fmt " + q(f));
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find(f.string() + ": /notes: unknown field, ignored (warning)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("not rewritten: the canonical form would drop the unknown fields above"), std::string::npos) << r.out;
  EXPECT_EQ(readAll(f), text);
}

TEST_F(HostileCli, FmtOfAMislabelledForestWritesNothing) {
  // A forest labelled seedwood.species validated as a default species, and fmt rewrote the 3.6 KB
  // grove into a 1.5 KB species.
  std::string grove = readAll(preset("forests/grove.json"));
  grove.replace(grove.find("seedwood.forest"), 15, "seedwood.species");
  const fs::path f = dir_ / "grove.json";
  writeAll(f, grove);
  const Outcome r = runSeedwood("fmt " + q(f));
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("/trees: a forest field in a document labelled \"seedwood.species\""), std::string::npos) << r.out;
  EXPECT_EQ(readAll(f), grove);
}

TEST_F(HostileCli, FmtSaysWhatItDoesWithLinks) {
  const fs::path real = dir_ / "real.json";
  writeAll(real, readAll(preset("species/oak.json")) + "\n");
  const fs::path link = dir_ / "link.json";
  fs::create_symlink(real, link);
  const Outcome r1 = runSeedwood("fmt " + q(link));
  EXPECT_EQ(r1.code, 0) << r1.out;
  EXPECT_NE(r1.out.find(link.string() + ": a symbolic link: rewrote " + fs::canonical(real).string()), std::string::npos) << r1.out;
  EXPECT_TRUE(fs::is_symlink(link));  // the link stays, its target is canonical
  EXPECT_EQ(readAll(real), readAll(preset("species/oak.json")));

  const fs::path other = dir_ / "other.json";
  writeAll(real, readAll(preset("species/oak.json")) + "\n");
  fs::create_hard_link(real, other);
  const Outcome r2 = runSeedwood("fmt " + q(real));
  EXPECT_EQ(r2.code, 0) << r2.out;
  EXPECT_NE(r2.out.find("had 2 hard links: this name now holds the canonical text, the other 1 keep the old one"), std::string::npos)
      << r2.out;
}

// ---------------------------------------------------------------------------------------------
// Numbers on the command line

TEST_F(HostileCli, RenderRefusesNonFiniteAndOutOfRangeNumbersNamingTheOption) {
  const std::string base = "render " + q(preset("species/bush.json")) + " -o " + q(dir_ / "x.png") + " --width 32 --height 32 ";
  const struct {
    std::string args;
    std::string option;
  } cases[] = {
      {"--target 1e39,0,0", "--target"}, {"--target nan,0,0", "--target"}, {"--camera 0,0,inf", "--camera"},
      {"--camera 0,95,10", "--camera"},  {"--camera 0,10,0", "--camera"},   {"--fov nan", "--fov"},
      {"--fov 1e39", "--fov"},           {"--time nan", "--time"},          {"--time -1", "--time"},
  };
  for (const auto& c : cases) {
    const Outcome r = runSeedwood(base + c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.out;
    EXPECT_NE(r.out.find(c.option), std::string::npos) << c.args << "\n" << r.out;
    EXPECT_FALSE(fs::exists(dir_ / "x.png")) << c.args;
  }
}

TEST_F(HostileCli, SimulateRefusesNonFiniteStepsAndFailsOnAFailedTraceWrite) {
  const std::string base = "simulate " + q(preset("species/bush.json")) + " ";
  for (const std::string args : {"--duration nan", "--duration 1e39", "--dt nan", "--dt 0", "--dt inf"}) {
    const Outcome r = runSeedwood(base + args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(args.substr(0, args.find(' '))), std::string::npos) << args << "\n" << r.out;
  }
  // --trace /dev/full exited 0: every failed write is an error.
  const Outcome r = runSeedwood(base + "--duration 0.5 --trace /dev/full");
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("--trace /dev/full: cannot write the trace"), std::string::npos) << r.out;
}

// ---------------------------------------------------------------------------------------------
// Inputs that must not block

TEST_F(HostileCli, AFifoAsTheFileArgumentFailsAtOnce) {
  const fs::path fifo = dir_ / "f.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const char* command : {"validate", "info", "fmt"}) {
    const Outcome r = runSeedwood(std::string(command) + " " + q(fifo));
    EXPECT_EQ(r.code, 1) << command << "\n" << r.out;
    EXPECT_NE(r.out.find(fifo.string() + ": not a regular file"), std::string::npos) << command << "\n" << r.out;
  }
}

}  // namespace
