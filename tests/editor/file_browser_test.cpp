// The file browser of File > Open, Save As and the export destinations (editor/app/file_browser.h): the
// listing told apart by content, the filters, unreadable entries, and the dialog driven by scripts and keys
// in the headless editor.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../core/temp_dir.h"
#include "run_script.h"
#include "app/app.h"
#include "app/file_browser.h"
#include "app/headless_host.h"
#include "app/script/item_registry.h"
#include "app/script/script_runner.h"
#include "app/thumbnail_renderer.h"
#include "io/forest_io.h"
#include "io/load_scene.h"
#include "io/seed_pack.h"
#include "io/species_io.h"

namespace seedwood::editor {
namespace {

namespace fs = std::filesystem;

const fs::path kPresets = SEEDWOOD_PRESETS_DIR;

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A folder of every kind: species/ (the presets, one of them broken to repair), forests/ (the grove, a
/// forest without winds), a seed pack, a file that is not JSON, one of another format, a text file, a hidden
/// file and a glTF.
void fillFolder(const test::TempDir& dir) {
  fs::copy(kPresets / "species", dir.file("species"));
  std::string oak = readAll(kPresets / "species" / "oak.json");
  oak.replace(oak.find("\"length\": 3.6"), 13, "\"length\": -4");
  dir.write("species/broken_oak.json", oak);
  fs::create_directories(dir.file("forests"));
  fs::copy_file(kPresets / "forests" / "grove.json", dir.file("forests/grove.json"));
  core::ForestDesc still = core::loadForestFile(dir.file("forests/grove.json")).value();
  still.winds.clear();
  still.globalWind.enabled = false;
  still.trees.resize(2);
  std::string error;
  const std::string stillText = core::writeForest(still);
  dir.write("forests/still.json", stillText);
  const std::vector<std::byte> pack = core::writePack(core::loadForestFile(dir.file("forests/grove.json")).value());
  dir.write("grove.swpack", std::string(reinterpret_cast<const char*>(pack.data()), pack.size()));
  dir.write("junk.json", "this is not json");
  dir.write("other.json", R"({"format": "something.else", "version": 1})");
  dir.write("notes.txt", "not listed");
  dir.write(".hidden.json", "{}");
  dir.write("tree.glb", "glTF");
}

std::vector<std::string> names(const std::vector<FileEntry>& entries) {
  std::vector<std::string> out;
  for (const FileEntry& e : entries) out.push_back(e.name);
  return out;
}

const FileEntry& entry(const std::vector<FileEntry>& entries, const std::string& name) {
  static const FileEntry none;
  for (const FileEntry& e : entries) {
    if (e.name == name) return e;
  }
  ADD_FAILURE() << name << " not listed";
  return none;
}

TEST(FileBrowser, ListsFoldersFirstThenTheFilesToldApartByTheirContent) {
  test::TempDir dir;
  fillFolder(dir);
  std::vector<FileEntry> all;
  std::string error;
  ASSERT_TRUE(listFolder(dir.str(), FileFilter::All, &all, &error)) << error;
  EXPECT_EQ(names(all), (std::vector<std::string>{"forests", "species", "grove.swpack", "junk.json", "other.json"}))
      << "folders first; hidden, text and glTF files left out";
  EXPECT_EQ(entry(all, "forests").kind, FileKind::Folder);
  const FileEntry& pack = entry(all, "grove.swpack");
  EXPECT_EQ(pack.kind, FileKind::Pack);
  EXPECT_EQ(pack.trees, 12u);

  std::vector<FileEntry> forests;
  ASSERT_TRUE(listFolder(dir.file("forests"), FileFilter::All, &forests, &error)) << error;
  const FileEntry& grove = entry(forests, "grove.json");
  EXPECT_EQ(grove.kind, FileKind::Forest);
  EXPECT_EQ(grove.trees, 12u);
  EXPECT_EQ(grove.species, 6u);
  EXPECT_EQ(grove.winds, 1u);
  EXPECT_EQ(entry(forests, "still.json").winds, 0u);

  std::vector<FileEntry> species;
  ASSERT_TRUE(listFolder(dir.file("species"), FileFilter::All, &species, &error)) << error;
  EXPECT_EQ(entry(species, "oak.json").kind, FileKind::Species);
  const FileEntry& broken = entry(species, "broken_oak.json");
  EXPECT_EQ(broken.kind, FileKind::Species) << "a file with values out of range opens for repair";
  EXPECT_EQ(broken.repairs, 1u);
  EXPECT_NE(entry(species, "oak.json").previewKey, broken.previewKey);
}

TEST(FileBrowser, FiltersKeepTheirKindAndUnreadableFilesOfTheirExtension) {
  test::TempDir dir;
  fillFolder(dir);
  std::string error;
  std::vector<FileEntry> e;
  ASSERT_TRUE(listFolder(dir.file("forests"), FileFilter::WindSetups, &e, &error));
  EXPECT_EQ(names(e), std::vector<std::string>{"grove.json"}) << "a wind setup is a forest that holds winds";
  ASSERT_TRUE(listFolder(dir.file("forests"), FileFilter::Forests, &e, &error));
  EXPECT_EQ(names(e), (std::vector<std::string>{"grove.json", "still.json"}));
  ASSERT_TRUE(listFolder(dir.file("forests"), FileFilter::Species, &e, &error));
  EXPECT_TRUE(e.empty());
  ASSERT_TRUE(listFolder(dir.str(), FileFilter::SeedPacks, &e, &error));
  EXPECT_EQ(names(e), (std::vector<std::string>{"forests", "species", "grove.swpack"}));
  ASSERT_TRUE(listFolder(dir.str(), FileFilter::Species, &e, &error));
  EXPECT_EQ(names(e), (std::vector<std::string>{"forests", "species", "junk.json", "other.json"}))
      << "a JSON file that does not open is shown under the JSON kinds, with its error";
  ASSERT_TRUE(listFolder(dir.str(), FileFilter::Gltf, &e, &error));
  EXPECT_EQ(names(e), (std::vector<std::string>{"forests", "species", "tree.glb"}));
  ASSERT_TRUE(listFolder(dir.file("species"), FileFilter::Species, &e, &error));
  EXPECT_EQ(e.size(), 7u) << "six presets and the broken oak";
}

TEST(FileBrowser, AnUnreadableFileSaysWhyAndAnUnreadableFolderSaysSo) {
  test::TempDir dir;
  fillFolder(dir);
  std::string error;
  std::vector<FileEntry> e;
  ASSERT_TRUE(listFolder(dir.str(), FileFilter::All, &e, &error));
  const FileEntry& junk = entry(e, "junk.json");
  EXPECT_EQ(junk.kind, FileKind::Unreadable);
  EXPECT_NE(junk.error.find("junk.json"), std::string::npos) << junk.error;
  const FileEntry& other = entry(e, "other.json");
  EXPECT_EQ(other.kind, FileKind::Unreadable);
  EXPECT_NE(other.error.find("/format"), std::string::npos) << other.error;

  EXPECT_FALSE(listFolder(dir.file("no such folder"), FileFilter::All, &e, &error));
  EXPECT_TRUE(e.empty());
  EXPECT_NE(error.find("no such folder"), std::string::npos) << error;
  EXPECT_NE(error.find("cannot read the folder"), std::string::npos) << error;
}

class FileBrowserUi : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(seedwood_test::startHost(host, 1280, 720));
    fillFolder(dir);
    ASSERT_TRUE(openInApp(app(), dir.file("forests/grove.json"))) << app().messages.modalText;
  }
  App& app() { return host.app(); }
  std::string run(const std::string& steps) { return seedwood_test::runScript(host, steps); }
  test::TempDir dir;
  HeadlessHost host;
};

TEST_F(FileBrowserUi, AScriptGoesUpIntoAFolderFiltersAndOpensAFile) {
  const std::string error = run(R"([
    {"key": "ctrl+o"},
    {"wait_frames": 2},
    {"expect": "/editor/browser", "contains": "forests"},
    {"click": "Up"},
    {"wait_frames": 1},
    {"click": "species/"},
    {"click": "Open/Open"},
    {"wait_frames": 1},
    {"expect": "/editor/browser", "contains": "species"},
    {"expect": "/editor/browserEntries", "equals": 7},
    {"click": "Up"},
    {"click": "Seed packs##filter"},
    {"wait_frames": 1},
    {"expect": "/editor/browserEntries", "equals": 3},
    {"click": "grove.swpack"},
    {"expect": "/editor/browserPath", "contains": "grove.swpack"},
    {"click": "All##filter"},
    {"click": "species/"},
    {"click": "Open/Open"},
    {"click": "birch.json"},
    {"click": "Open/Open"},
    {"wait_frames": 2},
    {"expect": "/editor/path", "contains": "species/birch.json"},
    {"expect": "/editor/kind", "equals": "species"},
    {"expect": "/editor/browser", "equals": ""},
    {"quit": true}
  ])");
  EXPECT_EQ(error, "");
}

TEST_F(FileBrowserUi, InTheWindowAFolderIsReadOffTheUiThreadAndAScanLeftBehindIsStopped) {
  // Listing reads every species, forest and pack file it shows: the window (App::backgroundOpen) reads them on a
  // worker, the list empty and "Reading the folder..." meanwhile; going elsewhere stops the listing left behind.
  app().backgroundOpen = true;
  std::vector<FileEntry> expected;
  std::string error;
  ASSERT_TRUE(listFolder(dir.file("species"), FileFilter::All, &expected, &error)) << error;
  openFileBrowser(app(), FileBrowserPurpose::Open, dir.file("forests/grove.json"));
  host.frame();
  browseFolder(app(), dir.file("forests"));
  browseFolder(app(), dir.file("species"));  // the forests' listing is left behind
  const FileDialog& d = app().view.fileDialog;
  ASSERT_NE(d.scan, nullptr) << "read on a worker";
  EXPECT_TRUE(d.entries.empty());
  int n = 0;
  while (d.scan != nullptr && n < 2000) {
    host.frame();
    ++n;
  }
  ASSERT_EQ(d.scan, nullptr) << "the listing was taken";
  EXPECT_EQ(names(d.entries), names(expected)) << "the species folder, as listFolder lists it on the UI thread";
  for (const FileEntry& e : expected) {
    EXPECT_EQ(entry(d.entries, e.name).kind, e.kind) << e.name;
    EXPECT_EQ(entry(d.entries, e.name).error, e.error) << e.name;
  }
  EXPECT_TRUE(d.folderError.empty());
  browseFolder(app(), dir.file("no such folder"));
  while (d.scan != nullptr && n < 4000) {
    host.frame();
    ++n;
  }
  EXPECT_TRUE(d.entries.empty());
  EXPECT_NE(d.folderError.find("cannot read the folder"), std::string::npos) << d.folderError;
}

TEST(FileBrowser, AListingAskedToStopEndsBeforeReadingTheNextFile) {
  test::TempDir dir;
  fillFolder(dir);
  std::vector<FileEntry> e;
  std::string error;
  int asked = 0;
  EXPECT_FALSE(listFolder(dir.file("species"), FileFilter::All, &e, &error, [&] { return ++asked > 2; }));
  EXPECT_EQ(asked, 3) << "asked before each file, stopped at the third";
  EXPECT_TRUE(error.empty()) << "stopping is no error";
}

TEST_F(FileBrowserUi, TheKeyboardMovesTheSelectionEntersFoldersAndOpens) {
  const std::string error = run(R"([
    {"key": "ctrl+o"},
    {"wait_frames": 2},
    {"key": "backspace"},
    {"expect": "/editor/browser", "contains": "forests"},
    {"key": "alt+up"},
    {"wait_frames": 1},
    {"expect": "/editor/browserEntries", "equals": 5},
    {"key": "down"},
    {"expect": "/editor/browserPath", "contains": "forests"},
    {"key": "down"},
    {"expect": "/editor/browserPath", "contains": "species"},
    {"key": "enter"},
    {"wait_frames": 1},
    {"expect": "/editor/browserEntries", "equals": 7},
    {"key": "down"},
    {"key": "down"},
    {"expect": "/editor/browserPath", "contains": "broken_oak.json"},
    {"key": "enter"},
    {"wait_frames": 2},
    {"expect": "/editor/path", "contains": "broken_oak.json"},
    {"expect": "/editor/repairs", "equals": 1},
    {"quit": true}
  ])");
  EXPECT_EQ(error, "") << "backspace in the focused path field edits it; the arrows and Alt+Up do not";
}

TEST_F(FileBrowserUi, EscCancelsAndTypingAPathOpensIt) {
  std::string error = run(R"([{"key": "ctrl+o"}, {"wait_frames": 2}, {"key": "escape"}, {"wait_frames": 1},
                              {"expect": "/editor/browser", "equals": ""}])");
  EXPECT_EQ(error, "");
  EXPECT_EQ(app().document.path, dir.file("forests/grove.json"));
  error = run(R"([{"key": "ctrl+o"}, {"wait_frames": 2}, {"click": "##folder"}, {"key": "ctrl+a"},
                  {"type": ")" + dir.file("species") + R"("}, {"key": "enter"}, {"wait_frames": 1},
                  {"expect": "/editor/browserEntries", "equals": 7},
                  {"click": "Open/##path"}, {"key": "ctrl+a"}, {"type": "pine.json"}, {"key": "enter"}, {"wait_frames": 2},
                  {"expect": "/editor/path", "contains": "species/pine.json"}])");
  EXPECT_EQ(error, "") << "a bare name typed is in the folder shown";
}

TEST_F(FileBrowserUi, ASelectedSpeciesShowsItsThumbnailAndAnUnreadableFileItsError) {
  const std::string error = run(R"([{"key": "ctrl+o"}, {"wait_frames": 2}, {"click": "Up"}, {"click": "species/"},
                                    {"click": "Open/Open"}, {"click": "oak.json"}, {"wait_frames": 1}])");
  ASSERT_EQ(error, "");
  const FileDialog& d = app().view.fileDialog;
  ASSERT_GE(d.selected, 0);
  const uint64_t key = d.entries[static_cast<size_t>(d.selected)].previewKey;
  ThumbnailRenderer& thumbs = *app().view.authoring.gallery.thumbnails;
  int frames = 0;
  for (; frames < 2000 && thumbs.texture(key) == 0; ++frames) host.frame();  // made on a worker, drawn when ready
  ASSERT_NE(thumbs.texture(key), 0u);
  const std::vector<uint8_t> rgba = thumbs.readRgba(key);
  size_t differing = 0;  // a tree over the sky: many pixels unlike the first
  for (size_t i = 0; i + 3 < rgba.size(); i += 4) differing += (rgba[i] != rgba[0] || rgba[i + 1] != rgba[1]) ? 1 : 0;
  EXPECT_GT(differing, rgba.size() / 4 / 10);
  EXPECT_NE(findItem("##preview"), nullptr);

  ASSERT_EQ(run(R"([{"click": "Up"}, {"click": "junk.json"}, {"wait_frames": 1}])"), "");
  EXPECT_NE(findItem("##preview-error"), nullptr) << "the reason is shown instead of a picture";
  EXPECT_EQ(findItem("##preview"), nullptr);
  ASSERT_EQ(run(R"([{"click": "Open/Open"}, {"wait_frames": 1}])"), "");
  EXPECT_EQ(app().document.path, dir.file("forests/grove.json")) << "an unreadable file leaves the document";
  EXPECT_NE(app().messages.modalTitle.find("Could not open"), std::string::npos);
}

TEST_F(FileBrowserUi, SaveAsWritesIntoTheFolderBrowsedWithTheNameTyped) {
  const std::string error = run(R"([{"key": "ctrl+shift+s"}, {"wait_frames": 2},
    {"expect": "/editor/browserPath", "contains": "grove.json"},
    {"click": "Up"},
    {"expect": "/editor/browserPath", "contains": "grove.json"},
    {"click": "##path"}, {"key": "ctrl+a"}, {"type": "copy.json"}, {"click": "Save forest as/Save"}, {"wait_frames": 2}])");
  EXPECT_EQ(error, "");
  EXPECT_EQ(app().document.path, dir.file("copy.json")) << app().messages.status;
  EXPECT_TRUE(fs::exists(dir.file("copy.json")));
  EXPECT_TRUE(core::loadSceneFile(dir.file("copy.json")));
}

}  // namespace
}  // namespace seedwood::editor
