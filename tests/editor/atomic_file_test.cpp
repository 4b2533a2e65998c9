// The editor's atomic save (editor/platform/atomic_file.h).
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "../core/temp_dir.h"
#include "platform/atomic_file.h"

namespace seedwood::editor {
namespace {

namespace fs = std::filesystem;

using test::TempDir;
using test::readAll;

TEST(AtomicFile, SaveReplacesTheFileAndLeavesNoTemporary) {
  TempDir dir;
  const std::string path = dir.file("out.json");
  std::string error;
  ASSERT_TRUE(saveTextFileAtomic(path, "first\n", &error)) << error;
  ASSERT_TRUE(saveTextFileAtomic(path, "second\n", &error)) << error;
  EXPECT_EQ(readAll(path), "second\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.str()), fs::directory_iterator{}), 1);
}

TEST(AtomicFile, SaveIntoAMissingDirectoryFailsWithAReason) {
  TempDir dir;
  const std::string path = dir.file("nowhere/out.json");
  std::string error;
  EXPECT_FALSE(saveTextFileAtomic(path, "x", &error));
  EXPECT_NE(error.find("No such file or directory"), std::string::npos) << error;
  EXPECT_FALSE(saveTextFileAtomic(path, "x", nullptr));
}

}  // namespace
}  // namespace seedwood::editor
