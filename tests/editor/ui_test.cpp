// The editor App driven without a window: an OSMesa context, ImGui with our OpenGL3 backend, and the
// App's own frame function. Document edits, undo, failed opens, saves and grabbing, as a designer does them.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "run_script.h"
#include "app/app.h"
#include "app/headless_host.h"
#include "forest/picking.h"
#include "io/forest_io.h"
#include "io/species_io.h"

namespace seedwood::editor {
namespace {

namespace fs = std::filesystem;

const std::string kGrove = std::string(SEEDWOOD_PRESETS_DIR) + "/forests/grove.json";

/// A small, cheap host on the grove: no shadows, thinned leaves (view settings only, not the document).
class EditorUi : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(seedwood_test::startHost(host, 960, 540));
    ASSERT_TRUE(openInApp(app(), kGrove)) << app().messages.modalText;
    frames(2);
  }
  App& app() { return host.app(); }
  void frames(int n, double dt = 1.0 / 60.0) {
    for (int i = 0; i < n; ++i) host.frame({}, dt);
  }
  HeadlessHost host;
};

fs::path tempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("seedwood_ui_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// A viewport pixel over a branch of depth ≥ 1, scanning outwards from the centre.
bool branchPixel(const App& app, glm::vec2& out) {
  const glm::vec2 size = app.view.viewportSize;
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 40; ++x) {
      // Whole pixels: ImGui floors the mouse position.
      const glm::vec2 o = app.view.viewportOrigin;
      const glm::vec2 px = glm::vec2(std::floor(o.x + size.x * (0.1f + 0.02f * x)), std::floor(o.y + size.y * (0.1f + 0.02f * y))) - o;
      const auto hit = core::pickBranch(app.scene.forest, core::cameraRay(app.view.camera, px.x, px.y, size.x, size.y));
      if (hit && app.scene.forest.skeleton(hit->tree).branches[hit->branch].depth >= 1) {
        out = px;
        return true;
      }
    }
  }
  return false;
}

TEST_F(EditorUi, OpensTheGroveAndDrawsIt) {
  EXPECT_EQ(app().document.forest.trees.size(), 12u);
  EXPECT_EQ(app().scene.forest.treeCount(), 12u);
  EXPECT_GT(app().scene.mesh.triangleCount(), 1000u);
  EXPECT_GT(app().view.viewportSize.x, 100.0f);
  EXPECT_FALSE(isDirty(app().document));
  EXPECT_FALSE(app().scene.lines.empty()) << "the wind disk is drawn as lines";
}

TEST_F(EditorUi, UndoRestoresTheExactPreviousDocument) {
  const core::ForestDesc before = app().document.forest;
  // One gesture: several frames of changes, then one commit (what a slider drag does).
  for (int i = 1; i <= 5; ++i) {
    app().document.forest.species[0].params.trunkLength = before.species[0].params.trunkLength + 0.2f * i;
    frames(1);
  }
  EXPECT_TRUE(app().history.undo.empty()) << "no step before the gesture ends";
  commitEdit(app());
  frames(1);
  const core::ForestDesc edited = app().document.forest;
  ASSERT_EQ(app().history.undo.size(), 1u) << "one drag, one undo step";
  EXPECT_TRUE(isDirty(app().document));

  undoEdit(app());
  frames(1);
  EXPECT_EQ(app().document.forest, before);
  EXPECT_EQ(app().scene.forest.desc().species[0].params, before.species[0].params) << "the scene follows undo";
  redoEdit(app());
  frames(1);
  EXPECT_EQ(app().document.forest, edited);
}

TEST_F(EditorUi, InvalidSpeciesIsNotRegeneratedAndShowsItsProblem) {
  const core::SpeciesParams valid = app().document.forest.species[0].params;
  app().document.forest.species[0].params.level[0].children = 80;  // out of range
  frames(1);
  ASSERT_FALSE(app().scene.problems[0].empty());
  EXPECT_EQ(app().scene.problems[0][0].pointer, "/levels/0/children");
  EXPECT_EQ(app().scene.forest.desc().species[0].params, valid) << "the forest keeps the last valid species";
}

TEST_F(EditorUi, FailedOpenKeepsTheDocumentAndExplainsWhy) {
  const fs::path dir = tempDir("bad_open");
  const fs::path bad = dir / "bad.json";
  std::ofstream(bad) << R"({"format": "seedwood.forest", "version": 1, "species": [], "trees": [{"species": "ghost", "seed": 1}]})";
  const core::ForestDesc before = app().document.forest;
  const std::string path = app().document.path;

  EXPECT_FALSE(openInApp(app(), bad.string()));
  frames(1);  // the modal draws
  EXPECT_EQ(app().document.forest, before);
  EXPECT_EQ(app().document.path, path);
  EXPECT_FALSE(app().messages.modalTitle.empty());
  EXPECT_NE(app().messages.modalText.find("bad.json"), std::string::npos) << app().messages.modalText;
  EXPECT_NE(app().messages.modalText.find("/trees/0"), std::string::npos) << app().messages.modalText;
}

TEST_F(EditorUi, SaveWritesTheForestAndTheEditedSpeciesFile) {
  const fs::path dir = tempDir("save");
  fs::create_directories(dir / "forests");
  fs::copy(fs::path(SEEDWOOD_PRESETS_DIR) / "species", dir / "species");
  fs::copy_file(kGrove, dir / "forests" / "grove.json");
  ASSERT_TRUE(openInApp(app(), (dir / "forests" / "grove.json").string()));
  frames(1);
  app().document.forest.species[0].params.trunkLength = 7.5f;
  commitEdit(app());

  const fs::path out = dir / "forests" / "edited.json";
  ASSERT_TRUE(saveFromApp(app(), out.string())) << app().messages.modalText;
  EXPECT_FALSE(isDirty(app().document));
  const auto oak = core::loadSpeciesFile((dir / "species" / "oak.json").string());
  ASSERT_TRUE(oak.ok());
  EXPECT_EQ(oak.value().trunkLength, 7.5f) << "species edits go to the species file";
  const auto reloaded = core::loadForestFile(out.string());
  ASSERT_TRUE(reloaded.ok()) << core::formatErrors(reloaded.errors());
  EXPECT_EQ(reloaded.value().trees, app().document.forest.trees);
  EXPECT_EQ(reloaded.value().species, app().document.forest.species);
}

TEST_F(EditorUi, GrabMakesRecordsForOneTreeThatVanishAfterRelease) {
  glm::vec2 px;
  ASSERT_TRUE(branchPixel(app(), px));
  ASSERT_TRUE(beginGrab(app(), px));
  const uint32_t tree = app().view.grab.tree.value;
  for (int i = 0; i < 20; ++i) {
    dragGrab(app(), px + glm::vec2(2.0f * i, -1.0f * i));
    frames(1);
  }
  const size_t records = app().scene.forest.physicalStore().size();
  EXPECT_GT(records, 0u);
  EXPECT_EQ(app().scene.forest.physicalStore().countTree(tree), records) << "physics only where grabbed";
  EXPECT_EQ(app().selection.kind, Selection::Kind::Tree);
  EXPECT_EQ(app().selection.index, tree);

  endGrab(app());
  int n = 0;
  for (; n < 1000 && app().scene.forest.physicalStore().size() > 0; ++n) frames(1, 0.1);
  EXPECT_EQ(app().scene.forest.physicalStore().size(), 0u) << "records freed after " << n << " frames";
  EXPECT_FALSE(app().scene.forest.grabbedTree().has_value());
}

TEST_F(EditorUi, StructuralEditsAreQueuedAndUndoable) {
  const size_t trees = app().document.forest.trees.size();
  app().actions.push_back({EditAction::Kind::AddTree, 1, 0, {}});
  frames(1);
  ASSERT_EQ(app().document.forest.trees.size(), trees + 1);
  EXPECT_EQ(app().scene.forest.treeCount(), trees + 1);
  EXPECT_EQ(app().selection.kind, Selection::Kind::Tree);
  app().actions.push_back({EditAction::Kind::Undo, 0, 0, {}});
  frames(1);
  EXPECT_EQ(app().document.forest.trees.size(), trees);
  EXPECT_EQ(app().selection.kind, Selection::Kind::None) << "selection clamped to the document";
}

}  // namespace
}  // namespace seedwood::editor

namespace seedwood::editor {
namespace {

TEST_F(EditorUi, CtrlDragInTheViewportGrabsAndReleaseLetsGo) {
  app().clock.playing = false;  // the wind holds still, so the branch stays under the cursor until the press
  frames(1);
  glm::vec2 px;
  ASSERT_TRUE(branchPixel(app(), px));
  const glm::vec2 screen = app().view.viewportOrigin + px;
  HeadlessInput in;
  in.mouse = screen;
  in.ctrl = true;
  host.frame(in);  // hover
  in.buttons[0] = true;
  for (int i = 0; i < 10; ++i) {
    in.mouse = screen + glm::vec2(3.0f * i, -2.0f * i);
    host.frame(in);
  }
  ASSERT_TRUE(app().view.grab.active) << "at " << px.x << "," << px.y << " orbiting " << app().view.orbiting
                                      << " status " << app().messages.status;
  EXPECT_TRUE(app().scene.forest.grabbedTree().has_value());
  EXPECT_GT(app().scene.forest.physicalStore().size(), 0u);
  EXPECT_EQ(app().view.camera, app().document.forest.camera) << "a grab does not orbit";
  in.buttons[0] = false;
  host.frame(in);
  EXPECT_FALSE(app().view.grab.active);
  EXPECT_FALSE(app().scene.forest.grabbedTree().has_value());
}

TEST_F(EditorUi, DraggingATreeOnTheMapIsOneUndoStep) {
  const core::ForestDesc before = app().document.forest;
  const glm::vec2 start = widgets::mapToScreen(app().view.map, glm::vec2(before.trees[5].transform.position));
  HeadlessInput in;
  in.mouse = start;
  host.frame(in);
  in.buttons[0] = true;
  for (int i = 0; i <= 8; ++i) {
    in.mouse = start + glm::vec2(4.0f * i, 2.0f * i);
    host.frame(in);
  }
  in.buttons[0] = false;
  host.frame(in);
  EXPECT_EQ(app().selection.kind, Selection::Kind::Tree);
  EXPECT_EQ(app().selection.index, 5u);
  EXPECT_GT(app().document.forest.trees[5].transform.position.x, before.trees[5].transform.position.x);
  EXPECT_EQ(app().scene.forest.desc().trees[5], app().document.forest.trees[5]) << "the scene follows";
  ASSERT_EQ(app().history.undo.size(), 1u) << "one drag, one undo step";
  undoEdit(app());
  EXPECT_EQ(app().document.forest, before);
}

TEST_F(EditorUi, LeavingWithUnsavedChangesAsksFirst) {
  requestLeave(app(), {EditAction::Kind::Quit, 0, 0, {}});
  frames(1);
  EXPECT_TRUE(app().quit) << "nothing to lose: quits at once";
  app().quit = false;

  app().document.forest.trees[0].seed += 1;
  commitEdit(app());
  requestLeave(app(), {EditAction::Kind::Quit, 0, 0, {}});
  frames(2);
  EXPECT_FALSE(app().quit);
  ASSERT_TRUE(app().messages.confirmDiscard.has_value()) << "the unsaved-changes modal is open";
}

TEST_F(EditorUi, SavingRefusesDuplicateSpeciesIds) {
  app().document.forest.species[1].id = app().document.forest.species[0].id;
  const fs::path out = tempDir("dup") / "dup.json";
  EXPECT_FALSE(saveFromApp(app(), out.string()));
  EXPECT_FALSE(fs::exists(out));
  EXPECT_NE(app().messages.modalText.find("used twice"), std::string::npos) << app().messages.modalText;
}

}  // namespace
TEST_F(EditorUi, LevelsOfDetailHoldTheViewportToItsBudgetAndKeepTheFoliage) {
  const size_t full = app().scene.mesh.triangleCount();
  const size_t fullLeaves = app().scene.mesh.leaves.indices.size() / 3;
  ASSERT_GT(full, 60000u);
  app().view.lod.enabled = true;
  app().view.lod.gpuPath = false;  // the CPU mesh is inspected below
  app().view.lod.triangleBudget = 30000;
  frames(6);
  const core::Mesh& m = app().scene.mesh;
  EXPECT_NEAR(static_cast<double>(m.triangleCount()), 30000.0, 3000.0) << "within 10 % of the budget";
  EXPECT_GT(m.leaves.indices.size() / 3, fullLeaves / 40) << "far twigs go, their leaves stay";
  app().view.lod.enabled = false;
  frames(1);
  EXPECT_EQ(app().scene.mesh.triangleCount(), full) << "back to every tree at the panel's detail";
}

}  // namespace seedwood::editor
