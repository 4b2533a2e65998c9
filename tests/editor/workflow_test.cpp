// Documents that never lose work: the save paths of species and forest documents, shared species
// files and "Save first" resuming what asked, driven through the headless editor.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "run_command.h"
#include "run_script.h"
#include <stb/stb_image.h>

#include "app/app.h"
#include "app/autosave.h"
#include "app/headless_host.h"
#include "app/help_menu.h"
#include "app/recent_files.h"
#include "app/script/item_registry.h"
#include "app/shortcuts.h"
#include "platform/process_identity.h"
#include "version.h"
#include "app/script/script_runner.h"
#include "io/forest_io.h"
#include "lod/lod_view.h"
#include "skeleton/skeleton.h"
#include "io/species_io.h"
#include "render/image_io.h"

namespace seedwood::editor {
namespace {

namespace fs = std::filesystem;

const fs::path kPresets = SEEDWOOD_PRESETS_DIR;

fs::path tempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("seedwood_workflow_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A preset-like folder: species/ (a copy of the presets) and forests/grove.json.
fs::path presetCopy(const std::string& name) {
  const fs::path dir = tempDir(name);
  fs::copy(kPresets / "species", dir / "species");
  fs::create_directories(dir / "forests");
  fs::copy_file(kPresets / "forests" / "grove.json", dir / "forests" / "grove.json");
  return dir;
}

class Workflow : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(seedwood_test::startHost(host, 800, 450));
  }
  App& app() { return host.app(); }
  void frames(int n) {
    for (int i = 0; i < n; ++i) host.frame();
  }
  void queue(EditAction::Kind kind, uint32_t index = 0, std::string path = {}) {
    app().actions.push_back(EditAction{kind, index, 0, std::move(path)});
  }
  HeadlessHost host;
};

TEST_F(Workflow, SpeciesDocumentThatGainedATreeAndAWindAsksAndSavesAsAForest) {
  const fs::path dir = presetCopy("species_to_forest");
  const fs::path oak = dir / "species" / "oak.json";
  const std::string oakBytes = readAll(oak);
  ASSERT_TRUE(openInApp(app(), oak.string())) << app().messages.modalText;
  ASSERT_EQ(app().document.kind, core::DocumentKind::Species);
  queue(EditAction::Kind::AddTree, 0);
  queue(EditAction::Kind::AddWind);
  frames(1);
  ASSERT_EQ(app().document.forest.trees.size(), 2u);
  ASSERT_EQ(app().document.forest.winds.size(), 1u);

  // Ctrl+S: nothing is written and marked clean; the save asks, naming what a species file would drop.
  EXPECT_FALSE(saveFromApp(app(), ""));
  ASSERT_TRUE(app().messages.savePrompt.has_value());
  EXPECT_TRUE(app().messages.savePrompt->aboutDrops);
  const std::vector<std::string>& dropped = app().messages.savePrompt->plan.dropped;
  ASSERT_GE(dropped.size(), 2u);
  EXPECT_EQ(dropped[0], "2 trees");
  EXPECT_EQ(dropped[1], "1 wind");
  EXPECT_TRUE(isDirty(app().document));
  EXPECT_EQ(readAll(oak), oakBytes) << "the species file is untouched while the save asks";
  frames(1);  // the prompt draws

  answerSavePrompt(app(), SaveAnswer::SaveAsForest);
  EXPECT_TRUE(app().view.fileDialog.requested);
  EXPECT_TRUE(app().view.fileDialog.asForest);
  EXPECT_EQ(fs::path(app().view.fileDialog.path).filename(), "oak.forest.json");
  app().view.fileDialog.requested = false;
  const fs::path forest = dir / "forests" / "oak_grove.json";
  queue(EditAction::Kind::SaveAsForest, 0, forest.string());  // what the dialog's Save button queues
  frames(1);
  ASSERT_TRUE(app().messages.modalTitle.empty()) << app().messages.modalText;
  EXPECT_EQ(app().document.kind, core::DocumentKind::Forest);
  EXPECT_EQ(app().document.path, forest.string());
  EXPECT_FALSE(isDirty(app().document));

  const auto reloaded = core::loadForestFile(forest.string());
  ASSERT_TRUE(reloaded.ok()) << core::formatErrors(reloaded.errors());
  EXPECT_EQ(reloaded.value().trees, app().document.forest.trees);
  EXPECT_EQ(reloaded.value().winds, app().document.forest.winds);
  ASSERT_EQ(reloaded.value().species.size(), 1u);
  EXPECT_EQ(reloaded.value().species[0].path, "../species/oak.json") << "the forest refers to the species file";
  EXPECT_EQ(readAll(oak), oakBytes) << "the species was not edited, so its file is not rewritten";
}

TEST_F(Workflow, SpeciesSaveDropsTreesOnlyWhenTheUserSaysSo) {
  const fs::path dir = presetCopy("species_drop");
  const fs::path oak = dir / "species" / "oak.json";
  ASSERT_TRUE(openInApp(app(), oak.string()));
  app().document.forest.species[0].params.trunkLength = 9.0f;
  queue(EditAction::Kind::AddTree, 0);
  frames(1);

  // The document layer refuses on its own too: no caller can drop trees silently.
  Document copy = app().document;
  std::string error;
  EXPECT_FALSE(saveDocument(copy, oak.string(), &error));
  EXPECT_NE(error.find("2 trees"), std::string::npos) << error;

  EXPECT_FALSE(saveFromApp(app(), ""));
  answerSavePrompt(app(), SaveAnswer::DropExtras);
  EXPECT_FALSE(app().messages.savePrompt.has_value());
  const auto species = core::loadSpeciesFile(oak.string());
  ASSERT_TRUE(species.ok());
  EXPECT_EQ(species.value().trunkLength, 9.0f);
  EXPECT_EQ(app().document.forest.trees.size(), 1u) << "the document is what the file holds";
  EXPECT_FALSE(isDirty(app().document));
}

TEST_F(Workflow, SpeciesDocumentWithOnlySpeciesEditsSavesWithoutAsking) {
  const fs::path dir = presetCopy("species_plain");
  const fs::path oak = dir / "species" / "oak.json";
  ASSERT_TRUE(openInApp(app(), oak.string()));
  app().document.forest.species[0].params.leafSize = 0.11f;
  EXPECT_TRUE(saveFromApp(app(), "")) << app().messages.modalText;
  EXPECT_FALSE(app().messages.savePrompt.has_value());
  EXPECT_EQ(core::loadSpeciesFile(oak.string()).value().leafSize, 0.11f);
}

TEST_F(Workflow, AForestNeverOverwritesItsOwnSpeciesFile) {
  const fs::path dir = presetCopy("species_clash");
  const fs::path oak = dir / "species" / "oak.json";
  const std::string oakBytes = readAll(oak);
  ASSERT_TRUE(openInApp(app(), oak.string()));
  queue(EditAction::Kind::AddWind);
  frames(1);
  EXPECT_FALSE(saveFromApp(app(), oak.string(), SaveRequest{core::DocumentKind::Forest, false, std::nullopt}));
  EXPECT_NE(app().messages.modalText.find("species file of 'oak'"), std::string::npos) << app().messages.modalText;
  EXPECT_EQ(readAll(oak), oakBytes);
}

TEST_F(Workflow, AnEditTakingTheForestOverTheMemoryLimitOfFilesIsRefusedSoWhatIsSavedOpensAgain) {
  // Opening refuses a forest over core::kMaxForestBytes (estimated at full detail): the editor never makes one.
  const fs::path dir = presetCopy("memory_limit");
  const fs::path grove = dir / "forests" / "grove.json";
  ASSERT_TRUE(openInApp(app(), grove.string())) << app().messages.modalText;
  frames(1);
  const core::ForestDesc opened = app().document.forest;
  core::ForestDesc& f = app().document.forest;

  // A scatter of 2,000 copies of tree 0 in one edit: refused before anything is built.
  for (int k = 0; k < 2000; ++k) f.trees.push_back(opened.trees[0]);
  ASSERT_GT(core::estimateForestBytes(f), core::kMaxForestBytes);
  app().messages = {};
  frames(1);
  EXPECT_EQ(app().document.forest, opened) << "the edit is undone";
  EXPECT_EQ(app().scene.forest.treeCount(), opened.trees.size()) << "the refused trees were never built";
  EXPECT_NE(app().messages.status.find("would need up to"), std::string::npos) << app().messages.status;
  EXPECT_NE(app().messages.status.find("limit 4096 MB"), std::string::npos) << app().messages.status;

  // Copies placed far out of view (never built: the viewport's forest is bounded by the view) up to two short of
  // the limit; then duplicating tree 0 is accepted until the next one would go over, and refused.
  core::ForestDesc one = opened;
  one.trees.push_back(opened.trees[0]);
  const double perTree = core::estimateForestBytes(one) - core::estimateForestBytes(opened);
  ASSERT_GT(perTree, 0.0);
  const auto fit = static_cast<int>((core::kMaxForestBytes - core::estimateForestBytes(opened)) / perTree);
  ASSERT_GT(fit, 2);
  for (int k = 0; k < fit - 2; ++k) {
    core::TreeInstance t = opened.trees[0];
    t.transform.position += glm::vec3(2000.0f + 3.0f * static_cast<float>(k % 40), 3.0f * static_cast<float>(k / 40), 0.0f);
    f.trees.push_back(t);
  }
  frames(1);
  ASSERT_EQ(f.trees.size(), opened.trees.size() + static_cast<size_t>(fit - 2)) << app().messages.status;
  size_t accepted = 0;
  for (int k = 0; k < 10; ++k) {
    const size_t before = f.trees.size();
    queue(EditAction::Kind::DuplicateTree, 0);
    frames(1);
    if (f.trees.size() == before) break;
    ++accepted;
  }
  EXPECT_EQ(accepted, 2u) << "the two that fit, then refused";
  EXPECT_LE(core::estimateForestBytes(f), core::kMaxForestBytes);
  core::ForestDesc over = f;
  over.trees.push_back(over.trees[0]);
  EXPECT_GT(core::estimateForestBytes(over), core::kMaxForestBytes) << "refused exactly at the limit";
  EXPECT_EQ(app().scene.forest.treeCount(), f.trees.size());

  // What is left saves, and opens again; removing a tree is accepted.
  const fs::path saved = dir / "forests" / "bigger.json";
  ASSERT_TRUE(saveFromApp(app(), saved.string())) << app().messages.modalText;
  const core::Expected<core::ForestDesc> again = core::loadForestFile(saved.string());
  ASSERT_TRUE(again) << core::formatErrors(again.errors());
  EXPECT_EQ(again.value().trees.size(), f.trees.size());
  queue(EditAction::Kind::RemoveTree, 0);
  frames(1);
  EXPECT_EQ(f.trees.size(), again.value().trees.size() - 1);

  // The document layer refuses on its own too: a forest over the limit is never written.
  Document copy = app().document;
  copy.forest = over;
  std::string error;
  const fs::path refused = dir / "forests" / "refused.json";
  EXPECT_FALSE(saveDocument(copy, refused.string(), SaveOptions{}, &error));
  EXPECT_NE(error.find("would need up to"), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(refused));
}

TEST_F(Workflow, FrameAllFitsTheForestAsIfEveryTreeWereBuiltWhenTheViewSawOnlyAFew) {
  // The viewport's forest is bounded by the view: from a close view, most trees are not built, and their spheres
  // (what any seed of the species may reach) are several times the trees. Frame all still fits the forest itself.
  const fs::path dir = presetCopy("frame_all");
  core::Expected<core::ForestDesc> desc = core::loadForestFile((kPresets / "forests" / "forest256.json").string());
  ASSERT_TRUE(desc);
  core::Camera& close = desc.value().camera;  // in a corner, looking out of the forest
  close.target = glm::vec3(-60.0f, -60.0f, 3.0f);
  close.yaw = 225.0f;
  close.pitch = 5.0f;
  close.distance = 8.0f;
  const fs::path file = dir / "forests" / "close.json";
  std::ofstream(file) << core::writeForest(desc.value());
  app().view.lod.enabled = true;  // as the window starts (without LOD, every tree is drawn, so built)
  ASSERT_TRUE(openInApp(app(), file.string())) << app().messages.modalText;
  frames(2);
  const core::Forest& forest = app().scene.forest;
  size_t resident = 0;
  for (uint32_t i = 0; i < forest.treeCount(); ++i) resident += forest.treeResident(core::TreeId{i}) ? 1 : 0;
  ASSERT_LT(resident, forest.treeCount() / 2) << "the close view built a few trees only";
  queue(EditAction::Kind::FrameAll);
  frames(1);
  const core::Camera framed = app().view.camera;

  // Every tree built, in its rest pose: the box frame all would fit.
  const core::Forest every(app().scene.applied);
  glm::vec3 lo{1e30f}, hi{-1e30f};
  for (uint32_t i = 0; i < every.treeCount(); ++i) {
    const core::BoundingSphere b = every.bounds(core::TreeId{i});
    lo = glm::min(lo, b.center - glm::vec3(b.radius));
    hi = glm::max(hi, b.center + glm::vec3(b.radius));
  }
  lo.z = std::max(lo.z, 0.0f);
  const core::Camera expected = core::frameBox(close, lo, hi);
  EXPECT_NEAR(framed.distance / expected.distance, 1.0, 0.1) << framed.distance << " against " << expected.distance;
  EXPECT_LT(glm::length(framed.target - expected.target), 0.05f * expected.distance);
}

TEST_F(Workflow, TheSelectedTreeStaysBuiltWhenTheViewLeavesItAndTheOthersAreReduced) {
  // The inspector and the overlays read the selected tree between updates, in view or not.
  app().view.lod.enabled = true;
  ASSERT_TRUE(openInApp(app(), (kPresets / "forests" / "forest256.json").string()));
  frames(2);
  const core::Forest& forest = app().scene.forest;
  core::TreeId tree{0};
  while (tree.value < forest.treeCount() && !forest.treeResident(tree)) ++tree.value;
  ASSERT_LT(tree.value, forest.treeCount());
  const size_t branches = forest.skeleton(tree).branches.size();
  app().selection = Selection{Selection::Kind::Tree, tree.value, app().document.forest.trees[tree.value].species};
  frames(1);
  core::Camera away = app().view.camera;  // far from the forest, looking out
  away.target = glm::vec3(0.0f, -900.0f, 3.0f);
  away.yaw = 180.0f;
  away.distance = 5.0f;
  app().view.camera = away;
  frames(4);
  EXPECT_LT(forest.memoryUse().residentTrees, 64u) << "the idle bound reduced the trees out of view";
  EXPECT_TRUE(forest.treeResident(tree)) << "but not the selected one";
  EXPECT_EQ(forest.skeleton(tree).branches.size(), branches);
  EXPECT_FALSE(forest.frames(tree).empty());
}

/// A second forest using ../species/oak.json, next to the grove.
void writeOtherForest(const fs::path& dir) {
  std::ofstream(dir / "forests" / "other.json") << R"({"format": "seedwood.forest", "version": 1,
    "species": [{"id": "oak", "path": "../species/oak.json"}], "trees": [{"species": "oak", "seed": 3}]})";
}

TEST_F(Workflow, EditedSharedSpeciesAsksAndCanBeSavedAsACopyNextToTheForest) {
  const fs::path dir = presetCopy("shared_copy");
  writeOtherForest(dir);
  const fs::path oak = dir / "species" / "oak.json";
  const std::string oakBytes = readAll(oak);
  const fs::path grove = dir / "forests" / "grove.json";
  ASSERT_TRUE(openInApp(app(), grove.string()));
  ASSERT_EQ(app().document.forest.species[0].id, "oak");
  app().document.forest.species[0].params.trunkLength = 7.5f;

  EXPECT_FALSE(saveFromApp(app(), ""));
  ASSERT_TRUE(app().messages.savePrompt.has_value());
  const SavePlan& plan = app().messages.savePrompt->plan;
  ASSERT_EQ(plan.shared.size(), 1u);
  EXPECT_EQ(plan.shared[0].species, 0u);
  ASSERT_EQ(plan.shared[0].users.size(), 1u);
  EXPECT_EQ(fs::path(plan.shared[0].users[0]).filename(), "other.json");
  frames(1);

  answerSavePrompt(app(), SaveAnswer::CopyShared);
  ASSERT_TRUE(app().messages.modalTitle.empty()) << app().messages.modalText;
  EXPECT_FALSE(isDirty(app().document));
  EXPECT_EQ(readAll(oak), oakBytes) << "the shared file is left as the other forests know it";
  const fs::path copy = dir / "forests" / "grove-oak.json";
  ASSERT_TRUE(fs::exists(copy));
  EXPECT_EQ(core::loadSpeciesFile(copy.string()).value().trunkLength, 7.5f);
  const auto reloaded = core::loadForestFile(grove.string());
  ASSERT_TRUE(reloaded.ok()) << core::formatErrors(reloaded.errors());
  EXPECT_EQ(reloaded.value().species[0].path, "grove-oak.json");
  EXPECT_EQ(reloaded.value().species[0].params.trunkLength, 7.5f);

  // The copy is the grove's own: the next edit saves without asking.
  app().document.forest.species[0].params.trunkLength = 8.0f;
  EXPECT_TRUE(saveFromApp(app(), "")) << app().messages.modalText;
  EXPECT_EQ(core::loadSpeciesFile(copy.string()).value().trunkLength, 8.0f);
}

TEST_F(Workflow, EditedSharedSpeciesCanOverwriteTheSharedFile) {
  const fs::path dir = presetCopy("shared_overwrite");
  writeOtherForest(dir);
  const fs::path oak = dir / "species" / "oak.json";
  ASSERT_TRUE(openInApp(app(), (dir / "forests" / "grove.json").string()));
  app().document.forest.species[0].params.trunkLength = 7.25f;
  EXPECT_FALSE(saveFromApp(app(), ""));
  answerSavePrompt(app(), SaveAnswer::OverwriteShared);
  EXPECT_FALSE(isDirty(app().document));
  EXPECT_EQ(core::loadSpeciesFile(oak.string()).value().trunkLength, 7.25f);
  EXPECT_FALSE(fs::exists(dir / "forests" / "grove-oak.json"));
  const auto other = core::loadForestFile((dir / "forests" / "other.json").string());
  ASSERT_TRUE(other.ok());
  EXPECT_EQ(other.value().species[0].params.trunkLength, 7.25f) << "the other forest sees the change";
}

TEST_F(Workflow, CancellingTheSavePromptWritesNothing) {
  const fs::path dir = presetCopy("shared_cancel");
  writeOtherForest(dir);
  const fs::path oak = dir / "species" / "oak.json";
  const std::string oakBytes = readAll(oak), groveBytes = readAll(dir / "forests" / "grove.json");
  ASSERT_TRUE(openInApp(app(), (dir / "forests" / "grove.json").string()));
  app().document.forest.species[0].params.trunkLength = 7.25f;
  EXPECT_FALSE(saveFromApp(app(), ""));
  answerSavePrompt(app(), SaveAnswer::Cancel);
  EXPECT_TRUE(isDirty(app().document));
  EXPECT_EQ(readAll(oak), oakBytes);
  EXPECT_EQ(readAll(dir / "forests" / "grove.json"), groveBytes);
}

TEST_F(Workflow, SaveFirstResumesTheQuitOnceSaved) {
  const fs::path dir = presetCopy("save_first");
  const fs::path grove = dir / "forests" / "grove.json";
  ASSERT_TRUE(openInApp(app(), grove.string()));
  app().document.forest.trees[0].seed += 1;
  requestLeave(app(), {EditAction::Kind::Quit, 0, 0, {}});
  frames(1);
  ASSERT_TRUE(app().messages.confirmDiscard.has_value());
  answerLeavePrompt(app(), LeaveAnswer::SaveFirst);
  frames(1);  // the save
  EXPECT_FALSE(isDirty(app().document));
  frames(1);  // the resumed Quit
  EXPECT_TRUE(app().quit);
  EXPECT_EQ(core::loadForestFile(grove.string()).value().trees[0].seed, app().document.forest.trees[0].seed);
}

TEST_F(Workflow, SaveFirstThroughAQuestionResumesTheOpenAfterTheAnswer) {
  const fs::path dir = presetCopy("save_first_shared");
  writeOtherForest(dir);
  ASSERT_TRUE(openInApp(app(), (dir / "forests" / "grove.json").string()));
  app().document.forest.species[0].params.trunkLength = 6.5f;
  const std::string next = (dir / "forests" / "other.json").string();
  requestLeave(app(), {EditAction::Kind::Open, 0, 0, next});
  answerLeavePrompt(app(), LeaveAnswer::SaveFirst);
  frames(2);
  ASSERT_TRUE(app().messages.savePrompt.has_value()) << "the shared file question comes first";
  EXPECT_NE(app().document.path, next);
  answerSavePrompt(app(), SaveAnswer::OverwriteShared);
  frames(1);
  EXPECT_EQ(app().document.path, next) << "the Open that asked resumes";

  // A cancelled save does not resume it.
  app().document.forest.trees[0].seed += 5;
  requestLeave(app(), {EditAction::Kind::New, 0, 0, {}});
  answerLeavePrompt(app(), LeaveAnswer::SaveFirst);
  app().document.forest.species[0].params.trunkLength = 6.0f;  // other.json edits the shared oak
  frames(1);
  ASSERT_TRUE(app().messages.savePrompt.has_value());
  answerSavePrompt(app(), SaveAnswer::Cancel);
  frames(2);
  EXPECT_EQ(app().document.path, next) << "no New after a cancelled save";
  EXPECT_FALSE(app().messages.afterSave.has_value());
}

// ---------------------------------------------------------------------------------------------
// Scripts

using seedwood_test::Outcome;
Outcome run(const std::string& command) { return seedwood_test::runCommand(command); }

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

using seedwood_test::runScript;

TEST_F(Workflow, ScriptedSetsAreUndoStepsAndExpectationsReadTheDocument) {
  ASSERT_TRUE(openInApp(app(), (kPresets / "species" / "oak.json").string()));
  const float before = app().document.forest.species[0].params.trunkLength;
  const std::string error = runScript(host, R"([
    {"set": "/species/0/params/trunk/length", "value": 7},
    {"set": "/trees/0/seed", "value": 42},
    {"expect": "/editor/undoSteps", "equals": 2},
    {"expect": "/species/0/params/trunk/length", "equals": 7},
    {"key": "ctrl+z"},
    {"expect": "/trees/0/seed", "equals": 1},
    {"expect": "/editor/status", "contains": "Undo"},
    {"select": "tree:0"},
    {"expect": "/editor/selection", "equals": "tree:0"},
    {"click": "+##Winds"},
    {"expect": "/winds/0/name", "equals": "wind 1"},
    {"expect": "/editor/selection", "equals": "wind:0"}
  ])");
  EXPECT_EQ(error, "");
  EXPECT_EQ(app().document.forest.species[0].params.trunkLength, 7.0f);
  EXPECT_NE(before, 7.0f);
  EXPECT_TRUE(app().quit) << "a script that ends without quit quits";
}

TEST_F(Workflow, ScriptedSetOfAnOutOfRangeSpeciesValueIsKeptAndMarkedLikeAPanelEdit) {
  ASSERT_TRUE(openInApp(app(), (kPresets / "species" / "oak.json").string()));
  const std::string error = runScript(host, R"([
    {"set": "/species/0/params/levels/0/children", "value": 80},
    {"wait_frames": 1},
    {"expect": "/species/0/params/levels/0/children", "equals": 80},
    {"expect": "/editor/problems", "equals": 1}
  ])");
  EXPECT_EQ(error, "");
  EXPECT_FALSE(app().scene.problems[0].empty());
}

TEST_F(Workflow, ScriptFailuresNameTheStepAndWhatWasExpected) {
  ASSERT_TRUE(openInApp(app(), (kPresets / "species" / "oak.json").string()));
  std::string e = runScript(host, R"([{"wait_frames": 1}, {"expect": "/trees/0/seed", "equals": 5}])");
  EXPECT_NE(e.find("step 1"), std::string::npos) << e;
  EXPECT_NE(e.find("expected /trees/0/seed = 5, got 1"), std::string::npos) << e;
  e = runScript(host, R"([{"click": "No such button"}])");
  EXPECT_NE(e.find("step 0"), std::string::npos) << e;
  EXPECT_NE(e.find("\"No such button\" not found"), std::string::npos) << e;
  e = runScript(host, R"([{"wait_frames": 1}, {"jump": 3}])");
  EXPECT_NE(e.find("/1: unknown step \"jump\""), std::string::npos) << e;
  e = runScript(host, R"([{"key": "ctrl+nokey"}])");
  EXPECT_NE(e.find("/0: unknown key"), std::string::npos) << e;
  e = runScript(host, R"([{"set": "/trees/9/seed", "value": 1}])");
  EXPECT_NE(e.find("no value at /trees/9/seed"), std::string::npos) << e;
  e = runScript(host, R"([{"set": "/trees/0/scale", "value": -1}])");
  EXPECT_NE(e.find("cannot set /trees/0/scale"), std::string::npos) << e;
}

/// The viewport as the editor command starts it, at a fixed budget: levels of detail, the GPU path.
void useGpuViewport(App& app) {
  app.view.lod.enabled = true;
  app.view.lod.adaptive = false;
  app.view.lod.triangleBudget = 60000;
  app.view.lod.gpuPath = true;
}

TEST_F(Workflow, TheViewportDrawsThroughTheGpuPathAndRebuildsOnlyTheEditedTrees) {
  ASSERT_TRUE(openInApp(app(), (kPresets / "forests" / "grove.json").string()));
  useGpuViewport(app());
  frames(4);
  const core::GpuForest& gpu = *app().scene.gpu;
  ASSERT_TRUE(app().scene.gpuDrawn);
  EXPECT_EQ(app().scene.mesh.triangleCount(), 0u) << "nothing meshed on the CPU";
  EXPECT_GT(app().scene.triangles, 10000u);
  EXPECT_GT(app().renderer.stats().paletteBytes, 0u);
  EXPECT_EQ(app().renderer.stats().meshBytes, 0u) << "rest meshes stay uploaded while their LOD holds";
  ASSERT_GT(gpu.drawn().size(), 3u);

  // Edit one species: its trees get new rest meshes (new versions, uploaded again), the others keep theirs.
  const core::ForestDesc& f = app().document.forest;
  const uint32_t edited = f.trees[gpu.drawn()[0]].species;
  std::vector<uint32_t> before(f.trees.size());
  for (const uint32_t i : gpu.drawn()) before[i] = gpu.restVersion(core::TreeId{i});
  app().document.forest.species[edited].params.leafSize *= 1.5f;
  commitEdit(app());
  frames(1);
  size_t rebuilt = 0, kept = 0;
  for (const uint32_t i : gpu.drawn()) {
    const bool changed = gpu.restVersion(core::TreeId{i}) != before[i];
    if (f.trees[i].species == edited) {
      EXPECT_TRUE(changed) << "tree " << i << " of the edited species";
      ++rebuilt;
    } else {
      EXPECT_FALSE(changed) << "tree " << i << " of another species";
      ++kept;
    }
  }
  EXPECT_GT(rebuilt, 0u);
  EXPECT_GT(kept, 0u);
  EXPECT_GT(app().renderer.stats().meshBytes, 0u) << "the rebuilt rest meshes were uploaded";

  // Adding a tree starts the GPU path afresh (a new tree list): everything is uploaded again.
  const uint32_t epoch = app().scene.gpuEpoch;
  queue(EditAction::Kind::AddTree);
  frames(1);
  EXPECT_EQ(app().scene.gpuEpoch, epoch + 1);
  EXPECT_EQ(app().scene.forest.treeCount(), f.trees.size());
  EXPECT_GT(app().renderer.stats().meshBytes, 0u);
  frames(1);
  EXPECT_EQ(app().renderer.stats().meshBytes, 0u);
}

TEST_F(Workflow, ASoftwareRendererDrawsCheaplyWhileMovingAndNotAtAllWhenNothingChanged) {
  ASSERT_TRUE(openInApp(app(), (kPresets / "forests" / "grove.json").string()));
  ASSERT_TRUE(app().view.quality.softwareRenderer) << "the headless host runs on OSMesa";
  useGpuViewport(app());
  app().view.render.shadows = true;
  frames(3);  // the wind plays: moving
  const ViewportQuality& q = app().view.quality;
  EXPECT_EQ(q.samplesUsed, 0);
  EXPECT_FLOAT_EQ(q.scaleUsed, q.movingScale);
  EXPECT_EQ(app().viewport.width(), static_cast<int>(std::round(app().view.viewportSize.x * q.movingScale)));
  EXPECT_FALSE(app().renderer.stats().shadowReused) << "the trees sway: the shadow is drawn again";

  app().clock.playing = false;
  frames(1);  // still: full size, multisampled, once
  EXPECT_EQ(q.scaleUsed, 1.0f);
  EXPECT_GT(q.samplesUsed, 0);
  EXPECT_EQ(app().viewport.width(), static_cast<int>(app().view.viewportSize.x));
  const int skipped = q.framesSkipped;
  frames(3);
  EXPECT_EQ(q.framesSkipped, skipped + 3) << "nothing changed: the viewport image is kept";

  app().view.camera.yaw += 10.0f;
  frames(1);
  EXPECT_EQ(q.framesSkipped, skipped + 3) << "the camera moved: drawn again";
  EXPECT_TRUE(app().renderer.stats().shadowReused) << "but the trees did not: the shadow map is kept";
}

/// Runs frames until the background open has finished (bounded), returning how many it took.
int framesUntilOpened(App& app, HeadlessHost& host) {
  int n = 0;
  while (app.opening && n < 100000) {
    host.frame();
    ++n;
  }
  return n;
}

TEST_F(Workflow, ABackgroundOpenKeepsTheCurrentDocumentUntilTheNewOneIsBuiltTheSameWay) {
  const std::string grove = (kPresets / "forests" / "grove.json").string();
  const std::string forest = (kPresets / "forests" / "forest256.json").string();
  ASSERT_TRUE(openInApp(app(), grove));
  app().backgroundOpen = true;
  queue(EditAction::Kind::Open, 0, forest);
  frames(1);
  ASSERT_TRUE(app().opening != nullptr) << "File > Open runs in the background";
  EXPECT_EQ(app().document.path, grove) << "the current document stays while the new one builds";
  EXPECT_EQ(app().scene.forest.treeCount(), 12u);
  const char* out = std::getenv("SEEDWOOD_RENDER_OUT");
  if (out != nullptr) {  // the progress bar, for docs/img
    while (app().opening && (app().opening->treeCount() == 0 || 2 * app().opening->treesBuilt() < app().opening->treeCount())) {
      host.frame();
    }
    host.frame();
    std::string error;
    ASSERT_TRUE(writePng(std::string(out) + "/editor_opening.png", host.width(), host.height(), host.readRgba(), &error));
  }
  // Off the UI thread, the trees the document's camera may see are built one by one (the viewport's forest is
  // bounded by the view, so the others wait for a view that sees them), the same trees as a Forest built at once.
  while (app().opening && !app().opening->done()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  if (out == nullptr) {  // (the docs' run drew frames meanwhile: the job may be taken already)
    ASSERT_NE(app().opening, nullptr);
    SceneCache& opened = app().opening->scene();
    const core::Forest reference(opened.applied);
    const core::Forest unbuilt(opened.applied, opened.settings);  // bounded: each tree's sphere before it is built
    const core::LodView view = core::makeLodView(opened.applied.camera, app().view.viewportSize.x, app().view.viewportSize.y);
    size_t built = 0;
    for (uint32_t i = 0; i < opened.forest.treeCount(); ++i) {
      const core::TreeId t{i};
      const core::BoundingSphere b = unbuilt.bounds(t);
      ASSERT_EQ(opened.forest.treeResident(t), core::sphereVisible(view, b.center, b.radius)) << "tree " << i;
      if (!opened.forest.treeResident(t)) continue;
      ++built;
      const uint32_t one[] = {i};
      opened.forest.restoreLeafArrays(one);  // built without its Leaf array, which a reader makes whole
      ASSERT_EQ(core::hashSkeleton(opened.forest.skeleton(t)), core::hashSkeleton(reference.skeleton(t))) << "tree " << i;
    }
    EXPECT_GT(built, 0u);
    EXPECT_EQ(app().opening->treesBuilt(), built);
    EXPECT_EQ(opened.jobs, nullptr) << "the worker's scene runs on the worker alone (the editor's threads are the UI's)";
  }
  framesUntilOpened(app(), host);
  ASSERT_EQ(app().opening, nullptr);
  EXPECT_EQ(app().document.path, forest);
  EXPECT_TRUE(app().messages.modalTitle.empty()) << app().messages.modalText;
  ASSERT_EQ(app().scene.forest.treeCount(), 256u);
  EXPECT_FALSE(isDirty(app().document));
  frames(2);
  EXPECT_GT(app().scene.triangles, 0u) << "and it draws";
  ASSERT_NE(app().jobs, nullptr);
  EXPECT_EQ(app().jobs->threadCount(), editorThreads());
  EXPECT_EQ(app().scene.jobs, app().jobs.get()) << "the adopted scene runs on the editor's threads";
}

TEST_F(Workflow, ACancelledOrFailedBackgroundOpenLeavesTheDocumentAsItWas) {
  const std::string grove = (kPresets / "forests" / "grove.json").string();
  ASSERT_TRUE(openInApp(app(), grove));
  app().backgroundOpen = true;
  startOpen(app(), (kPresets / "forests" / "forest256.json").string());
  ASSERT_TRUE(app().opening != nullptr);
  app().opening->cancel();
  framesUntilOpened(app(), host);
  EXPECT_EQ(app().document.path, grove);
  EXPECT_EQ(app().scene.forest.treeCount(), 12u);
  EXPECT_TRUE(app().messages.modalTitle.empty());
  EXPECT_NE(app().messages.status.find("cancelled"), std::string::npos) << app().messages.status;

  const fs::path broken = tempDir("broken_open") / "broken.json";
  std::ofstream(broken) << "{ \"not\": json";
  startOpen(app(), broken.string());
  framesUntilOpened(app(), host);
  EXPECT_EQ(app().document.path, grove);
  EXPECT_NE(app().messages.modalTitle.find("Could not open"), std::string::npos);
  EXPECT_NE(app().messages.modalText.find("broken.json"), std::string::npos) << app().messages.modalText;
}

TEST(ScriptCommand, AFailingStepExitsOneWithItsIndex) {
  const fs::path dir = tempDir("script_cli");
  std::ofstream(dir / "empty.json") << R"({"format": "seedwood.forest", "version": 1, "species": [], "trees": []})";
  std::ofstream(dir / "bad.json") << R"([{"wait_frames": 2}, {"expect": "/name", "equals": "grove"}])";
  std::ofstream(dir / "unknown.json") << R"([{"wait_frames": 2}, {"fly": true}])";
  std::ofstream(dir / "good.json") << R"([{"expect": "/editor/kind", "equals": "forest"}, {"screenshot": ")" +
                                         (dir / "shot.png").string() + R"("}])";
  const std::string exe = std::string("'") + SEEDWOOD_EXE + "' edit " + quoted(dir / "empty.json") +
                          " --headless --width 640 --height 360 --script ";
  Outcome r = run(exe + quoted(dir / "bad.json"));
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("step 1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("expected /name = \"grove\""), std::string::npos) << r.out;
  r = run(exe + quoted(dir / "unknown.json"));
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("/1: unknown step \"fly\""), std::string::npos) << r.out;
  r = run(exe + quoted(dir / "good.json"));
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(fs::exists(dir / "shot.png"));
}

/// Share of pixels in the box [x0, x1) x [y0, y1) (fractions of the image) for which `test(r, g, b)` holds.
template <class F>
double share(const std::vector<uint8_t>& rgba, int w, int h, double x0, double x1, double y0, double y1, F test) {
  size_t hits = 0, total = 0;
  for (int y = static_cast<int>(y0 * h); y < static_cast<int>(y1 * h); ++y) {
    for (int x = static_cast<int>(x0 * w); x < static_cast<int>(x1 * w); ++x) {
      const uint8_t* p = &rgba[(static_cast<size_t>(y) * w + x) * 4];
      hits += test(p[0], p[1], p[2]) ? 1 : 0;
      ++total;
    }
  }
  return total ? static_cast<double>(hits) / static_cast<double>(total) : 0.0;
}

// Autosave and crash recovery: the real binary edits, autosaves and is killed with SIGKILL; the next start
// finds the recovery file and restores the edited document. A clean exit leaves no recovery file.
TEST(Recovery, AfterSigkillTheNextStartOffersTheLastAutosavedState) {
  const fs::path dir = presetCopy("recovery");
  const fs::path recovery = dir / "recovery";
  const fs::path forest = dir / "forests" / "grove.json";
  std::ofstream(dir / "edit.json") << R"([{"set": "/trees/0/seed", "value": 4242}, {"wait_frames": 1000000}])";
  const std::string cmd = "SEEDWOOD_RECOVERY_DIR=" + quoted(recovery) + " exec '" + SEEDWOOD_EXE + "' edit " +
                          quoted(forest) + " --headless --width 480 --height 270 --autosave 0.05 --script " +
                          quoted(dir / "edit.json") + " > /dev/null 2>&1";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait (bounded) until the edit has been autosaved, then kill the editor in the middle of its script.
  std::vector<std::string> files;
  for (int i = 0; i < 1200 && files.empty(); ++i) {
    usleep(100000);
    files = listRecoveryFiles(recovery.string());
  }
  {
    // A second editor started while the first runs: the first one's recovery file is live, not offered.
    Autosave second;
    second.directory = recovery.string();
    EXPECT_EQ(findRecoveries(second), 0u) << "offered the live recovery file of an editor still running";
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "killed, not exited";
  ASSERT_EQ(files.size(), 1u) << "one recovery file, written before the kill";
  EXPECT_EQ(listRecoveryFiles(recovery.string()).size(), 1u) << "still there after the kill";

  HeadlessHost host;
  std::string error;
  ASSERT_TRUE(host.create(480, 270, &error)) << error;
  App& app = host.app();
  app.autosave.directory = recovery.string();
  ASSERT_EQ(findRecoveries(app.autosave), 1u);
  EXPECT_EQ(fs::path(app.autosave.offered[0].documentPath), forest);
  restoreRecovery(app, 0);
  EXPECT_EQ(app.document.forest.trees[0].seed, 4242u) << "the last autosaved state";
  EXPECT_EQ(fs::path(app.document.path), forest);
  EXPECT_TRUE(isDirty(app.document)) << "restored work is unsaved until saved";
  EXPECT_EQ(app.document.saved.trees[0].seed, 100u) << "the file on disk was not touched";
  host.frame();
  EXPECT_EQ(app.scene.forest.treeCount(), app.document.forest.trees.size());
  ASSERT_TRUE(saveFromApp(app, "", SaveRequest{std::nullopt, false, SharedSpeciesPolicy::Overwrite}));
  app.autosave.enabled = true;
  host.frame();  // saved: nothing left to recover
  EXPECT_TRUE(listRecoveryFiles(recovery.string()).empty());
}

TEST(Recovery, ACleanExitLeavesNoRecoveryFileAndDiscardRemovesOne) {
  const fs::path dir = presetCopy("recovery_clean");
  const fs::path recovery = dir / "recovery";
  const fs::path forest = dir / "forests" / "grove.json";
  std::ofstream(dir / "edit.json") << R"([{"set": "/trees/0/seed", "value": 77}, {"wait_frames": 30}, {"quit": true}])";
  const Outcome r = run("SEEDWOOD_RECOVERY_DIR=" + quoted(recovery) + " '" + SEEDWOOD_EXE + "' edit " + quoted(forest) +
                        " --headless --width 480 --height 270 --autosave 0.01 --script " + quoted(dir / "edit.json"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(listRecoveryFiles(recovery.string()).empty()) << "a clean exit removes the recovery file";

  // A recovery file left behind is offered; Discard removes it.
  Document doc = openDocument(forest.string()).value();
  doc.forest.trees[1].seed = 9;
  std::string error;
  ASSERT_TRUE(writeRecovery(recoveryFileFor(recovery.string(), doc.path), doc, &error)) << error;
  HeadlessHost host;
  ASSERT_TRUE(host.create(480, 270, &error)) << error;
  host.app().autosave.directory = recovery.string();
  ASSERT_EQ(findRecoveries(host.app().autosave), 1u);
  EXPECT_EQ(host.app().autosave.offered[0].document.forest.trees[1].seed, 9u);
  discardRecovery(host.app(), 0);
  EXPECT_TRUE(host.app().autosave.offered.empty());
  EXPECT_TRUE(listRecoveryFiles(recovery.string()).empty());
}

TEST(Recovery, ADamagedRecoveryFileIsRefusedWithItsNameNeverAThrow) {
  // Each of these made readRecovery throw (nlohmann type errors) at the editor's start, before the fix.
  const fs::path dir = tempDir("recovery_damaged");
  const std::vector<std::string> damaged = {
      R"({"seedwoodRecovery": 1, "path": 5, "document": {}})",
      R"({"seedwoodRecovery": "1", "document": {}})",
      R"({"seedwoodRecovery": 1, "kind": [], "savedAt": "x", "document": {"trees": "x"}})",
      R"({"seedwoodRecovery": 1, "document": {"species": [{"params": 7}], "trees": [{"seed": "a"}]}})",
      R"([1, 2, 3])",
      std::string(50000, '[') + std::string(50000, ']'),
  };
  for (size_t i = 0; i < damaged.size(); ++i) {
    const std::string file = (dir / ("damaged" + std::to_string(i) + ".recovery.json")).string();
    std::ofstream(file) << damaged[i];
    core::Expected<Recovery> r = core::Expected<Recovery>::failure({core::LoadError{"", "", "not run"}});
    ASSERT_NO_THROW(r = readRecovery(file)) << damaged[i].substr(0, 80);
    ASSERT_FALSE(r.ok()) << damaged[i].substr(0, 80);
    EXPECT_NE(core::formatErrors(r.errors()).find(file), std::string::npos) << core::formatErrors(r.errors());
  }
}

TEST_F(Workflow, AutosaveWritesAfterTheIntervalOfChangesAndTheTitleShowsTheDirtyMark) {
  const fs::path dir = presetCopy("autosave_tick");
  ASSERT_TRUE(openInApp(app(), (dir / "forests" / "grove.json").string()));
  EXPECT_EQ(windowTitle(app()), "Seedwood - grove.json");
  Autosave& a = app().autosave;
  a.enabled = true;
  a.intervalSeconds = 30;
  a.directory = (dir / "recovery").string();
  app().document.forest.trees[0].seed = 5;
  EXPECT_EQ(windowTitle(app()), "Seedwood - grove.json *");
  autosaveTick(a, app().document, 1000.0);
  autosaveTick(a, app().document, 1029.0);
  EXPECT_EQ(a.writes, 0u) << "not before 30 s of unsaved changes";
  autosaveTick(a, app().document, 1030.5);
  ASSERT_EQ(a.writes, 1u);
  autosaveTick(a, app().document, 1061.0);
  EXPECT_EQ(a.writes, 1u) << "unchanged since: not written again";
  auto back = readRecovery(a.file);
  ASSERT_TRUE(back.ok()) << core::formatErrors(back.errors());
  EXPECT_EQ(back.value().document.forest, app().document.forest);
  app().document.forest = app().document.saved;  // undone back to the file
  autosaveTick(a, app().document, 1062.0);
  EXPECT_TRUE(listRecoveryFiles(a.directory).empty());
}

TEST(ScriptCommand, EndToEndInARealWindowEditsAddsAWindGrabsSavesAndScreenshots) {
  if (run("command -v xvfb-run").code != 0) GTEST_SKIP() << "xvfb-run is not installed";
  const fs::path dir = presetCopy("script_e2e");
  fs::copy_file(kPresets / "forests" / "forest256.json", dir / "forests" / "forest256.json");
  const fs::path shot = dir / "shot.png";
  std::ofstream(dir / "script.json") << R"([
    {"wait_frames": 3},
    {"set": "/species/0/params/trunk/length", "value": 8.5},
    {"click": "+##Winds"},
    {"expect": "/winds/0/name", "equals": "wind 1"},
    {"set": "/editor/playing", "value": false},
    {"wait_frames": 2},
    {"drag": "branch:0", "with": "ctrl", "dx": 90, "dy": -60, "frames": 20},
    {"expect": "/editor/physicalRecords", "above": 0},
    {"save": true},
    {"expect": "/editor/prompt", "equals": "drops"},
    {"click": "Save as forest..."},
    {"click": "Save"},
    {"expect": "/editor/prompt", "equals": "shared"},
    {"click": "Overwrite shared files"},
    {"expect": "/editor/kind", "equals": "forest"},
    {"expect": "/editor/dirty", "equals": false},
    {"screenshot": ")" + shot.string() + R"("},
    {"quit": true}
  ])";
  const Outcome r = run("xvfb-run -a '" + std::string(SEEDWOOD_EXE) + "' edit " + quoted(dir / "species" / "oak.json") +
                        " --width 960 --height 540 --script " + quoted(dir / "script.json"));
  ASSERT_EQ(r.code, 0) << r.out;

  // The saved files: a forest with the tree and the wind, the species file with the edit.
  const auto forest = core::loadForestFile((dir / "species" / "oak.forest.json").string());
  ASSERT_TRUE(forest.ok()) << core::formatErrors(forest.errors());
  EXPECT_EQ(forest.value().trees.size(), 1u);
  ASSERT_EQ(forest.value().winds.size(), 1u);
  EXPECT_EQ(forest.value().winds[0].name, "wind 1");
  EXPECT_EQ(forest.value().species[0].path, "oak.json");
  EXPECT_EQ(core::loadSpeciesFile((dir / "species" / "oak.json").string()).value().trunkLength, 8.5f);

  // The screenshot: the window's size, a tree against the sky in the viewport, the dark panels either side.
  int w = 0, h = 0, n = 0;
  unsigned char* pixels = stbi_load(shot.c_str(), &w, &h, &n, 4);
  ASSERT_NE(pixels, nullptr);
  const std::vector<uint8_t> rgba(pixels, pixels + static_cast<size_t>(w) * h * 4);
  stbi_image_free(pixels);
  EXPECT_EQ(w, 960);
  EXPECT_EQ(h, 540);
  const auto sky = [](int r, int g, int b) { return b > r + 10 && b > g; };
  const auto panel = [](int r, int g, int b) { return r < 70 && g < 70 && b < 80 && std::abs(r - b) < 24; };
  const double treeInSky = 1.0 - share(rgba, w, h, 0.3, 0.7, 0.1, 0.3, sky);
  EXPECT_GT(treeInSky, 0.05) << "branches and leaves in front of the sky";
  EXPECT_LT(treeInSky, 0.98) << "some sky is visible";
  EXPECT_GT(share(rgba, w, h, 0.0, 0.15, 0.1, 0.9, panel), 0.5) << "the left panels";
  EXPECT_GT(share(rgba, w, h, 0.85, 1.0, 0.1, 0.9, panel), 0.5) << "the inspector";
}

// ---------------------------------------------------------------------------------------------
// Recent files, status messages, Help

TEST_F(Workflow, RecentFilesAreNewestFirstWithoutDuplicatesAndPersistAcrossStarts) {
  const fs::path dir = presetCopy("recent");
  const std::string list = (dir / "state" / "recent.json").string();
  app().recent = loadRecentFiles(list);  // missing: empty, no error
  EXPECT_TRUE(app().recent.paths.empty());
  const std::string oak = fs::absolute(dir / "species" / "oak.json").lexically_normal().string();
  const std::string grove = fs::absolute(dir / "forests" / "grove.json").lexically_normal().string();
  ASSERT_TRUE(openInApp(app(), oak));
  ASSERT_TRUE(openInApp(app(), grove));
  ASSERT_TRUE(openInApp(app(), oak));
  EXPECT_EQ(app().recent.paths, (std::vector<std::string>{oak, grove}));
  const std::string copy = (dir / "forests" / "copy.forest.json").string();
  ASSERT_TRUE(openInApp(app(), grove));
  ASSERT_TRUE(saveFromApp(app(), copy));
  const std::string copyAbs = fs::absolute(copy).lexically_normal().string();
  EXPECT_EQ(app().recent.paths, (std::vector<std::string>{copyAbs, grove, oak}));
  // The next start reads the same list from the state folder.
  EXPECT_EQ(loadRecentFiles(list).paths, app().recent.paths);
  // At most ten, the oldest dropped.
  RecentFiles many;
  for (int i = 0; i < 14; ++i) noteRecentFile(many, "/tmp/f" + std::to_string(i) + ".json");
  ASSERT_EQ(many.paths.size(), kMaxRecentFiles);
  EXPECT_EQ(many.paths.front(), "/tmp/f13.json");
  EXPECT_EQ(many.paths.back(), "/tmp/f4.json");
  // A damaged list is an empty one, never an error at start.
  { std::ofstream(list) << "{\"recent\": [1, 2"; }
  EXPECT_TRUE(loadRecentFiles(list).paths.empty());

  // File > Open Recent opens the entry through the menus.
  ASSERT_TRUE(openInApp(app(), oak));
  app().recent.paths = {grove, oak};
  const std::string error = runScript(host, "[{\"click\": \"File\"}, {\"click\": \"Open Recent\"}, {\"click\": \"" + grove +
                                                "\"}, {\"wait_frames\": 2}, {\"expect\": \"/editor/path\", \"contains\": \"grove.json\"}]");
  EXPECT_EQ(error, "");
  EXPECT_EQ(fs::path(app().document.path).filename(), "grove.json");
}

TEST_F(Workflow, StatusMessagesExpireAfterTheirTimeAndANewOneStartsAgain) {
  app().messages.status = "Saved somewhere";
  for (int i = 0; i < 7; ++i) host.frame({}, 1.0);
  EXPECT_EQ(app().messages.status, "Saved somewhere") << "still shown after 6 s";
  app().messages.status = "Opened another";  // a new message starts its time again
  for (int i = 0; i < 5; ++i) host.frame({}, 1.0);
  EXPECT_EQ(app().messages.status, "Opened another");
  for (int i = 0; i < 5; ++i) host.frame({}, 1.0);
  EXPECT_EQ(app().messages.status, "") << "gone " << kStatusSeconds << " s after it was set";
}

TEST_F(Workflow, TheShortcutTableDrivesTheKeysAndTheHelpMenuShowsItAndTheVersion) {
  // Every shortcut is found by its own key and modifiers: no two share a chord.
  for (const Shortcut& s : keyboardShortcuts()) EXPECT_EQ(findShortcut(s.key, s.ctrl, s.shift), &s) << s.keys;
  ASSERT_TRUE(openInApp(app(), (kPresets / "forests" / "grove.json").string()));
  // A few keys through the host's input, dispatched from the table.
  const auto press = [&](const char* keys) {
    const Shortcut* found = nullptr;
    for (const Shortcut& s : keyboardShortcuts()) {
      if (std::string(s.keys) == keys) found = &s;
    }
    ASSERT_NE(found, nullptr) << keys;
    HeadlessInput in;
    in.key = found->key;
    in.ctrl = found->ctrl;
    in.shift = found->shift;
    host.frame(in);
    host.frame();
  };
  press("F1");
  EXPECT_TRUE(app().view.help.shortcuts);
  press("G");
  EXPECT_EQ(app().view.tool, ViewportTool::Grab);
  const bool playing = app().clock.playing;
  press("Space");
  EXPECT_NE(app().clock.playing, playing);
  app().selection = {Selection::Kind::Tree, 0, app().document.forest.trees[0].species};
  const size_t trees = app().document.forest.trees.size();
  press("Ctrl+D");
  EXPECT_EQ(app().document.forest.trees.size(), trees + 1);
  press("Ctrl+Z");
  EXPECT_EQ(app().document.forest.trees.size(), trees);
  press("Ctrl+Shift+Z");
  EXPECT_EQ(app().document.forest.trees.size(), trees + 1);

  // Help > About shows core's version.
  EXPECT_EQ(aboutVersion(), std::string("Seedwood ") + SEEDWOOD_VERSION_STRING);
  EXPECT_EQ(runScript(host, R"([{"click": "Help"}, {"click": "About Seedwood"}, {"wait_frames": 2}])"), "");
  EXPECT_TRUE(app().view.help.about);
  const RegisteredItem* v = findItem("##about.version");
  ASSERT_NE(v, nullptr) << "the About window is drawn";
  EXPECT_EQ(runScript(host, R"([{"click": "Help"}, {"click": "Getting started"}, {"wait_frames": 1}])"), "");
  EXPECT_TRUE(app().view.help.gettingStarted);
}

// ---------------------------------------------------------------------------------------------
// Opening a broken file to repair it

/// oak.json with its first level's trunk length out of range (and `children` of level 0 when `two`).
fs::path brokenOak(const fs::path& dir, bool two = false) {
  std::string text = readAll(kPresets / "species" / "oak.json");
  const auto replace = [&](const std::string& a, const std::string& b) {
    const size_t at = text.find(a);
    ASSERT_NE(at, std::string::npos) << a;
    text.replace(at, a.size(), b);
  };
  replace("\"length\": 3.6", "\"length\": -4");
  if (two) replace("\"children\": 6", "\"children\": 900");
  const fs::path out = dir / "species" / "oak.json";
  std::ofstream(out, std::ios::binary) << text;
  return out;
}

TEST_F(Workflow, ABrokenSpeciesFileOpensForRepairWithItsProblemsListedAndCannotBeSavedUntilFixed) {
  const fs::path dir = presetCopy("repair_species");
  const fs::path oak = brokenOak(dir, true);
  ASSERT_FALSE(core::loadSceneFile(oak.string())) << "the strict loader refuses it";
  ASSERT_TRUE(openInApp(app(), oak.string()));
  const Document& doc = app().document;
  ASSERT_EQ(doc.repairs.size(), 2u) << core::formatErrors(doc.repairs);
  EXPECT_EQ(doc.repairs[0].pointer, "/trunk/length");
  EXPECT_EQ(doc.repairs[1].pointer, "/levels/0/children");
  EXPECT_EQ(doc.forest.species[0].params.trunkLength, -4.0f) << "the value is kept to be fixed";
  EXPECT_NE(app().messages.modalTitle.find("for repair"), std::string::npos);
  EXPECT_NE(app().messages.modalText.find("/levels/0/children"), std::string::npos) << app().messages.modalText;
  frames(2);
  // The fields are marked (the Species panel draws scene.problems red) and the tree is the defaults'.
  ASSERT_EQ(app().scene.problems.size(), 1u);
  EXPECT_EQ(app().scene.problems[0].size(), 2u);
  EXPECT_EQ(app().scene.applied.species[0].params, core::SpeciesParams{});
  EXPECT_EQ(app().scene.forest.treeCount(), 1u);

  // Not saved while broken: the file stays as it was.
  const std::string before = readAll(oak);
  app().messages = {};
  EXPECT_FALSE(saveFromApp(app(), ""));
  EXPECT_NE(app().messages.modalText.find("/trunk/length"), std::string::npos) << app().messages.modalText;
  EXPECT_EQ(readAll(oak), before);

  // Fixed in the panel's edit path: it saves and loads strictly again.
  app().document.forest.species[0].params.trunkLength = 3.0f;
  app().document.forest.species[0].params.level[0].children = 6;
  app().messages = {};
  ASSERT_TRUE(saveFromApp(app(), "")) << app().messages.modalText;
  const auto back = core::loadSceneFile(oak.string());
  ASSERT_TRUE(back) << core::formatErrors(back.errors());
  EXPECT_EQ(back.value().forest.species[0].params.trunkLength, 3.0f);
}

TEST_F(Workflow, AForestWhoseSpeciesFileIsBrokenOpensForRepairInTheBackgroundToo) {
  const fs::path dir = presetCopy("repair_forest");
  brokenOak(dir);
  const std::string grove = (dir / "forests" / "grove.json").string();
  app().backgroundOpen = true;
  startOpen(app(), grove);
  for (int i = 0; i < 2000 && app().opening; ++i) host.frame();
  ASSERT_EQ(app().document.path, grove) << app().messages.modalText;
  ASSERT_EQ(app().document.repairs.size(), 1u);
  EXPECT_NE(app().document.repairs[0].file.find("oak.json"), std::string::npos) << "names the species file";
  EXPECT_NE(app().messages.modalTitle.find("for repair"), std::string::npos);
  frames(1);
  size_t invalid = 0;
  for (const auto& p : app().scene.problems) invalid += p.empty() ? 0 : 1;
  EXPECT_EQ(invalid, 1u) << "only the oak is marked";
  EXPECT_EQ(app().scene.forest.treeCount(), app().document.forest.trees.size()) << "every tree is generated";
}

TEST_F(Workflow, FilesThatAreNotTheFormatStillGiveTheError) {
  const fs::path dir = tempDir("repair_not_format");
  const std::pair<const char*, const char*> cases[] = {
      {"text.json", "this is not json"},
      {"other.json", R"({"format": "something.else", "version": 1})"},
      {"typed.json", R"({"format": "seedwood.species", "version": 1, "trunk": {"length": "long"}})"},
  };
  for (const auto& [name, text] : cases) {
    const fs::path p = dir / name;
    std::ofstream(p, std::ios::binary) << text;
    app().messages = {};
    EXPECT_FALSE(openInApp(app(), p.string())) << name;
    EXPECT_NE(app().messages.modalTitle.find("Could not open"), std::string::npos) << name;
    EXPECT_TRUE(app().document.repairs.empty());
  }
}

/// forests/grove.json with forest-level numbers out of range: tree 3's scale 0, tree 1 at x = 1e9, the
/// first wind's radius 0, the global wind's turbulence 50 and the camera's field of view 1 degree.
fs::path brokenGrove(const fs::path& dir) {
  const fs::path grove = dir / "forests" / "grove.json";
  core::Json j = core::Json::parse(readAll(grove));
  j["trees"][3]["scale"] = 0;
  j["trees"][1]["position"][0] = 1e9;
  j["winds"][0]["radius"] = 0;
  j["globalWind"]["turbulence"] = 50;
  j["camera"]["fovY"] = 1;
  std::ofstream(grove, std::ios::binary) << j.dump(2);
  return grove;
}

TEST(ForestValueProblems, ListTheReadersRangesAndRunTheDefaultsInstead) {
  const fs::path dir = presetCopy("forest_values");
  const fs::path grove = brokenGrove(dir);
  const auto strict = core::loadSceneFile(grove.string());
  ASSERT_FALSE(strict) << "the strict loader refuses it";
  std::vector<core::LoadError> repairs;
  const auto lenient = core::loadSceneFile(grove.string(), 1, {}, &repairs);
  ASSERT_TRUE(lenient) << core::formatErrors(lenient.errors());
  const core::ForestDesc& f = lenient.value().forest;
  // The reader's messages in repair mode and the validator's on the kept values are the same list.
  const std::vector<core::LoadError> again = core::forestValueProblems(f, grove.string());
  EXPECT_EQ(again, repairs) << core::formatErrors(repairs) << "\n--\n" << core::formatErrors(again);
  std::vector<std::string> pointers;
  for (const core::LoadError& e : repairs) pointers.push_back(e.pointer);
  EXPECT_EQ(pointers, (std::vector<std::string>{"/camera/fovY", "/trees/1/position/0", "/trees/3/scale", "/winds/0/radius",
                                                 "/globalWind/turbulence"}));
  EXPECT_NE(repairs[2].message.find("must be in [0.01, 100], got 0"), std::string::npos) << repairs[2].message;
  EXPECT_EQ(f.trees[3].transform.scale, 0.0f) << "kept to be fixed";
  // What runs meanwhile: each such number at its default, the rest untouched.
  const core::ForestDesc runs = core::withForestValuesInRange(f);
  EXPECT_TRUE(core::forestValueProblems(runs).empty());
  EXPECT_EQ(runs.trees[3].transform.scale, core::TreeInstance{}.transform.scale);
  EXPECT_EQ(runs.trees[1].transform.position.x, 0.0f);
  EXPECT_EQ(runs.trees[1].transform.position.y, f.trees[1].transform.position.y);
  EXPECT_EQ(runs.winds[0].radius, core::WindPrimitive{}.radius);
  EXPECT_EQ(runs.globalWind.turbulence, core::GlobalWind{}.turbulence);
  EXPECT_EQ(runs.camera.fovY, core::Camera{}.fovY);
  EXPECT_EQ(runs.trees[0], f.trees[0]);
  // A NaN or infinity written in code is out of every range too.
  core::ForestDesc nan = runs;
  nan.trees[0].transform.yaw = std::nanf("");
  nan.winds[0].force.y = INFINITY;
  EXPECT_EQ(core::forestValueProblems(nan).size(), 2u);
  EXPECT_TRUE(core::forestValueProblems(core::withForestValuesInRange(nan)).empty());
}

TEST_F(Workflow, AForestWithTreeAndWindValuesOutOfRangeOpensForRepairAndCannotBeSavedUntilFixed) {
  const fs::path dir = presetCopy("repair_forest_values");
  const fs::path grove = brokenGrove(dir);
  const std::string before = readAll(grove);
  ASSERT_TRUE(openInApp(app(), grove.string())) << app().messages.modalText;
  ASSERT_EQ(app().document.repairs.size(), 5u) << core::formatErrors(app().document.repairs);
  EXPECT_NE(app().messages.modalTitle.find("for repair"), std::string::npos);
  EXPECT_NE(app().messages.modalText.find("/trees/3/scale"), std::string::npos) << app().messages.modalText;
  EXPECT_EQ(app().document.forest.trees[3].transform.scale, 0.0f);
  frames(2);
  EXPECT_EQ(app().forestProblems.size(), 5u);
  EXPECT_EQ(app().scene.forest.treeCount(), 12u) << "every tree is generated";
  EXPECT_EQ(app().scene.applied.trees[3].transform.scale, 1.0f) << "tree 3 runs at the default scale";
  EXPECT_EQ(app().scene.applied.winds[0].radius, core::WindPrimitive{}.radius);
  EXPECT_GT(app().view.camera.fovY, 5.0f) << "the view uses a camera in range";

  // The fields are marked: the Inspector lists the tree's problems.
  app().selection = Selection{Selection::Kind::Tree, 3, app().document.forest.trees[3].species};
  app().view.map.trees = {3};
  frames(2);
  EXPECT_NE(findItem("Inspector/##forest-problems"), nullptr);
  app().selection = Selection{Selection::Kind::Tree, 0, 0};
  app().view.map.trees = {0};
  frames(2);
  EXPECT_EQ(findItem("Inspector/##forest-problems"), nullptr) << "tree 0 has none";

  // Not saved while out of range.
  app().messages = {};
  EXPECT_FALSE(saveFromApp(app(), ""));
  EXPECT_NE(app().messages.modalText.find("/winds/0/radius"), std::string::npos) << app().messages.modalText;
  EXPECT_EQ(readAll(grove), before);

  // Fixed: it saves and loads strictly.
  core::ForestDesc& f = app().document.forest;
  f.trees[3].transform.scale = 0.8f;
  f.trees[1].transform.position.x = 3.0f;
  f.winds[0].radius = 6.0f;
  f.globalWind.turbulence = 0.3f;
  f.camera.fovY = 45.0f;
  frames(1);
  EXPECT_TRUE(app().forestProblems.empty());
  EXPECT_EQ(app().scene.applied.trees[3].transform.scale, 0.8f) << "the fixed value runs";
  app().messages = {};
  ASSERT_TRUE(saveFromApp(app(), "")) << app().messages.modalText;
  const auto back = core::loadSceneFile(grove.string());
  ASSERT_TRUE(back) << core::formatErrors(back.errors());
  EXPECT_EQ(back.value().forest.trees[3].transform.scale, 0.8f);
}

TEST_F(Workflow, AForestWithValuesOutOfRangeOpensInTheBackgroundWithTheDefaultsRunning) {
  const fs::path dir = presetCopy("repair_forest_values_bg");
  const fs::path grove = brokenGrove(dir);
  app().backgroundOpen = true;
  startOpen(app(), grove.string());
  for (int i = 0; i < 2000 && app().opening; ++i) host.frame();
  ASSERT_EQ(app().document.path, grove.string()) << app().messages.modalText;
  EXPECT_EQ(app().document.repairs.size(), 5u);
  EXPECT_EQ(app().scene.forest.treeCount(), 12u);
  EXPECT_EQ(app().scene.applied.trees[3].transform.scale, 1.0f);
}

TEST_F(Workflow, AForestValueOfTheWrongTypeIsStillAnError) {
  const fs::path dir = presetCopy("repair_forest_type");
  const fs::path grove = dir / "forests" / "grove.json";
  core::Json j = core::Json::parse(readAll(grove));
  j["trees"][3]["scale"] = "large";
  std::ofstream(grove, std::ios::binary) << j.dump(2);
  EXPECT_FALSE(openInApp(app(), grove.string()));
  EXPECT_NE(app().messages.modalTitle.find("Could not open"), std::string::npos);
  EXPECT_NE(app().messages.modalText.find("/trees/3/scale"), std::string::npos) << app().messages.modalText;
}

TEST(RepairCommand, TheCommandLineOpensABrokenFileForRepairAndRefusesANonSeedwoodFile) {
  const fs::path dir = presetCopy("repair_cli");
  const fs::path oak = brokenOak(dir);
  const Outcome broken = seedwood_test::runSeedwood("edit " + quoted(oak) + " --headless --frames 1");
  EXPECT_EQ(broken.code, 0) << broken.out;
  EXPECT_NE(broken.out.find("for repair"), std::string::npos) << broken.out;
  EXPECT_NE(broken.out.find("/trunk/length"), std::string::npos) << broken.out;
  const fs::path junk = dir / "junk.json";
  std::ofstream(junk) << "[1, 2, 3]";
  const Outcome bad = seedwood_test::runSeedwood("edit " + quoted(junk) + " --headless --frames 1");
  EXPECT_NE(bad.code, 0) << bad.out;
  EXPECT_NE(bad.out.find("junk.json"), std::string::npos) << bad.out;
  const fs::path grove = brokenGrove(dir);
  const Outcome forest = seedwood_test::runSeedwood("edit " + quoted(grove) + " --headless --frames 1");
  EXPECT_EQ(forest.code, 0) << forest.out;
  EXPECT_NE(forest.out.find("for repair"), std::string::npos) << forest.out;
  EXPECT_NE(forest.out.find("/trees/3/scale"), std::string::npos) << forest.out;
}

TEST(Recovery, AnotherLiveEditorsFileIsNotOfferedAndBecomesStaleWhenItsOwnerDiesOrItsPidIsReused) {
  const fs::path dir = presetCopy("recovery_owner");
  const fs::path recovery = dir / "recovery";
  auto opened = openDocument((dir / "forests" / "grove.json").string());
  ASSERT_TRUE(opened);
  Document doc = std::move(opened).value();
  doc.forest.trees[0].seed = 31;
  const pid_t child = fork();  // stands for another editor: a process that runs until killed
  ASSERT_GE(child, 0);
  if (child == 0) {
    execl("/bin/sleep", "sleep", "120", static_cast<char*>(nullptr));
    _exit(127);
  }
  ProcessIdentity owner{child, 0, currentProcess().host};
  for (int i = 0; i < 100 && owner.startTime == 0; ++i) {
    owner.startTime = processStartTime(child);
    usleep(10000);
  }
  EXPECT_TRUE(processAlive(owner));
  std::string error;
  ASSERT_TRUE(writeRecovery(recoveryFileFor(recovery.string(), doc.path, child), doc, &error, owner)) << error;
  // The same pid with another start time: the pid was reused by an unrelated process, the owner is gone.
  ProcessIdentity reused = owner;
  reused.startTime += 12345;
  Document other = doc;
  other.path = (dir / "forests" / "other.json").string();
  ASSERT_TRUE(writeRecovery(recoveryFileFor(recovery.string(), other.path, child), other, &error, reused)) << error;
  // Two editors on the same document write two files (the pid in the name).
  EXPECT_NE(recoveryFileFor(recovery.string(), doc.path, child), recoveryFileFor(recovery.string(), doc.path, child + 1));

  Autosave a;
  a.directory = recovery.string();
  ASSERT_EQ(findRecoveries(a), 1u) << "only the file whose owner is gone";
  EXPECT_EQ(a.offered[0].documentPath, other.path);
  EXPECT_EQ(a.offered[0].owner.pid, child);

  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  EXPECT_FALSE(processAlive(owner));
  ASSERT_EQ(findRecoveries(a), 2u) << "stale once its owner died";
}

}  // namespace
}  // namespace seedwood::editor
