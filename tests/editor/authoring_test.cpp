// The authoring tools driven headless through the real UI (buttons found with widgets/ui_probe.h):
// soft-range sliders, reset, randomize with locks, the size meter, and the document they leave behind.
#include <algorithm>
#include <cmath>
#include <deque>
#include <string>
#include <type_traits>

#include <gtest/gtest.h>

#include "run_script.h"
#include "app/app.h"
#include "app/headless_host.h"
#include "app/scatter_trees.h"
#include "wind/trajectory.h"
#include "io/species_binary.h"
#include "species/param_table.h"
#include "species/validate_species.h"
#include "widgets/field_pointer.h"
#include "widgets/param_slider.h"
#include "widgets/randomize_species.h"
#include "widgets/reset_species.h"
#include "widgets/ui_probe.h"

namespace seedwood::editor {
namespace {

const std::string kOak = std::string(SEEDWOOD_PRESETS_DIR) + "/species/oak.json";

/// A tall host on the oak species (a one-tree forest) (so the Species panel shows its first sections), cheap rendering.
class Authoring : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(seedwood_test::startHost(host, 1100, 820, 0.05f));
    ASSERT_TRUE(openInApp(app(), kOak)) << app().messages.modalText;
    app().clock.playing = false;
    frames(2);
  }
  App& app() { return host.app(); }
  void frames(int n, const HeadlessInput& in = {}) {
    for (int i = 0; i < n; ++i) host.frame(in);
  }
  /// Presses and releases mouse button `button` over the probed item `name`; false if it was not drawn.
  bool click(const std::string& name, int button = 0) {
    const auto rect = widgets::findProbe(name);
    if (!rect) return false;
    clickAt(rect->center(), button);
    return true;
  }
  /// Hovers `p` (screen px) for a frame, then presses and releases mouse button `button` there (Ctrl held if
  /// `ctrl`); returns the input, released, for the frames that follow.
  HeadlessInput clickAt(glm::vec2 p, int button = 0, bool ctrl = false) {
    HeadlessInput in;
    in.mouse = p;
    in.ctrl = ctrl;
    host.frame(in);  // hover
    in.buttons[button] = true;
    host.frame(in);
    in.buttons[button] = false;
    host.frame(in);
    return in;
  }
  /// Adds a wind disk at the camera target (selected) and frames the map on it.
  void addWindOnMap() {
    app().actions.push_back({EditAction::Kind::AddWind, 0, 0, {}});
    frames(1);
    app().view.map.fitted = false;
    frames(2);
  }
  core::SpeciesEntry& species() { return app().document.forest.species[app().selection.species]; }
  HeadlessHost host;
};

/// Calls f(value, info, pointer) for every number (float) field of `s`, levels included.
template <class F>
void forEachNumber(const core::SpeciesParams& s, F f) {
  core::visitSpeciesFields(s, [&](const auto& v, const core::FieldInfo& info) {
    if constexpr (std::is_same_v<std::remove_cvref_t<decltype(v)>, float>) f(v, info, widgets::fieldPointer(info));
    if constexpr (std::is_same_v<std::remove_cvref_t<decltype(v)>, core::Color>) {
      f(v.r, info, widgets::fieldPointer(info) + "/0");
      f(v.g, info, widgets::fieldPointer(info) + "/1");
      f(v.b, info, widgets::fieldPointer(info) + "/2");
    }
  });
  for (int l = 0; l < s.levels; ++l) {
    core::visitLevelFields(s.level[static_cast<size_t>(l)], [&](const auto& v, const core::FieldInfo& info) {
      if constexpr (std::is_same_v<std::remove_cvref_t<decltype(v)>, float>) f(v, info, widgets::fieldPointer(info, l));
    });
  }
}

TEST(SoftRanges, LieInsideTheHardRangesAndLogRangesArePositive) {
  const core::SpeciesParams s;
  int numbers = 0;
  forEachNumber(s, [&](float, const core::FieldInfo& info, const std::string& pointer) {
    ++numbers;
    EXPECT_GE(info.uiMin, info.min) << pointer;
    EXPECT_LE(info.uiMax, info.max) << pointer;
    EXPECT_LT(info.uiMin, info.uiMax) << pointer;
    if (info.scale == core::FieldScale::Log) {
      EXPECT_GT(info.uiMin, 0.0) << pointer;
    }
  });
  EXPECT_GT(numbers, 30);
}

TEST(SoftRanges, FineDragMovesATenthAndStaysInTheHardRange) {
  core::FieldInfo info{"trunk", "length", "L", "m", 0.1, 60, 0.5, 30, "", core::FieldScale::Linear};
  const float plain = 10.0f + 100.0f / 200.0f * 29.5f;  // a 100 px drag over a 200 px slider
  EXPECT_NEAR(widgets::fineDragValue(10.0f, 100.0f, 200.0f, info), 10.0f + (plain - 10.0f) * 0.1f, 1e-4);
  EXPECT_EQ(widgets::fineDragValue(59.9f, 1e6f, 200.0f, info), 60.0f) << "clamped to the hard range, not the soft";
  info.scale = core::FieldScale::Log;
  const float up = widgets::fineDragValue(1.0f, 200.0f, 200.0f, info);  // a whole width: a tenth of the decades
  EXPECT_NEAR(std::log(up), 0.1 * std::log(30.0 / 0.5), 1e-4);
}

TEST_F(Authoring, AValueOutsideTheSoftRangeIsKeptOnOpenAndDraw) {
  ASSERT_LT(30.0, 50.0);
  species().params.trunkLength = 50.0f;  // inside the hard range [0.1, 60], above the slider's 30
  species().params.level[0].children = 40.0f;
  commitEdit(app());
  const size_t steps = app().history.undo.size();
  frames(5);
  EXPECT_EQ(species().params.trunkLength, 50.0f) << "drawing the slider never clamps";
  EXPECT_EQ(species().params.level[0].children, 40.0f);
  EXPECT_EQ(app().history.undo.size(), steps);
}

TEST_F(Authoring, RightClickResetsOneParameterAsOneUndoStep) {
  const core::SpeciesParams before = species().params;
  ASSERT_NE(before.trunkLength, core::SpeciesParams{}.trunkLength);
  ASSERT_TRUE(click("field:/trunk/length", 1)) << "the trunk length slider is drawn";
  ASSERT_TRUE(click("menu:reset")) << "the context menu opened";
  frames(1);
  EXPECT_EQ(species().params.trunkLength, core::SpeciesParams{}.trunkLength);
  core::SpeciesParams expected = before;
  expected.trunkLength = core::SpeciesParams{}.trunkLength;
  EXPECT_EQ(species().params, expected) << "only that parameter";
  ASSERT_EQ(app().history.undo.size(), 1u);
  undoEdit(app());
  EXPECT_EQ(species().params, before);
}

TEST_F(Authoring, ResetASectionRestoresEveryFieldOfItOnly) {
  core::SpeciesParams s = app().document.forest.species[0].params;
  const core::SpeciesParams before = s;
  EXPECT_TRUE(widgets::resetSpeciesFields(s, "/levels/1"));
  EXPECT_EQ(s.level[1], core::LevelParams{});
  EXPECT_EQ(s.level[0], before.level[0]);
  EXPECT_EQ(s.trunkLength, before.trunkLength);
  EXPECT_EQ(s.name, before.name);
  EXPECT_TRUE(widgets::resetSpeciesFields(s, "/trunk"));
  EXPECT_EQ(s.trunkLength, core::SpeciesParams{}.trunkLength);
  EXPECT_EQ(s.trunkDiameter, core::SpeciesParams{}.trunkDiameter);
  EXPECT_EQ(s.leafSize, before.leafSize);
  EXPECT_FALSE(widgets::resetSpeciesFields(s, "/trunk")) << "nothing left to change";
}

TEST_F(Authoring, RandomizeWithOneLockChangesEveryFieldButTheLockedOne) {
  app().view.authoring.speciesPanel.locks.pointers = {"/trunk/length"};
  const core::SpeciesParams before = species().params;
  ASSERT_TRUE(click("species.randomize"));
  frames(1);
  const core::SpeciesParams& after = species().params;
  EXPECT_EQ(after.trunkLength, before.trunkLength) << "locked";
  EXPECT_EQ(after.name, before.name);
  EXPECT_EQ(after.levels, before.levels);
  int changed = 0, total = 0;
  std::vector<float> old;
  forEachNumber(before, [&](float v, const core::FieldInfo&, const std::string&) { old.push_back(v); });
  size_t i = 0;
  forEachNumber(after, [&](float v, const core::FieldInfo& info, const std::string& pointer) {
    const float was = old[i++];
    if (pointer == "/trunk/length") return;
    ++total;
    if (v != was) {
      ++changed;
    } else {
      ADD_FAILURE() << pointer << " kept " << v;
    }
    EXPECT_GE(v, info.uiMin) << pointer;
    EXPECT_LE(v, info.uiMax) << pointer;
    if (info.scale == core::FieldScale::Integer) {
      EXPECT_EQ(v, std::round(v)) << pointer;
    }
  });
  EXPECT_EQ(changed, total);
  EXPECT_TRUE(core::validateSpecies(after).empty()) << core::validateSpecies(after)[0].message;
  ASSERT_EQ(app().history.undo.size(), 1u) << "one randomize, one undo step";
  undoEdit(app());
  EXPECT_EQ(species().params, before);
}

TEST(Randomize, IsDeterministicRespectsSectionLocksAndStaysEditable) {
  core::SpeciesParams a, b;
  widgets::ParamLocks locks;
  locks.pointers = {"/levels/0"};
  widgets::randomizeSpecies(a, locks, 42);
  widgets::randomizeSpecies(b, locks, 42);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.level[0], core::LevelParams{}) << "the locked section is untouched";
  EXPECT_NE(a.level[1], core::LevelParams{});
  for (uint64_t seed = 0; seed < 200; ++seed) {
    core::SpeciesParams s;
    s.levels = 4;
    widgets::randomizeSpecies(s, {}, seed);
    ASSERT_TRUE(core::validateSpecies(s).empty()) << "seed " << seed << ": " << core::validateSpecies(s)[0].message;
    const core::SpeciesCounts c = core::estimateMaxCounts(s);
    EXPECT_LE(c.branches, widgets::kRandomMaxBranches) << seed;
    EXPECT_LE(c.leaves, widgets::kRandomMaxLeaves) << seed;
  }
  core::SpeciesParams only;
  widgets::randomizeSpecies(only, {}, 7, "/leaves");
  EXPECT_EQ(only.trunkLength, core::SpeciesParams{}.trunkLength) << "a section randomize leaves the others";
  EXPECT_NE(only.leafSize, core::SpeciesParams{}.leafSize);
}

TEST_F(Authoring, SizeMeterBytesAreTheBinarySeed) {
  const size_t bytes = core::encodeSpeciesBinary(species().params).size();
  EXPECT_GT(bytes, 50u);
  EXPECT_LE(bytes, core::kMaxSpeciesBinaryBytes);
  ASSERT_TRUE(widgets::findProbe("species.size").has_value()) << "the meter is drawn in the Species panel";
}

}  // namespace
}  // namespace seedwood::editor

namespace seedwood::editor {
namespace {

/// Drags the left button from screen point `a` to `b` in `steps` frames, with modifiers.
void drag(HeadlessHost& host, glm::vec2 a, glm::vec2 b, int steps = 8, bool shift = false) {
  HeadlessInput in;
  in.shift = shift;
  in.mouse = a;
  host.frame(in);
  in.buttons[0] = true;
  host.frame(in);
  for (int i = 1; i <= steps; ++i) {
    in.mouse = a + (b - a) * (static_cast<float>(i) / static_cast<float>(steps));
    host.frame(in);
  }
  in.buttons[0] = false;
  host.frame(in);
}

bool onCanvas(const widgets::MapView& v, glm::vec2 s) {
  return s.x > v.canvasOrigin.x + 2 && s.y > v.canvasOrigin.y + 2 && s.x < v.canvasOrigin.x + v.canvasSize.x - 2 &&
         s.y < v.canvasOrigin.y + v.canvasSize.y - 2;
}

TEST_F(Authoring, NewSpeciesFromDefaultsAndDeleteIsRefusedWhileTreesUseIt) {
  ASSERT_EQ(app().document.forest.species.size(), 1u);
  AuthoringEdit fresh;
  fresh.kind = AuthoringEdit::Kind::NewSpecies;
  app().view.authoring.edits.push_back(fresh);
  frames(1);
  ASSERT_EQ(app().document.forest.species.size(), 2u);
  EXPECT_EQ(app().document.forest.species[1].params, core::SpeciesParams{}) << "the table's defaults";
  EXPECT_NE(app().document.forest.species[1].id, app().document.forest.species[0].id);
  EXPECT_EQ(app().history.undo.size(), 1u);

  // The oak has a tree: its Delete button is disabled, and a scripted delete is refused with the reason.
  app().selection = {Selection::Kind::Species, 0, 0};
  frames(1);
  ASSERT_TRUE(click("inspector.species.delete"));
  EXPECT_EQ(app().document.forest.species.size(), 2u);
  AuthoringEdit remove;
  remove.kind = AuthoringEdit::Kind::RemoveSpecies;
  remove.index = 0;
  app().view.authoring.edits.push_back(remove);
  frames(1);
  EXPECT_EQ(app().document.forest.species.size(), 2u);
  EXPECT_NE(app().messages.status.find("1 tree uses it: #0"), std::string::npos) << app().messages.status;

  // The new one is unused: deleted, one undo step, undone.
  app().selection = {Selection::Kind::Species, 1, 1};
  frames(1);
  ASSERT_TRUE(click("inspector.species.delete"));
  frames(1);
  EXPECT_EQ(app().document.forest.species.size(), 1u);
  EXPECT_EQ(app().history.undo.size(), 2u);
  undoEdit(app());
  EXPECT_EQ(app().document.forest.species.size(), 2u);
}

TEST_F(Authoring, ScatterOf50TreesFillsTheRectangleWithTheSpacingKept) {
  ASSERT_TRUE(click("map.tool.scatter-rect"));
  ASSERT_EQ(app().view.map.tool, widgets::MapTool::ScatterRect);
  app().view.authoring.scatter.count = 50;
  app().view.authoring.scatter.spacing = 1.2f;
  app().view.authoring.scatter.seed = 77;
  const core::ForestDesc before = app().document.forest;
  const glm::vec2 lo{-8.0f, -6.0f}, hi{8.0f, 6.0f};
  const glm::vec2 a = widgets::mapToScreen(app().view.map, lo), b = widgets::mapToScreen(app().view.map, hi);
  ASSERT_TRUE(onCanvas(app().view.map, a) && onCanvas(app().view.map, b)) << "zoom the map to fit the region";
  // The corners land on whole pixels: the region is what the cursor dragged.
  const glm::vec2 wa = widgets::mapToWorld(app().view.map, glm::floor(a)), wb = widgets::mapToWorld(app().view.map, glm::floor(b));
  drag(host, a, b);
  frames(1);
  const auto& trees = app().document.forest.trees;
  ASSERT_EQ(trees.size(), before.trees.size() + 50) << app().messages.status;
  EXPECT_EQ(app().history.undo.size(), 1u) << "one scatter, one undo step";
  const glm::vec2 rlo = glm::min(wa, wb), rhi = glm::max(wa, wb);
  for (size_t i = before.trees.size(); i < trees.size(); ++i) {
    const glm::vec2 p(trees[i].transform.position);
    EXPECT_TRUE(p.x >= rlo.x && p.x <= rhi.x && p.y >= rlo.y && p.y <= rhi.y) << i << ": " << p.x << ", " << p.y;
    EXPECT_EQ(trees[i].species, app().selection.species);
    for (size_t j = 0; j < i; ++j) {
      EXPECT_GE(glm::distance(p, glm::vec2(trees[j].transform.position)), 1.2f) << i << " vs " << j;
    }
  }
  // Deterministic from the scatter seed.
  ScatterRequest again = app().view.authoring.scatter;
  again.a = wa;
  again.b = wb;
  again.species = {app().selection.species};
  const ScatterResult r = scatterTrees(before, again);
  ASSERT_EQ(r.trees.size(), 50u);
  EXPECT_TRUE(std::equal(r.trees.begin(), r.trees.end(), trees.begin() + static_cast<long>(before.trees.size())));
  undoEdit(app());
  EXPECT_EQ(app().document.forest, before);
}

TEST_F(Authoring, BoxSelectThenDeleteRemovesTheTreesInsideAsOneStep) {
  ScatterRequest s;
  s.a = {-8.0f, -6.0f};
  s.b = {8.0f, 6.0f};
  s.count = 12;
  s.spacing = 2.0f;
  s.species = {0};
  AuthoringEdit e;
  e.kind = AuthoringEdit::Kind::Scatter;
  e.scatter = s;
  app().view.authoring.edits.push_back(e);
  frames(2);
  ASSERT_EQ(app().document.forest.trees.size(), 13u);
  const size_t steps = app().history.undo.size();
  // Frame ±17 m, and start the box well clear of every crown (a press on a tree would drag it).
  widgets::MapView& view = app().view.map;
  view.center = {0.0f, 0.0f};
  view.pixelsPerMetre = std::min(view.canvasSize.x, view.canvasSize.y) / 34.0f;
  frames(1);
  const glm::vec2 lo{-15.0f, -12.0f}, hi{0.0f, 12.0f};  // the left half
  const glm::vec2 a = widgets::mapToScreen(app().view.map, glm::vec2(lo.x, hi.y));
  const glm::vec2 b = widgets::mapToScreen(app().view.map, glm::vec2(hi.x, lo.y));
  ASSERT_TRUE(onCanvas(app().view.map, a) && onCanvas(app().view.map, b));
  size_t inside = 0;
  for (const core::TreeInstance& t : app().document.forest.trees) {
    const glm::vec2 p(t.transform.position);
    if (p.x > lo.x + 0.3f && p.x < hi.x - 0.3f && p.y > lo.y && p.y < hi.y) ++inside;
  }
  ASSERT_GE(inside, 2u);
  drag(host, a, b);
  EXPECT_GE(app().view.map.trees.size(), inside);
  EXPECT_LE(app().view.map.trees.size(), inside + 2) << "boundary trees may go either way";
  const size_t selected = app().view.map.trees.size();
  HeadlessInput in;
  in.key = 261;  // GLFW_KEY_DELETE
  host.frame(in);
  frames(1);
  EXPECT_EQ(app().document.forest.trees.size(), 13u - selected);
  EXPECT_EQ(app().history.undo.size(), steps + 1) << "one delete of the selection, one undo step";
}

TEST_F(Authoring, DraggingAWindRadiusHandleChangesTheRadiusAsOneUndoStep) {
  addWindOnMap();
  ASSERT_EQ(app().selection.kind, Selection::Kind::Wind);
  const core::WindPrimitive w = app().document.forest.winds[0];
  const size_t steps = app().history.undo.size();
  const glm::vec2 centre = core::trajectoryCenter(w.trajectory, app().clock.time);
  const glm::vec2 grip = widgets::mapToScreen(app().view.map, centre + glm::vec2(w.radius, 0.0f));
  ASSERT_TRUE(onCanvas(app().view.map, grip));
  drag(host, grip, grip + glm::vec2(25.0f, 0.0f));
  const float expected = w.radius + 25.0f / app().view.map.pixelsPerMetre;
  EXPECT_NEAR(app().document.forest.winds[0].radius, expected, 2.0f / app().view.map.pixelsPerMetre);
  EXPECT_EQ(app().document.forest.winds[0].force, w.force) << "only the radius";
  EXPECT_EQ(app().document.forest.winds[0].trajectory, w.trajectory);
  EXPECT_EQ(app().history.undo.size(), steps + 1) << "one drag, one undo step";
  undoEdit(app());
  EXPECT_EQ(app().document.forest.winds[0].radius, w.radius);
}

TEST_F(Authoring, ClickingAWindPathInsertsAKeyAndRightClickDeletesIt) {
  addWindOnMap();
  const core::Trajectory path = app().document.forest.winds[0].trajectory;
  ASSERT_EQ(path.keys.size(), 2u);
  // A third of the way along the straight path, off the disk's centre and handles.
  const glm::vec2 p = glm::mix(path.keys[0].center, path.keys[1].center, 0.7f);
  const glm::vec2 s = widgets::mapToScreen(app().view.map, p);
  ASSERT_TRUE(onCanvas(app().view.map, s));
  app().clock.time = 0.0;
  HeadlessInput in = clickAt(s);
  const core::Trajectory& now = app().document.forest.winds[0].trajectory;
  ASSERT_EQ(now.keys.size(), 3u);
  EXPECT_GT(now.keys[1].time, now.keys[0].time);
  EXPECT_LT(now.keys[1].time, now.keys[2].time);
  EXPECT_NEAR(glm::distance(now.keys[1].center, p), 0.0f, 2.0f / app().view.map.pixelsPerMetre);
  const size_t steps = app().history.undo.size();
  in.buttons[1] = true;
  host.frame(in);
  in.buttons[1] = false;
  host.frame(in);
  EXPECT_EQ(app().document.forest.winds[0].trajectory.keys.size(), 2u) << "right-click deletes the key";
  EXPECT_EQ(app().history.undo.size(), steps + 1);
}

TEST_F(Authoring, PlaceToolPutsATreeWhereClicked) {
  ASSERT_TRUE(click("map.tool.place"));
  const glm::vec2 target{5.0f, -3.0f};
  const glm::vec2 s = glm::floor(widgets::mapToScreen(app().view.map, target));
  ASSERT_TRUE(onCanvas(app().view.map, s));
  const size_t n = app().document.forest.trees.size();
  clickAt(s);
  ASSERT_EQ(app().document.forest.trees.size(), n + 1);
  const glm::vec2 at(app().document.forest.trees.back().transform.position);
  EXPECT_NEAR(glm::distance(at, widgets::mapToWorld(app().view.map, s)), 0.0f, 1e-3f);
  EXPECT_EQ(app().selection.kind, Selection::Kind::Tree);
}

}  // namespace
}  // namespace seedwood::editor

// ---------------------------------------------------------------------------------------------
// The variation gallery (app/variation_gallery.h) and the curated seed list.

#include <filesystem>

#include "app/thumbnail_renderer.h"
#include "app/variation_gallery.h"
#include "io/species_io.h"
#include "widgets/param_steps.h"

namespace seedwood::editor {
namespace {

class Gallery : public Authoring {
 protected:
  GalleryState& gallery() { return app().view.authoring.gallery; }
  uint64_t renders() { return gallery().thumbnails ? gallery().thumbnails->renders() : 0; }
  bool allShown() {
    return gallery().cells.size() == static_cast<size_t>(kGalleryCells) &&
           std::all_of(gallery().cells.begin(), gallery().cells.end(), [](const GalleryCell& c) { return c.shown == c.key; });
  }
  /// Opens the gallery with the Species panel's button and runs frames until every thumbnail is drawn,
  /// checking that no frame draws more than one.
  void openAndSettle() {
    ASSERT_TRUE(click("species.gallery"));
    ASSERT_TRUE(gallery().open);
    settle();
  }
  void settle() {
    for (int i = 0; i < 40 && !allShown(); ++i) {
      const uint64_t before = renders();
      frames(1);
      ASSERT_LE(renders() - before, 1u) << "at most one thumbnail per frame";
    }
    ASSERT_TRUE(allShown());
    frames(1);
  }
};

/// Share of pixels that differ from the top-left one (the sky): a drawn tree covers part of its thumbnail.
double coverage(const std::vector<uint8_t>& px) {
  size_t differ = 0;
  for (size_t i = 0; i + 3 < px.size(); i += 4) {
    int d = 0;
    for (int k = 0; k < 3; ++k) d += std::abs(int(px[i + k]) - int(px[px.size() - 4 + k]));
    differ += d > 30 ? 1 : 0;
  }
  return static_cast<double>(differ) / static_cast<double>(px.size() / 4);
}

TEST_F(Gallery, ShowsSixteenSeedsDrawnOneAFrameAndEachADifferentTree) {
  ASSERT_NO_FATAL_FAILURE(openAndSettle());
  EXPECT_EQ(renders(), static_cast<uint64_t>(kGalleryCells));
  const std::vector<uint32_t> seeds = gallerySeeds(species().params, 0);
  for (int i = 0; i < kGalleryCells; ++i) EXPECT_EQ(gallery().cells[static_cast<size_t>(i)].seed, seeds[static_cast<size_t>(i)]);
  const std::vector<uint8_t> a = gallery().thumbnails->readRgba(gallery().cells[0].key);
  const std::vector<uint8_t> b = gallery().thumbnails->readRgba(gallery().cells[1].key);
  ASSERT_EQ(a.size(), 160u * 160u * 4u);
  EXPECT_GT(coverage(a), 0.05) << "a tree is drawn, not only sky and ground";
  EXPECT_NE(a, b) << "two seeds, two trees";
  frames(5);
  EXPECT_EQ(renders(), static_cast<uint64_t>(kGalleryCells)) << "nothing is redrawn while nothing changes";
}

TEST_F(Gallery, ClickingAThumbnailGivesItsSeedToTheSelectedTreeAsOneUndoStep) {
  app().selection = {Selection::Kind::Tree, 0, 0};
  ASSERT_NO_FATAL_FAILURE(openAndSettle());
  const uint32_t before = app().document.forest.trees[0].seed;
  const uint32_t seed = gallery().cells[5].seed;
  ASSERT_NE(seed, before);
  const size_t steps = app().history.undo.size();
  ASSERT_TRUE(click("gallery:5"));
  frames(1);
  EXPECT_EQ(app().document.forest.trees[0].seed, seed);
  EXPECT_EQ(app().document.forest.trees.size(), 1u);
  EXPECT_EQ(app().history.undo.size(), steps + 1);
  undoEdit(app());
  EXPECT_EQ(app().document.forest.trees[0].seed, before);
}

TEST_F(Gallery, AStarKeepsTheSeedInTheCuratedListWhichIsSavedAndShownFirst) {
  ASSERT_NO_FATAL_FAILURE(openAndSettle());
  const uint32_t seed = gallery().cells[3].seed;
  const size_t steps = app().history.undo.size();
  ASSERT_TRUE(click("gallery.star:3"));
  frames(1);
  ASSERT_EQ(species().params.curatedSeeds, std::vector<uint32_t>{seed});
  EXPECT_EQ(app().history.undo.size(), steps + 1) << "one undo step";
  EXPECT_EQ(gallery().cells[0].seed, seed) << "curated seeds come first";
  EXPECT_EQ(renders(), static_cast<uint64_t>(kGalleryCells)) << "starring changes no tree: the moved cells keep their pictures";

  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "seedwood_gallery_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "curated_oak.json").string();
  ASSERT_TRUE(saveFromApp(app(), path)) << app().messages.modalText << app().messages.status;
  const core::Expected<core::SpeciesParams> saved = core::loadSpeciesFile(path);
  ASSERT_TRUE(saved) << core::formatErrors(saved.errors());
  EXPECT_EQ(saved.value().curatedSeeds, std::vector<uint32_t>{seed});

  ASSERT_NO_FATAL_FAILURE(settle());
  ASSERT_TRUE(click("gallery.star:0"));  // the same seed, now first: unstar it
  frames(1);
  EXPECT_TRUE(species().params.curatedSeeds.empty());
  std::filesystem::remove_all(dir);
}

TEST_F(Gallery, EditingTheSpeciesRedrawsEveryThumbnailOneAFrame) {
  ASSERT_NO_FATAL_FAILURE(openAndSettle());
  const uint64_t before = renders();
  const std::vector<uint8_t> old = gallery().thumbnails->readRgba(gallery().cells[2].key);
  species().params.trunkLength *= 0.5f;
  commitEdit(app());
  frames(1);
  EXPECT_EQ(renders(), before + 1);
  ASSERT_NO_FATAL_FAILURE(settle());
  EXPECT_EQ(renders(), before + static_cast<uint64_t>(kGalleryCells));
  EXPECT_NE(gallery().thumbnails->readRgba(gallery().cells[2].key), old);
}

TEST_F(Gallery, ParameterModeStepsOneParameterAcrossItsSoftRangeAndAClickSetsIt) {
  gallery().mode = GalleryState::Mode::Parameter;
  gallery().parameter = "/trunk/length";
  ASSERT_NO_FATAL_FAILURE(openAndSettle());
  const uint32_t seed = app().document.forest.trees[0].seed;
  for (const GalleryCell& c : gallery().cells) EXPECT_EQ(c.seed, seed) << "the same seed everywhere";
  EXPECT_FLOAT_EQ(gallery().cells.front().value, 0.5f);   // the slider range of the trunk length
  EXPECT_FLOAT_EQ(gallery().cells.back().value, 30.0f);
  for (size_t i = 1; i < gallery().cells.size(); ++i) EXPECT_GT(gallery().cells[i].value, gallery().cells[i - 1].value);
  const size_t steps = app().history.undo.size();
  ASSERT_TRUE(click("gallery:15"));
  frames(1);
  EXPECT_EQ(species().params.trunkLength, 30.0f);
  EXPECT_EQ(app().history.undo.size(), steps + 1);
}

TEST(ParamSteps, StepLinearLogAndWholeValuesWithinTheSoftRange) {
  const core::SpeciesParams s;
  const std::vector<widgets::SteppableParam> params = widgets::steppableParams(s);
  ASSERT_FALSE(params.empty());
  for (const widgets::SteppableParam& p : params) {
    for (int i = 0; i < 16; ++i) {
      const float v = widgets::stepValue(p.info, i, 16);
      EXPECT_GE(v, p.info.min) << p.pointer;
      EXPECT_LE(v, p.info.max) << p.pointer;
      core::SpeciesParams t = s;
      (void)widgets::setParamValue(t, p.pointer, v);
      EXPECT_EQ(widgets::paramValue(t, p.pointer), v) << p.pointer;
      if (p.info.scale == core::FieldScale::Integer) {
        EXPECT_EQ(v, std::round(v)) << p.pointer;
      }
    }
  }
  const core::FieldInfo log{"trunk", "length", "L", "m", 0.1, 60, 0.5, 30, "", core::FieldScale::Log};
  EXPECT_NEAR(widgets::stepValue(log, 1, 3), std::sqrt(0.5 * 30.0), 0.02) << "the geometric middle";
  EXPECT_FALSE(widgets::paramValue(s, "/leaves/color").has_value()) << "colours are not stepped";
  EXPECT_FALSE(widgets::paramValue(s, "/levels/3/angle").has_value()) << "levels not in use are not stepped";
}

TEST(GallerySeeds, CuratedFirstThenFreshDistinctSmallSeeds) {
  core::SpeciesParams s;
  s.curatedSeeds = {42, 7};
  const std::vector<uint32_t> seeds = gallerySeeds(s, 0);
  ASSERT_EQ(seeds.size(), static_cast<size_t>(kGalleryCells));
  EXPECT_EQ(seeds[0], 42u);
  EXPECT_EQ(seeds[1], 7u);
  for (size_t i = 0; i < seeds.size(); ++i) {
    EXPECT_GE(seeds[i], 1u);
    EXPECT_LT(seeds[i], 1000000u);
    for (size_t k = 0; k < i; ++k) EXPECT_NE(seeds[i], seeds[k]);
  }
  EXPECT_NE(gallerySeeds(s, 1)[2], seeds[2]) << "another page, other fresh seeds";
  EXPECT_EQ(gallerySeeds(s, 0), seeds) << "deterministic";
}

}  // namespace
}  // namespace seedwood::editor

// ---------------------------------------------------------------------------------------------
// The preset browser (app/preset_browser.h).

#include <thread>

#include "app/preset_browser.h"

namespace seedwood::editor {
namespace {

class Presets : public Authoring {
 protected:
  PresetBrowserState& browser() { return app().view.authoring.presets; }
  size_t index(const std::string& stem) {
    for (size_t i = 0; i < browser().items.size(); ++i) {
      if (std::filesystem::path(browser().items[i].path).stem() == stem) return i;
    }
    return browser().items.size();
  }
  /// Frames until every preset has its thumbnail (made on a worker thread), at most ~60 s.
  bool settle() {
    for (int i = 0; i < 600; ++i) {
      frames(1);
      ThumbnailRenderer* t = app().view.authoring.gallery.thumbnails.get();
      const bool done = t && !browser().job && !browser().items.empty() &&
                        std::all_of(browser().items.begin(), browser().items.end(), [&](const PresetItem& p) {
                          return !p.error.empty() || t->texture(p.key) != 0;
                        });
      if (done) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return false;
  }
};

TEST_F(Presets, ShowEveryShippedSpeciesAndForestWithAThumbnail) {
  browser().open = true;
  ASSERT_TRUE(settle());
  EXPECT_EQ(presetFiles("species").size(), 6u);
  ASSERT_EQ(browser().items.size(), presetFiles("species").size() + presetFiles("forests").size());
  for (const PresetItem& p : browser().items) {
    EXPECT_TRUE(p.error.empty()) << p.path << ": " << p.error;
    EXPECT_FALSE(p.detail.empty()) << p.path;
    ASSERT_TRUE(widgets::findProbe("preset:" + std::to_string(&p - browser().items.data()))) << p.path;
    EXPECT_GT(coverage(app().view.authoring.gallery.thumbnails->readRgba(p.key)), 0.05) << p.path << " shows trees";
  }
  const size_t grove = index("grove");
  ASSERT_LT(grove, browser().items.size());
  EXPECT_TRUE(browser().items[grove].forest);
  EXPECT_NE(browser().items[grove].detail.find("12 trees"), std::string::npos) << browser().items[grove].detail;
}

TEST_F(Presets, NewSpeciesFromAPresetIsAnEmbeddedCopyAsOneUndoStep) {
  browser().open = true;
  frames(2);
  const size_t birch = index("birch");
  ASSERT_LT(birch, browser().items.size());
  const size_t steps = app().history.undo.size();
  ASSERT_TRUE(click("preset.new:" + std::to_string(birch)));
  frames(1);
  ASSERT_EQ(app().document.forest.species.size(), 2u);
  EXPECT_EQ(app().document.forest.species[1].params, core::loadSpeciesFile(browser().items[birch].path).value());
  EXPECT_TRUE(app().document.forest.species[1].path.empty()) << "embedded until saved";
  EXPECT_EQ(app().history.undo.size(), steps + 1);
  undoEdit(app());
  EXPECT_EQ(app().document.forest.species.size(), 1u);
}

TEST_F(Presets, OpenAForestAsksFirstWhenThereAreUnsavedChanges) {
  browser().open = true;
  frames(2);
  const size_t grove = index("grove");
  ASSERT_LT(grove, browser().items.size());
  ASSERT_TRUE(click("preset.open:" + std::to_string(grove)));
  frames(2);
  EXPECT_EQ(app().document.path, browser().items[grove].path);
  EXPECT_EQ(app().document.forest.trees.size(), 12u);
  species().params.trunkLength = 7.0f;  // now unsaved
  commitEdit(app());
  const size_t oak = index("oak");
  ASSERT_TRUE(click("preset.open:" + std::to_string(oak)));
  frames(1);
  EXPECT_TRUE(app().messages.confirmDiscard.has_value()) << "unsaved changes: asked first";
  EXPECT_EQ(app().document.path, browser().items[grove].path);
}

}  // namespace
}  // namespace seedwood::editor

// ---------------------------------------------------------------------------------------------
// The wind editor's ranges come from the wind field table (core/io/wind_field_table.h).

#include <imgui.h>

#include "io/wind_field_table.h"

namespace seedwood::editor {
namespace {

TEST_F(Authoring, AWindBeyondTheSlidersButInsideTheLoaderRangeIsShownAndKept) {
  core::WindPrimitive w;
  w.pulsation = 80.0f;   // slider 0..20, loader 0..100
  w.turbulence = 5.0f;   // slider 0..2, loader 0..10
  w.trajectory.speed = 50.0f;
  w.radius = 600.0f;
  app().document.forest.winds.push_back(w);
  commitEdit(app());
  app().selection = {Selection::Kind::Wind, 0, 0};
  const size_t steps = app().history.undo.size();
  frames(4);
  const core::WindPrimitive& shown = app().document.forest.winds[0];
  EXPECT_EQ(shown.pulsation, 80.0f);
  EXPECT_EQ(shown.turbulence, 5.0f);
  EXPECT_EQ(shown.trajectory.speed, 50.0f);
  EXPECT_EQ(shown.radius, 600.0f);
  EXPECT_EQ(app().history.undo.size(), steps) << "drawing the editor changes nothing";
  // And the document saves and loads back with them: the editor and the loader agree.
  core::ForestDesc embedded = app().document.forest;
  for (core::SpeciesEntry& s : embedded.species) s.path.clear();  // written inside the forest file
  const core::Expected<core::ForestDesc> back = core::parseForest(core::writeForest(embedded), "f.json", std::string());
  ASSERT_TRUE(back) << core::formatErrors(back.errors());
  EXPECT_EQ(back.value().winds[0], shown);
}

TEST_F(Authoring, CtrlClickTypesAPulsationAboveTheSliderUpToTheLoaderRange) {
  app().document.forest.winds.push_back(core::WindPrimitive{});
  commitEdit(app());
  app().selection = {Selection::Kind::Wind, 0, 0};
  frames(2);
  const auto slider = widgets::findProbe("wind:pulsation");
  ASSERT_TRUE(slider) << "the wind inspector shows the pulsation slider";
  const size_t steps = app().history.undo.size();
  HeadlessInput in = clickAt(slider->center(), 0, true);  // Ctrl+click: the slider becomes a text field, its text selected
  in.ctrl = false;
  for (const char c : std::string("80")) {
    ImGui::GetIO().AddInputCharacter(static_cast<unsigned>(c));
    host.frame(in);
  }
  in.key = 257;  // GLFW_KEY_ENTER
  host.frame(in);
  in.key = -1;
  frames(2, in);
  EXPECT_EQ(app().document.forest.winds[0].pulsation, 80.0f) << "typed above the slider's 20, inside the loader's 100";
  EXPECT_EQ(app().history.undo.size(), steps + 1);
}

}  // namespace
}  // namespace seedwood::editor

// ---------------------------------------------------------------------------------------------
// The branch-mode overlay (app/branch_mode_overlay.h).

#include "app/branch_mode_overlay.h"
#include "app/script/script_runner.h"

namespace seedwood::editor {
namespace {

/// Ctrl+drag on a branch of tree 0 (branchScreenPoint: depth 2 nearest the view's centre): pressed on it, then
/// dragged for `frames` frames; the input is returned still held.
HeadlessInput holdBranch(HeadlessHost& host, const App& app, int frames) {
  glm::vec2 px;
  EXPECT_TRUE(branchScreenPoint(app, 0, px));
  HeadlessInput in;
  in.mouse = px;
  in.ctrl = true;
  host.frame(in);
  in.buttons[0] = true;  // pressed on the branch, then dragged
  host.frame(in);
  for (int i = 1; i <= frames; ++i) {
    in.mouse = px + glm::vec2(5.0f * static_cast<float>(std::min(i, 6)), -3.0f * static_cast<float>(std::min(i, 6)));
    host.frame(in);
  }
  return in;
}

TEST_F(Authoring, TheModeOverlayColoursTheGrabbedTreesBranchesPhysical) {
  app().view.authoring.showBranchModes = true;
  frames(2);
  const std::array<int, 4> still = app().view.authoring.branchModeCounts;
  EXPECT_EQ(still[0], 0) << "nothing is physical before a grab";
  EXPECT_GT(still[2] + still[3], 0) << "the tree's branches are drawn";

  HeadlessInput in = holdBranch(host, app(), 6);  // Ctrl+drag on the branch, held while the overlay is looked at
  ASSERT_TRUE(app().view.grab.active) << "the branch is held";
  const std::array<int, 4> held = app().view.authoring.branchModeCounts;
  EXPECT_GT(held[0], 0) << "the grabbed branch and its ancestors are physical";
  std::vector<ModeSegment> segments;
  appendModeSegments(app().scene.forest, app().view.grab.tree, segments);
  ASSERT_LT(static_cast<size_t>(app().view.grab.branch), segments.size());
  EXPECT_EQ(segments[app().view.grab.branch].mode, legendIndex(core::BranchMode::Physical));
  EXPECT_EQ(segments[0].mode, legendIndex(core::BranchMode::Physical)) << "the partition is ancestor-closed: the trunk too";
  EXPECT_EQ(held[0] + held[1] + held[2] + held[3], still[0] + still[1] + still[2] + still[3]) << "every branch counted once";
  EXPECT_EQ(modeColor(0), IM_COL32(240, 70, 55, 255));
  in.buttons[0] = false;  // let go: the physical branches blend back to procedural
  host.frame(in);
  frames(2);
  EXPECT_GT(app().view.authoring.branchModeCounts[1] + app().view.authoring.branchModeCounts[0], 0)
      << "released: still integrated while settling and blending back";
}

}  // namespace
}  // namespace seedwood::editor

// ---------------------------------------------------------------------------------------------
// The species' physical response (Species panel, section Physics), the Plots window and walk mode.

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "app/plots_window.h"
#include "app/walk_mode.h"
#include "io/species_io.h"
#include "widgets/plot_history.h"

namespace seedwood::editor {
namespace {

TEST_F(Authoring, ThePhysicsSectionResetsAResponseFieldAsOneUndoStepAndSavesOnlyWhatDiffers) {
  species().params.physics.settleTime = 0.5f;
  commitEdit(app());
  frames(2);
  const size_t steps = app().history.undo.size();
  for (const char* key : {"stiffnessScale", "massScale", "dampingTime", "grabStrength", "settleTime", "blendTime"}) {
    EXPECT_TRUE(widgets::findProbe(std::string("field:/physics/") + key)) << key << " is drawn in the Physics section";
  }
  EXPECT_NE(core::writeSpecies(species().params).find("\"settleTime\": 0.5"), std::string::npos);
  // The section is the panel's last: scroll the panel until the field is on screen.
  const auto panel = widgets::findProbe("section:/trunk");
  ASSERT_TRUE(panel);
  for (int i = 0; i < 30 && widgets::findProbe("field:/physics/settleTime")->max.y > 780.0f; ++i) {
    HeadlessInput in;
    in.mouse = panel->center();
    in.wheel = -2;
    host.frame(in);
  }
  ASSERT_LT(widgets::findProbe("field:/physics/settleTime")->max.y, 780.0f);
  ASSERT_TRUE(click("field:/physics/settleTime", 1));
  ASSERT_TRUE(click("menu:reset")) << "the context menu opened";
  frames(1);
  EXPECT_EQ(species().params.physics, core::SpeciesPhysics{});
  EXPECT_EQ(app().history.undo.size(), steps + 1) << "one undo step";
  EXPECT_EQ(core::writeSpecies(species().params).find("\"physics\""), std::string::npos) << "defaults are not written";
  undoEdit(app());
  EXPECT_EQ(species().params.physics.settleTime, 0.5f);
}

TEST(PlotHistory, KeepsTheLastWindowOfSamplesAndMarks) {
  widgets::PlotHistory h;
  h.window = 10;
  for (int i = 0; i <= 200; ++i) {
    const float v[2] = {static_cast<float>(i), -static_cast<float>(i)};
    widgets::pushSample(h, 0.1 * i, v);
    if (i % 50 == 0) widgets::pushMark(h, 0.1 * i);
  }
  ASSERT_EQ(h.values.size(), 2u);
  EXPECT_NEAR(h.times.back(), 20.0, 1e-9);
  EXPECT_GE(h.times.front(), 10.0 - 1e-9);
  EXPECT_LE(h.times.front(), 10.1 + 1e-9);
  EXPECT_EQ(h.values[0].size(), h.times.size());
  EXPECT_EQ(h.marks.size(), 3u) << "the marks at 10, 15 and 20 s";
  float lo = 0, hi = 0;
  widgets::valueRange(h, 1.0f, lo, hi);
  EXPECT_EQ(lo, -200.0f);
  EXPECT_EQ(hi, 200.0f);
  const float v[2] = {1, 2};
  widgets::pushSample(h, 5.0, v);  // time went back: a fresh history
  EXPECT_EQ(h.times.size(), 1u);
  EXPECT_TRUE(h.marks.empty());
}

TEST_F(Authoring, ThePlotsFillAndMarkTheGrabbedBranchsModeSwitches) {
  app().view.authoring.plots.open = true;
  frames(5);
  const PlotsState& p = app().view.authoring.plots;
  EXPECT_GE(p.frameMs.times.size(), 5u);
  ASSERT_EQ(p.modes.values.size(), 4u);
  EXPECT_EQ(p.modes.values[0].back(), 0.0f) << "nothing physical before a grab";
  EXPECT_GT(p.modes.values[2].back() + p.modes.values[3].back(), 0.0f);
  EXPECT_EQ(p.switches, 0u);
  {
    float counted = 0, branches = 0;
    for (const std::deque<float>& v : p.modes.values) counted += v.back();
    const core::Forest& forest = app().scene.forest;
    for (uint32_t t = 0; t < forest.treeCount(); ++t) {
      if (forest.treeResident(core::TreeId{t})) branches += static_cast<float>(forest.skeleton(core::TreeId{t}).branches.size());
    }
    EXPECT_GT(branches, 0.0f);
    EXPECT_EQ(counted, branches) << "every branch of every resident tree counted once, in one mode";
  }
  EXPECT_TRUE(widgets::findProbe("plots.frame") && widgets::findProbe("plots.modes") && widgets::findProbe("plots.joint"));

  // Held through the App's grab (the viewport's Ctrl+drag calls the same), the Plots window open over the view.
  glm::vec2 px;
  ASSERT_TRUE(branchScreenPoint(app(), 0, px));
  ASSERT_TRUE(beginGrab(app(), px - app().view.viewportOrigin));
  HeadlessInput in;
  in.buttons[0] = true;  // held: the viewport keeps the grab while the button is down, dragging it to the cursor
  in.ctrl = true;
  for (int i = 1; i <= 12; ++i) {
    in.mouse = px + glm::vec2(4.0f * static_cast<float>(std::min(i, 6)), -3.0f);
    host.frame(in);
  }
  ASSERT_TRUE(app().view.grab.active);
  EXPECT_EQ(p.tree, app().view.grab.tree);
  EXPECT_EQ(p.branch, app().view.grab.branch) << "the plotted branch is the grabbed one";
  EXPECT_EQ(p.lastMode, 0) << "physical while held";
  EXPECT_GT(p.modes.values[0].back(), 0.0f);
  ASSERT_GE(p.switches, 1u) << "procedural -> physical marked";
  ASSERT_FALSE(p.joint.marks.empty());
  float moved = 0;
  for (const float v : p.joint.values[0]) moved = std::max(moved, std::fabs(v));
  for (const float v : p.joint.values[1]) moved = std::max(moved, std::fabs(v));
  EXPECT_GT(moved, 0.0f) << "the held branch's angles left rest";
  const core::BranchIndex held = app().view.grab.branch;
  endGrab(app());
  frames(3);
  EXPECT_EQ(p.branch, held) << "still the released branch";
  EXPECT_EQ(p.joint.times.size(), p.joint.values[0].size());
  EXPECT_LE(p.frameMs.times.back() - p.frameMs.times.front(), p.frameMs.window);
}

TEST(Walk, KeysMoveAlongTheHeadingAndTheCameraIsAtTheEye) {
  WalkState w;
  core::Camera orbit;
  orbit.yaw = 90;  // looking along +x
  enterWalk(w, orbit);
  const glm::vec3 eye0 = core::cameraEye(orbit);
  EXPECT_NEAR(w.position.x, eye0.x, 1e-4);
  EXPECT_NEAR(w.position.y, eye0.y, 1e-4);
  WalkInput in;
  in.forward = true;
  for (int i = 0; i < 60; ++i) stepWalk(w, in, 1.0f / 60.0f);  // one second at 1.5 m/s
  EXPECT_NEAR(w.position.x - eye0.x, w.speed, 1e-3);
  EXPECT_NEAR(w.position.y - eye0.y, 0.0f, 1e-3);
  in = {};
  in.right = true;
  in.run = true;
  stepWalk(w, in, 1.0f);  // heading +x: right is -y, three times the speed
  EXPECT_NEAR(w.position.y - eye0.y, -3.0f * w.speed, 1e-3);
  const core::Camera c = walkCamera(w, orbit);
  const glm::vec3 eye = core::cameraEye(c);
  EXPECT_NEAR(eye.x, w.position.x, 1e-4);
  EXPECT_NEAR(eye.y, w.position.y, 1e-4);
  EXPECT_NEAR(eye.z, w.eyeHeight, 1e-4);
  EXPECT_GT(c.target.x, eye.x) << "looks along the heading";
  in = {};
  in.lookPixels = {0, -1000};  // a long drag up: looks up, to the limit
  stepWalk(w, in, 0.0f);
  EXPECT_EQ(w.look, 80.0f);
  EXPECT_GT(walkCamera(w, orbit).target.z, w.eyeHeight);
  EXPECT_EQ(leaveWalk(w), orbit);
  EXPECT_FALSE(w.active);
}

TEST_F(Authoring, WalkModeMovesThePlayerWithWAndStillGrabs) {
  ASSERT_TRUE(click("viewport.walk"));
  const WalkState& w = app().view.authoring.walk;
  ASSERT_TRUE(w.active);
  EXPECT_NEAR(core::cameraEye(app().view.camera).z, w.eyeHeight, 1e-3) << "the viewport sees from the player's eye";
  frames(2);  // the player stands where the orbit eye was, the tree ahead: walk towards it with W
  const glm::vec2 before = w.position;
  HeadlessInput in;
  in.mouse = app().view.viewportOrigin + 0.5f * app().view.viewportSize;
  for (int i = 0; i < 10; ++i) {
    in.key = 'W';
    host.frame(in);
  }
  EXPECT_GT(glm::length(w.position - before), 0.01f) << "W walked";
  const glm::vec2 heading{std::sin(glm::radians(w.heading)), std::cos(glm::radians(w.heading))};
  EXPECT_GT(glm::dot(w.position - before, heading), 0.0f) << "forwards";
  frames(1);
  HeadlessInput held = holdBranch(host, app(), 6);
  EXPECT_TRUE(app().view.grab.active) << "Ctrl+drag grabs a branch from the player's eye; " << app().messages.status;
  held.buttons[0] = false;
  host.frame(held);
  in = {};
  in.mouse = app().view.viewportOrigin + 0.5f * app().view.viewportSize;
  in.key = 256;  // GLFW_KEY_ESCAPE
  host.frame(in);
  EXPECT_FALSE(w.active) << "Esc leaves walk mode";
  EXPECT_EQ(app().view.camera, app().view.authoring.walk.orbit) << "back to the orbit camera";
}

}  // namespace
}  // namespace seedwood::editor

// ---------------------------------------------------------------------------------------------
// The wind in the viewport (app/viewport_wind.h): the selected disk's handles and the labels.

#include "app/viewport_wind.h"

namespace seedwood::editor {
namespace {

bool inViewport(const App& app, glm::vec2 p) {
  const glm::vec2 o = app.view.viewportOrigin, s = app.view.viewportSize;
  return p.x > o.x + 10 && p.y > o.y + 10 && p.x < o.x + s.x - 10 && p.y < o.y + s.y - 40 && !onCanvas(app.view.map, p);
}

/// Adds a still wind disk at the camera target (selected), small enough that its handles are in view (4 m, force
/// 0.5: the arrow's tip 3.25 m from the centre), and lets the viewport draw them.
void addSelectedWind(App& app, HeadlessHost& host) {
  app.actions.push_back({EditAction::Kind::AddWind, 0, 0, {}});
  host.frame({});
  core::WindPrimitive& w = app.document.forest.winds.back();
  w.radius = 4.0f;
  w.force = {0.5f, 0.0f, 0.0f};
  w.trajectory.keys = {{0.0f, glm::vec2(app.view.camera.target)}};  // still, at the camera target
  commitEdit(app);
  for (int i = 0; i < 3; ++i) host.frame({});
}

TEST_F(Authoring, DraggingTheViewportRadiusHandleChangesTheRadiusAsOneUndoStep) {
  addSelectedWind(app(), host);
  ASSERT_EQ(app().selection.kind, Selection::Kind::Wind);
  const ViewportWindState& st = app().view.authoring.viewportWind;
  ASSERT_TRUE(st.handlesShown);
  const core::WindPrimitive w = app().document.forest.winds[0];
  const size_t steps = app().history.undo.size();
  const glm::vec2 grip = st.radiusHandle;
  ASSERT_TRUE(inViewport(app(), grip)) << grip.x << ", " << grip.y;
  glm::vec2 centre;
  ASSERT_TRUE(projectToScreen(app(), {core::trajectoryCenter(w.trajectory, app().clock.time), 0.06f}, centre));
  const glm::vec2 out = glm::normalize(grip - centre);
  drag(host, grip, grip + 30.0f * out);
  const core::WindPrimitive& now = app().document.forest.winds[0];
  EXPECT_GT(now.radius, w.radius + 0.1f) << "dragged outwards: a larger disk";
  EXPECT_EQ(now.force, w.force) << "only the radius";
  EXPECT_EQ(now.trajectory, w.trajectory);
  EXPECT_FALSE(app().view.grab.active) << "a handle drag grabs nothing";
  EXPECT_EQ(app().history.undo.size(), steps + 1) << "one drag, one undo step";
  undoEdit(app());
  EXPECT_EQ(app().document.forest.winds[0].radius, w.radius);
}

TEST_F(Authoring, DraggingTheViewportForceArrowAimsTheWindAsOneUndoStep) {
  addSelectedWind(app(), host);
  const ViewportWindState& st = app().view.authoring.viewportWind;
  ASSERT_TRUE(st.handlesShown);
  const core::WindPrimitive w = app().document.forest.winds[0];
  const core::Camera camera = app().view.camera;
  const size_t steps = app().history.undo.size();
  const glm::vec2 grip = st.forceHandle;
  ASSERT_TRUE(inViewport(app(), grip)) << grip.x << ", " << grip.y;
  drag(host, grip, grip + glm::vec2(0.0f, -40.0f));  // up the screen: away from the camera
  const core::WindPrimitive& now = app().document.forest.winds[0];
  EXPECT_NE(now.force, w.force);
  EXPECT_EQ(now.force.z, w.force.z) << "the arrow's plane is horizontal";
  EXPECT_EQ(now.radius, w.radius) << "only the force";
  EXPECT_EQ(app().view.camera, camera) << "the drag did not orbit";
  EXPECT_EQ(app().history.undo.size(), steps + 1);
  // The arrow is drawn where the handle was let go: its tip meets the cursor's ground point again.
  const glm::vec3 c{core::trajectoryCenter(now.trajectory, app().clock.time), 0.06f};
  glm::vec2 tip;
  ASSERT_TRUE(projectToScreen(app(), forceArrowTip(now, c), tip));
  EXPECT_LT(glm::length(tip - (grip + glm::vec2(0.0f, -40.0f))), 3.0f);
  undoEdit(app());
  EXPECT_EQ(app().document.forest.winds[0].force, w.force);
}

TEST_F(Authoring, ViewportWindLabelsNeverOverprint) {
  for (int i = 0; i < 6; ++i) app().actions.push_back({EditAction::Kind::AddWind, 0, 0, {}});
  frames(1);
  ASSERT_EQ(app().document.forest.winds.size(), 6u);
  for (core::WindPrimitive& w : app().document.forest.winds) {
    w.trajectory.keys = {{0.0f, glm::vec2(app().view.camera.target)}};  // all six at one place: their names collide
  }
  commitEdit(app());
  frames(2);
  const std::vector<glm::vec4>& labels = app().view.authoring.viewportWind.labels;
  ASSERT_GE(labels.size(), 3u) << "the sock's and several winds' labels are drawn";
  for (size_t a = 0; a < labels.size(); ++a) {
    for (size_t b = 0; b < a; ++b) {
      const bool overlap = labels[a].x < labels[b].z && labels[a].z > labels[b].x && labels[a].y < labels[b].w &&
                           labels[a].w > labels[b].y;
      EXPECT_FALSE(overlap) << "labels " << a << " and " << b;
    }
  }
}

}  // namespace
}  // namespace seedwood::editor

// ---------------------------------------------------------------------------------------------
// The stiffness overlay (app/stiffness_overlay.h).

#include "app/stiffness_overlay.h"
#include "forest/forest.h"

namespace seedwood::editor {
namespace {

TEST_F(Authoring, TheStiffnessOverlayRampsFromTheTwigsToTheTrunk) {
  app().view.authoring.showStiffness = true;
  frames(2);
  const std::array<float, 2> range = app().view.authoring.stiffnessRange;
  EXPECT_GT(range[0], 0.0f);
  EXPECT_GT(range[1], 100.0f * range[0]) << "twigs are orders of magnitude softer than the trunk";
  std::vector<StiffnessSegment> segments;
  appendStiffnessSegments(app().scene.forest, core::TreeId{0}, segments);
  ASSERT_GT(segments.size(), 10u);
  // The trunk is the stiffest branch of its tree, and each depth is softer on average than the one above.
  float stiffest = 0;
  std::array<double, 8> sum{};
  std::array<int, 8> count{};
  for (const StiffnessSegment& s : segments) {
    stiffest = std::max(stiffest, s.stiffness);
    sum[std::min(s.depth, 7)] += s.stiffness;
    ++count[std::min(s.depth, 7)];
  }
  EXPECT_EQ(segments[0].stiffness, stiffest);
  for (int d = 1; d < 8 && count[d] > 0; ++d) EXPECT_LT(sum[d] / count[d], sum[d - 1] / count[d - 1]) << "depth " << d;
  // The ramp: blue at the soft end, yellow at the stiff end, on a log scale.
  EXPECT_EQ(stiffnessPosition(range[0], range[0], range[1]), 0.0f);
  EXPECT_EQ(stiffnessPosition(range[1], range[0], range[1]), 1.0f);
  EXPECT_NEAR(stiffnessPosition(std::sqrt(range[0] * range[1]), range[0], range[1]), 0.5f, 1e-3f);
  EXPECT_EQ(stiffnessColor(0.0f), IM_COL32(70, 110, 235, 255));
  EXPECT_EQ(stiffnessColor(1.0f), IM_COL32(250, 225, 60, 255));
}

TEST(StiffnessOverlay, FollowsTheSpeciesStiffnessScale) {
  core::ForestDesc desc;
  desc.species.push_back(core::SpeciesEntry{"t", "", core::SpeciesParams{}});
  desc.trees.push_back(core::TreeInstance{0, 3, core::Transform{}});
  core::ForestDesc stiffer = desc;
  stiffer.species[0].params.physics.stiffnessScale = 2;
  core::Forest a(desc), b(stiffer);
  std::vector<StiffnessSegment> sa, sb;
  appendStiffnessSegments(a, core::TreeId{0}, sa);
  appendStiffnessSegments(b, core::TreeId{0}, sb);
  ASSERT_EQ(sa.size(), sb.size());
  ASSERT_FALSE(sa.empty());
  for (size_t i = 0; i < sa.size(); ++i) EXPECT_NEAR(sb[i].stiffness / sa[i].stiffness, 2.0f, 1e-5f) << i;
}

}  // namespace
}  // namespace seedwood::editor
