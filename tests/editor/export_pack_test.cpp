// File > Export Seed Pack (editor/app/export_pack.h): the pack next to the document holds exactly
// the document's forest, and the status line gives its size; a pack opens as a document and saves
// back as the same pack.
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include <gtest/gtest.h>

#include "app/document.h"
#include "app/export_pack.h"
#include "io/seed_pack.h"

namespace seedwood::editor {

TEST(ExportPack, WritesTheDocumentsForestNextToItWithItsSize) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("seedwood-export-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "forests");
  fs::copy(std::string(SEEDWOOD_PRESETS_DIR) + "/species", dir / "species");
  fs::copy_file(std::string(SEEDWOOD_PRESETS_DIR) + "/forests/grove.json", dir / "forests" / "grove.json");

  auto doc = openDocument((dir / "forests" / "grove.json").string());
  ASSERT_TRUE(doc) << core::formatErrors(doc.errors());
  EXPECT_EQ(seedPackPathFor(doc.value().path), (dir / "forests" / "grove.swpack").string());
  EXPECT_EQ(seedPackPathFor(""), "forest.swpack");

  const ExportResult r = exportSeedPack(doc.value());
  ASSERT_TRUE(r.ok) << r.message;
  const std::vector<std::byte> expected = core::writePack(doc.value().forest);
  EXPECT_EQ(fs::file_size(r.path), expected.size());
  EXPECT_NE(r.message.find(std::to_string(expected.size()) + " bytes"), std::string::npos) << r.message;

  // The pack opens as a document with the same trees, and Save writes the same pack again.
  auto packDoc = openDocument(r.path);
  ASSERT_TRUE(packDoc) << core::formatErrors(packDoc.errors());
  EXPECT_EQ(packDoc.value().kind, core::DocumentKind::Pack);
  EXPECT_EQ(packDoc.value().forest.trees, doc.value().forest.trees);
  fs::create_directories(dir / "out");
  const std::string again = (dir / "out" / "again.swpack").string();
  std::string error;
  ASSERT_TRUE(saveDocument(packDoc.value(), again, &error)) << error;
  EXPECT_EQ(fs::file_size(again), expected.size());
  // Saving a pack writes the pack alone (no species files beside it).
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "out"), fs::directory_iterator{}), 1);

  Document inMissingDir = doc.value();
  inMissingDir.path = (dir / "nowhere" / "x.json").string();
  const ExportResult failed = exportSeedPack(inMissingDir);
  EXPECT_FALSE(failed.ok);
  EXPECT_NE(failed.message.find("Export failed"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace seedwood::editor
