// The editor's layout: tiled panels that never overlap at the usual window sizes and UI scales, toolbars
// whose items all fit, splitters that resize, and the map docked, floating or collapsed
// (app/layout.cpp). The pure layout is checked over many configurations; the drawn UI at each size and
// scale through the headless host (ImGui's own window rectangles and the item registry).
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include "app/headless_host.h"
#include "app/panels.h"
#include "app/script/item_registry.h"
#include "app/script/script_runner.h"
#include "app/theme.h"
#include "run_script.h"
#include "widgets/ui_probe.h"

namespace seedwood::editor {
namespace {

struct Size {
  int w, h;
};
constexpr Size kSizes[] = {{1280, 720}, {1600, 900}, {1920, 1080}};
constexpr float kScales[] = {1.0f, 1.5f, 2.0f};

/// Strict overlap: rectangles that only touch do not overlap.
bool overlap(ImVec2 amin, ImVec2 amax, ImVec2 bmin, ImVec2 bmax) {
  const float e = 0.5f;  // sub-pixel rounding
  return amin.x < bmax.x - e && bmin.x < amax.x - e && amin.y < bmax.y - e && bmin.y < amax.y - e;
}
bool overlap(const PanelRect& a, const PanelRect& b) { return overlap(a.pos, a.max(), b.pos, b.max()); }
bool inside(ImVec2 amin, ImVec2 amax, ImVec2 bmin, ImVec2 bmax) {
  const float e = 0.5f;
  return amin.x >= bmin.x - e && amin.y >= bmin.y - e && amax.x <= bmax.x + e && amax.y <= bmax.y + e;
}

LayoutMetrics metricsAt(float scale) {
  // The theme's values (app/theme.cpp) at `scale`.
  return LayoutMetrics{15.0f * scale, 4.0f * scale, 6.0f * scale, 8.0f * scale, 8.0f * scale, 10.0f * scale};
}

/// Every tiled rectangle of `l` with a name, the splitters included (a floating map is not tiled).
std::vector<std::pair<std::string, PanelRect>> tiled(const PanelLayout& l) {
  std::vector<std::pair<std::string, PanelRect>> out = {
      {"outliner", l.outliner}, {"species", l.species},   {"inspector", l.inspector}, {"viewport", l.viewport},
      {"timeline", l.timeline}, {"status", l.status}};
  if (!l.mapFloating) out.emplace_back("map", l.map);
  for (const Splitter& s : l.splitters) out.emplace_back("splitter " + std::to_string(static_cast<int>(s.kind)), s.rect);
  return out;
}

TEST(Layout, TiledPanelsNeverOverlapAtAnySizeScaleOrPlacement) {
  std::vector<PanelSizes> sizeCases;
  for (const MapPlacement p : {MapPlacement::Docked, MapPlacement::Collapsed, MapPlacement::Floating}) {
    for (const bool left : {false, true}) {
      PanelSizes s;
      s.map = p;
      s.mapLeft = left;
      sizeCases.push_back(s);
      s.leftWidth = 5000.0f;  // splitters dragged to absurd places
      s.rightWidth = 3000.0f;
      s.outlinerShare = 0.99f;
      s.mapShare = 0.95f;
      sizeCases.push_back(s);
      s.leftWidth = 1.0f;
      s.rightWidth = 1.0f;
      s.outlinerShare = 0.01f;
      s.mapShare = 0.05f;
      sizeCases.push_back(s);
    }
  }
  int checked = 0;
  for (const Size size : kSizes) {
    for (const float scale : kScales) {
      const ImVec2 display(static_cast<float>(size.w), static_cast<float>(size.h));
      const LayoutMetrics m = metricsAt(scale);
      for (int mask = 0; mask < 32; ++mask) {  // every subset of the hideable panels
        PanelVisibility v;
        v.outliner = mask & 1, v.species = mask & 2, v.inspector = mask & 4, v.map = mask & 8, v.timeline = mask & 16;
        for (const PanelSizes& s : sizeCases) {
          const PanelLayout l = computeLayout(display, v, s, m);
          const auto rects = tiled(l);
          const std::string where = std::to_string(size.w) + "x" + std::to_string(size.h) + " scale " +
                                    std::to_string(scale) + " panels " + std::to_string(mask);
          for (size_t i = 0; i < rects.size(); ++i) {
            if (!rects[i].second.shown()) continue;
            EXPECT_TRUE(inside(rects[i].second.pos, rects[i].second.max(), ImVec2(0, l.menuHeight), display))
                << rects[i].first << " leaves the window below the menu bar at " << where;
            for (size_t j = i + 1; j < rects.size(); ++j) {
              if (rects[j].second.shown() && overlap(rects[i].second, rects[j].second)) {
                ADD_FAILURE() << rects[i].first << " overlaps " << rects[j].first << " at " << where;
              }
            }
          }
          EXPECT_GE(l.viewport.size.x, std::min(m.fontSize * 16.0f, display.x * 0.4f) - 1.0f) << where;
          EXPECT_GT(l.viewport.size.y, m.fontSize * 10.0f) << where;
          EXPECT_EQ(v.outliner, l.outliner.shown()) << where;
          EXPECT_EQ(v.species, l.species.shown()) << where;
          EXPECT_EQ(v.inspector, l.inspector.shown()) << where;
          EXPECT_EQ(v.map, l.map.shown()) << where;
          if (l.mapFloating) {
            EXPECT_TRUE(inside(l.map.pos, l.map.max(), ImVec2(0, l.menuHeight), display)) << where;
          }
          ++checked;
        }
      }
    }
  }
  EXPECT_EQ(checked, 3 * 3 * 32 * 18);
}

TEST(Layout, DraggingASplitterMovesTheBorderToTheMouse) {
  const ImVec2 display(1600, 900);
  const LayoutMetrics m = metricsAt(1.0f);
  PanelSizes s;
  const PanelLayout before = computeLayout(display, PanelVisibility{}, s, m);
  dragSplitter(s, before, Splitter::Kind::Left, ImVec2(before.leftWidth + 120.0f, 400.0f), display);
  dragSplitter(s, before, Splitter::Kind::Right, ImVec2(display.x - before.rightWidth - 90.0f, 400.0f), display);
  const PanelLayout after = computeLayout(display, PanelVisibility{}, s, m);
  EXPECT_NEAR(after.outliner.size.x, before.outliner.size.x + 120.0f - 0.5f * before.gap, 1.0f);
  EXPECT_NEAR(after.inspector.size.x, before.inspector.size.x + 90.0f - 0.5f * before.gap, 1.0f);
  EXPECT_NEAR(after.viewport.size.x, before.viewport.size.x - 210.0f + before.gap, 2.0f);
  // The outliner / species border follows the mouse too.
  const float y = before.outliner.pos.y + 100.0f;
  dragSplitter(s, after, Splitter::Kind::Outliner, ImVec2(100.0f, y), display);
  const PanelLayout third = computeLayout(display, PanelVisibility{}, s, m);
  EXPECT_NEAR(third.outliner.max().y, y - 0.5f * third.gap, 1.5f);
}

TEST(Layout, TheUiScaleFollowsTheMonitorUnlessAsked) {
  EXPECT_EQ(chooseUiScale(0.0f, 2.0f), 2.0f);   // a HiDPI monitor
  EXPECT_EQ(chooseUiScale(0.0f, 1.25f), 1.25f);
  EXPECT_EQ(chooseUiScale(1.5f, 2.0f), 1.5f);   // --ui-scale overrides
  EXPECT_EQ(chooseUiScale(0.0f, 0.0f), 1.0f);   // unknown monitor
  EXPECT_EQ(chooseUiScale(0.0f, 8.0f), 3.0f);   // clamped
}

// ---------------------------------------------------------------------------------------------
// The drawn UI

/// The window `name`'s rectangle as ImGui laid it out in the last frame.
PanelRect windowRect(const char* name) {
  const ImGuiWindow* w = ImGui::FindWindowByName(name);
  if (w == nullptr || !w->WasActive) return {};
  return PanelRect{w->Pos, w->Size};
}

const RegisteredItem* item(const std::string& window, const std::string& label) {
  for (const RegisteredItem& i : registeredItems()) {
    if (i.window == window && i.label == label) return &i;
  }
  return nullptr;
}

/// `labels` are all drawn in `window`, inside it and not over each other.
void expectToolbarFits(const char* window, const std::vector<std::string>& labels, const std::string& where) {
  const PanelRect w = windowRect(window);
  ASSERT_TRUE(w.shown()) << window << " at " << where;
  std::vector<const RegisteredItem*> items;
  for (const std::string& label : labels) {
    const RegisteredItem* i = item(window, label);
    if (i == nullptr) {
      ADD_FAILURE() << window << "/" << label << " is not drawn (clipped away?) at " << where;
      continue;
    }
    EXPECT_TRUE(inside(ImVec2(i->min.x, i->min.y), ImVec2(i->max.x, i->max.y), w.pos, w.max()))
        << window << "/" << label << " sticks out of its panel at " << where;
    items.push_back(i);
  }
  for (size_t a = 0; a < items.size(); ++a) {
    for (size_t b = a + 1; b < items.size(); ++b) {
      const RegisteredItem& i = *items[a];
      const RegisteredItem& j = *items[b];
      EXPECT_FALSE(overlap(ImVec2(i.min.x, i.min.y), ImVec2(i.max.x, i.max.y), ImVec2(j.min.x, j.min.y),
                           ImVec2(j.max.x, j.max.y)))
          << window << ": " << i.label << " overlaps " << j.label << " at " << where;
    }
  }
}

TEST(Layout, TheDrawnPanelsAndToolbarsFitAtEachSizeAndScale) {
  for (const Size size : kSizes) {
    for (const float scale : kScales) {
      const std::string where = std::to_string(size.w) + "x" + std::to_string(size.h) + " scale " + std::to_string(scale);
      HeadlessHost host;
      std::string error;
      ASSERT_TRUE(host.create(size.w, size.h, &error, scale)) << error;
      host.app().view.render.shadows = false;
      host.warmUp();
      host.frame();
      const char* panels[] = {"Outliner", "Species", "Inspector", "Viewport", "Map", "Timeline", "##status"};
      for (size_t i = 0; i < std::size(panels); ++i) {
        const PanelRect a = windowRect(panels[i]);
        EXPECT_TRUE(a.shown()) << panels[i] << " at " << where;
        for (size_t j = i + 1; j < std::size(panels); ++j) {
          EXPECT_FALSE(overlap(a, windowRect(panels[j]))) << panels[i] << " overlaps " << panels[j] << " at " << where;
        }
      }
      expectToolbarFits("Viewport", {"Select", "Grab", "Winds", "Paths", "Modes", "Frame all", "##viewport.mode",
                                     "##viewport.hint"}, where);
      expectToolbarFits("Timeline", {"Pause", "|<", "##time", "##speed", "##duration", "Loop"}, where);
      expectToolbarFits("##status", {"##status.file", "##status.stats"}, where);
      // The scrub stays usable.
      if (const RegisteredItem* t = item("Timeline", "##time")) {
        EXPECT_GE(t->max.x - t->min.x, ImGui::GetFontSize() * 8.0f) << where;
      }
      // No field collapses: every item the panels register has room, the Species panel's id field and its
      // sliders room to type in, and the docked map room to draw.
      const float font = ImGui::GetFontSize();
      for (const RegisteredItem& i : registeredItems()) {
        for (const char* panel : {"Outliner", "Species", "Inspector", "Viewport", "Map", "Timeline"}) {
          if (i.window != panel) continue;
          EXPECT_GE(i.max.x - i.min.x, font * 0.8f) << panel << "/" << i.label << " has no width at " << where;
          EXPECT_GE(i.max.y - i.min.y, font * 0.8f) << panel << "/" << i.label << " has no height at " << where;
        }
      }
      const RegisteredItem* id = item("Species", "##species.id");
      ASSERT_NE(id, nullptr) << where;
      EXPECT_GE(id->max.x - id->min.x, font * 6.0f) << "the species id field at " << where;
      for (const char* field : {"field:/name", "field:/trunk/length"}) {
        const auto r = widgets::findProbe(field);
        ASSERT_TRUE(r.has_value()) << field << " at " << where;
        EXPECT_GE(r->max.x - r->min.x, font * 5.0f) << field << " at " << where;
        // Starts inside the panel (its label may be clipped on the right at UI scale 2: the field keeps half the
        // panel, widgets/species_panel.cpp; its rows may be scrolled out of view below).
        const PanelRect species = windowRect("Species");
        EXPECT_TRUE(r->min.x >= species.pos.x && r->min.x + font * 5.0f <= species.max().x) << field << " at " << where;
      }
      const RegisteredItem* canvas = item("Map", "##map.canvas");
      ASSERT_NE(canvas, nullptr) << where;
      EXPECT_GE(canvas->max.y - canvas->min.y, font * 5.0f) << "the docked map's drawing at " << where;
      EXPECT_GE(canvas->max.x - canvas->min.x, font * 7.0f) << "the docked map's drawing at " << where;
      // The map's tools (named by widgets/ui_probe.h) lie inside the map.
      const PanelRect map = windowRect("Map");
      for (const char* probe : {"map.tool.select", "map.tool.place", "map.tool.path", "map.tool.scatter-rect",
                                "map.tool.scatter-circle"}) {
        const auto r = widgets::findProbe(probe);
        ASSERT_TRUE(r.has_value()) << probe << " at " << where;
        EXPECT_TRUE(inside(ImVec2(r->min.x, r->min.y), ImVec2(r->max.x, r->max.y), map.pos, map.max()))
            << probe << " sticks out of the map at " << where;
      }
    }
  }
}

/// At most 400 frames: the layout scripts are short.
std::string runScript(HeadlessHost& host, const std::string& steps) {
  return seedwood_test::runScript(host, steps, 400);
}

TEST(Layout, TheMapFloatsOverTheViewportCollapsesAndDocksAgainFromItsMenu) {
  HeadlessHost host;
  std::string error;
  ASSERT_TRUE(host.create(1280, 720, &error)) << error;
  App& app = host.app();
  app.view.render.shadows = false;
  host.warmUp();
  // Docked by default: beside the viewport, so it never covers the viewport's hint line.
  EXPECT_EQ(app.view.sizes.map, MapPlacement::Docked);
  EXPECT_FALSE(overlap(windowRect("Map"), windowRect("Viewport")));

  EXPECT_EQ(runScript(host, R"([{"click": "Dock##map.placement"}, {"wait_frames": 1},
                                {"click": "Float over the viewport##map"}, {"wait_frames": 2}])"), "");
  EXPECT_EQ(app.view.sizes.map, MapPlacement::Floating);
  host.frame();
  const PanelRect floating = windowRect("Map##floating"), viewport = windowRect("Viewport");
  ASSERT_TRUE(floating.shown());
  EXPECT_TRUE(inside(floating.pos, floating.max(), viewport.pos, viewport.max()));
  const RegisteredItem* hint = item("Viewport", "##viewport.hint");
  ASSERT_NE(hint, nullptr);
  EXPECT_FALSE(overlap(floating.pos, floating.max(), ImVec2(hint->min.x, hint->min.y), ImVec2(hint->max.x, hint->max.y)))
      << "the floating map covers the viewport's hint line";
  // The viewport widens into the column the map left.
  EXPECT_GT(viewport.size.x, 700.0f);

  EXPECT_EQ(runScript(host, R"([{"click": "Map##floating/Dock##map.placement"}, {"wait_frames": 1},
                                {"click": "Collapse##map"}, {"wait_frames": 2}])"), "");
  EXPECT_EQ(app.view.sizes.map, MapPlacement::Collapsed);
  host.frame();
  const PanelRect bar = windowRect("Map##collapsed");
  ASSERT_TRUE(bar.shown());
  EXPECT_LE(bar.size.y, 2.5f * ImGui::GetFrameHeight());
  EXPECT_GT(windowRect("Inspector").size.y, 500.0f) << "the inspector takes the collapsed map's room";

  EXPECT_EQ(runScript(host, R"([{"click": "##map.expand"}, {"wait_frames": 2}])"), "");
  EXPECT_EQ(app.view.sizes.map, MapPlacement::Docked);
}

TEST(Layout, DraggingTheSplitterWithTheMouseResizesTheColumns) {
  HeadlessHost host;
  std::string error;
  ASSERT_TRUE(host.create(1280, 720, &error)) << error;
  host.app().view.render.shadows = false;
  host.warmUp();
  const float before = windowRect("Outliner").size.x;
  const float viewportBefore = windowRect("Viewport").size.x;
  EXPECT_EQ(runScript(host, R"([{"drag": "##split.left", "dx": 90, "dy": 0}, {"wait_frames": 2}])"), "");
  EXPECT_NEAR(windowRect("Outliner").size.x, before + 90.0f, 2.0f);
  EXPECT_NEAR(windowRect("Species").size.x, before + 90.0f, 2.0f);
  EXPECT_NEAR(windowRect("Viewport").size.x, viewportBefore - 90.0f, 2.0f);
}

}  // namespace
}  // namespace seedwood::editor
