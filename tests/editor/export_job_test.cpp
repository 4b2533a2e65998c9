// Exports off the UI thread (editor/app/export_job.h): the frames go on with a progress bar while an export
// runs, Cancel stops it, and a cancelled export leaves no file, whatever the exporter (seed pack, glTF).
#include <atomic>
#include <filesystem>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "../core/temp_dir.h"
#include "run_script.h"
#include "app/app.h"
#include "app/export_job.h"
#include "app/export_pack.h"
#include "app/file_browser.h"
#include "app/headless_host.h"
#include "app/script/item_registry.h"
#include "app/script/script_runner.h"
#include "export/export_gltf_window.h"
#include "io/forest_io.h"
#include "io/seed_pack.h"

namespace seedwood::editor {
namespace {

namespace fs = std::filesystem;

const fs::path kPresets = SEEDWOOD_PRESETS_DIR;

size_t filesIn(const std::string& dir) {
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.is_regular_file() ? 1 : 0;
  return n;
}

class ExportJobUi : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(seedwood_test::startHost(host, 800, 450));
    ASSERT_TRUE(openInApp(app(), (kPresets / "forests" / "grove.json").string())) << app().messages.modalText;
  }
  App& app() { return host.app(); }
  std::string run(const std::string& steps) { return seedwood_test::runScript(host, steps); }
  test::TempDir dir;
  HeadlessHost host;
};

TEST_F(ExportJobUi, FramesGoOnWithTheProgressShownAndCancelStopsTheExport) {
  // An export that reports half done and then waits to be cancelled: it cannot finish on its own, so
  // every frame below is drawn while it runs.
  std::atomic<bool> reported{false};
  ASSERT_TRUE(startExport(app(), std::make_unique<ExportJob>("test", dir.file("never.bin"), [&](const ExportJob::Progress& p) {
    ExportResult r;
    reported = true;
    while (p(0.5f)) std::this_thread::yield();
    r.message = "stopped";
    return r;
  })));
  while (!reported) std::this_thread::yield();
  const double timeBefore = app().clock.time;
  app().clock.playing = true;
  const std::string error = run(R"([
    {"wait_frames": 3},
    {"expect": "/editor/exporting", "equals": true},
    {"expect": "/editor/exportProgress", "equals": 0.5},
    {"expect": "/editor/status", "contains": "Exporting"},
    {"set": "/trees/0/seed", "value": 77},
    {"expect": "/trees/0/seed", "equals": 77},
    {"click": "Cancel##export"},
    {"wait_frames": 3},
    {"expect": "/editor/exporting", "equals": false},
    {"expect": "/editor/status", "contains": "Export cancelled: nothing written"}
  ])");
  EXPECT_EQ(error, "") << "the UI kept drawing, editing and answering while the export ran";
  EXPECT_GT(app().clock.time, timeBefore) << "the animation went on";
  EXPECT_FALSE(fs::exists(dir.file("never.bin")));
  EXPECT_TRUE(app().messages.modalTitle.empty()) << "a cancel is not a failure";
}

TEST_F(ExportJobUi, ASecondExportWaitsForTheFirst) {
  ASSERT_TRUE(startExport(app(), std::make_unique<ExportJob>("test", dir.file("a.bin"), [](const ExportJob::Progress& p) {
    while (p(0.1f)) std::this_thread::yield();
    return ExportResult{};
  })));
  EXPECT_FALSE(startExport(app(), std::make_unique<ExportJob>("test", dir.file("b.bin"), [](const ExportJob::Progress&) {
    return ExportResult{true, false, {}, "done"};
  })));
  EXPECT_NE(app().messages.status.find("An export is running"), std::string::npos);
  EXPECT_EQ(app().exporting->path(), dir.file("a.bin"));
  app().exporting->cancel();
}

TEST_F(ExportJobUi, QuitWhileAnExportRunsQuitsOnceTheFileIsWrittenNotBefore) {
  // Quitting used to cancel the export (shutdownApp joins it): the file the designer asked for was lost.
  std::atomic<bool> release{false};
  const std::string target = dir.file("late.bin");
  ASSERT_TRUE(startExport(app(), std::make_unique<ExportJob>("test", target, [&](const ExportJob::Progress& p) {
    while (!release && p(0.5f)) std::this_thread::yield();
    dir.write("late.bin", "written");
    return ExportResult{true, false, {}, "Exported " + target};
  })));
  requestLeave(app(), {EditAction::Kind::Quit, 0, 0, {}});
  for (int i = 0; i < 3; ++i) host.frame();
  EXPECT_FALSE(app().quit) << "the export is still running";
  ASSERT_TRUE(app().exporting);
  EXPECT_TRUE(app().quitAfterExport);
  EXPECT_NE(app().messages.status.find("Quitting once " + target), std::string::npos) << app().messages.status;
  EXPECT_NE(findItem("Don't quit##export"), nullptr) << "the export window says it will quit, and offers not to";
  release = true;
  for (int i = 0; i < 2000 && app().exporting; ++i) host.frame();
  EXPECT_TRUE(app().quit);
  EXPECT_TRUE(fs::exists(target));
}

TEST_F(ExportJobUi, DontQuitKeepsTheEditorOpenAndAFailedExportIsShownInsteadOfQuitting) {
  // Don't quit, then the export succeeds: the editor stays. Quit kept, then the export fails: the editor stays
  // and shows why (the designer has no file).
  for (const bool dontQuit : {true, false}) {
    std::atomic<bool> release{false};
    ASSERT_TRUE(startExport(app(), std::make_unique<ExportJob>("test", dir.file("x.bin"), [&](const ExportJob::Progress& p) {
      while (!release && p(0.5f)) std::this_thread::yield();
      return dontQuit ? ExportResult{true, false, {}, "Exported x.bin"} : ExportResult{false, false, {}, "Export failed: disk full"};
    })));
    requestLeave(app(), {EditAction::Kind::Quit, 0, 0, {}});
    ASSERT_EQ(run(R"([{"wait_frames": 2}])"), "");
    if (dontQuit) {
      ASSERT_EQ(run(R"([{"click": "Don't quit##export"}, {"wait_frames": 1}])"), "");
    }
    app().quit = false;  // a script that ends quits (docs/scripting.md): not the export's doing
    EXPECT_EQ(app().quitAfterExport, !dontQuit);
    release = true;
    for (int i = 0; i < 2000 && app().exporting; ++i) host.frame();
    EXPECT_FALSE(app().quit) << dontQuit;
    EXPECT_EQ(app().messages.modalTitle, dontQuit ? "" : "Export failed");
  }
}

TEST_F(ExportJobUi, ASeedPackChosenInTheBrowserIsWrittenInTheBackground) {
  exportSeedPackFromMenu(app());
  EXPECT_EQ(app().view.fileDialog.purpose, FileBrowserPurpose::ExportPack);
  EXPECT_EQ(app().view.fileDialog.filter, FileFilter::SeedPacks);
  const std::string target = dir.file("level.swpack");
  const std::string error = run(R"([
    {"wait_frames": 2},
    {"expect": "/editor/browserPath", "contains": "grove.swpack"},
    {"click": "##path"}, {"key": "ctrl+a"}, {"type": ")" + target + R"("},
    {"click": "Choose"},
    {"wait_frames": 1}
  ])");
  ASSERT_EQ(error, "");
  for (int i = 0; i < 2000 && app().exporting; ++i) host.frame();
  ASSERT_FALSE(app().exporting);
  EXPECT_NE(app().messages.status.find("Exported " + target), std::string::npos) << app().messages.status;
  const auto pack = core::loadPackFile(target);
  ASSERT_TRUE(pack) << core::formatErrors(pack.errors());
  EXPECT_EQ(pack.value().trees.size(), app().document.forest.trees.size());
}

TEST_F(ExportJobUi, TheGltfWindowExportsInTheBackgroundWithTheProgressWindowShown) {
  const std::string target = dir.file("grove.glb");
  openExportGltfWindow(app());
  setExportGltfPath(target);
  bool progressShown = false;
  const std::string error = run(R"([{"wait_frames": 2}, {"click": "Export##gltf"}])");
  ASSERT_EQ(error, "");
  int frames = 0;
  do {  // the first frame reads the items of the frame that started it
    host.frame();
    progressShown = progressShown || findItem("##export-progress") != nullptr;
  } while (app().exporting && ++frames < 5000);
  ASSERT_FALSE(app().exporting);
  EXPECT_TRUE(progressShown) << "the frame that started the export drew its progress bar";
  EXPECT_NE(app().messages.status.find("Exported " + target), std::string::npos) << app().messages.status;
  EXPECT_TRUE(fs::exists(target));
  EXPECT_GT(fs::file_size(target), 1000u);
}

TEST(ExportCancel, ACancelledGltfExportLeavesNoFileAndNoTemporaryOne) {
  test::TempDir dir;
  const auto forest = core::loadForestFile((kPresets / "forests" / "grove.json").string());
  ASSERT_TRUE(forest);
  const std::string target = dir.file("grove.glb");
  for (const int stopAt : {1, 3, 12}) {  // the first report, a few trees in, the last tree
    int calls = 0;
    const ExportJob::Work work = gltfExportWork(forest.value(), GltfExportOptions{}, target);
    const ExportResult r = work([&](float) { return ++calls < stopAt; });
    EXPECT_FALSE(r.ok) << stopAt;
    EXPECT_TRUE(r.cancelled) << stopAt;
    EXPECT_EQ(calls, stopAt) << "stops at the report that saw the cancel";
    EXPECT_FALSE(fs::exists(target)) << stopAt;
    EXPECT_EQ(filesIn(dir.str()), 0u) << "no temporary file either";
  }
  // Not cancelled, the same work writes the file.
  const ExportResult done = gltfExportWork(forest.value(), GltfExportOptions{}, target)([](float) { return true; });
  EXPECT_TRUE(done.ok) << done.message;
  EXPECT_TRUE(fs::exists(target));
}

TEST(ExportCancel, ACancelledSeedPackExportLeavesNoFileAndAPreviousOneUntouched) {
  test::TempDir dir;
  const auto forest = core::loadForestFile((kPresets / "forests" / "grove.json").string());
  ASSERT_TRUE(forest);
  const std::string target = dir.file("grove.swpack");
  for (const int stopAt : {1, 2}) {  // before the pack is made, once made but not written
    int calls = 0;
    const ExportResult r = exportSeedPack(forest.value(), target, [&](float) { return ++calls < stopAt; });
    EXPECT_TRUE(r.cancelled);
    EXPECT_FALSE(fs::exists(target));
    EXPECT_EQ(filesIn(dir.str()), 0u);
  }
  dir.write("grove.swpack", "previous");
  const ExportResult r = exportSeedPack(forest.value(), target, [](float f) { return f < 0.5f; });
  EXPECT_TRUE(r.cancelled);
  EXPECT_EQ(fs::file_size(target), 8u) << "the previous file is left as it was";
  EXPECT_EQ(filesIn(dir.str()), 1u);
}

}  // namespace
}  // namespace seedwood::editor
