#pragma once
/// Every panel of the editor, one free function each, in menu order. Panels edit the document in place,
/// queue structural edits into `actions` and return what happened; they keep no state of their own.
#include <imgui.h>

#include "app/app.h"
#include "widgets/edit_result.h"

namespace seedwood::editor {

/// A screen rectangle of the layout, px from the top-left; empty (size 0) when the panel is not shown.
struct PanelRect {
  ImVec2 pos{0, 0}, size{0, 0};
  [[nodiscard]] bool shown() const { return size.x > 0.0f && size.y > 0.0f; }
  [[nodiscard]] ImVec2 max() const { return ImVec2(pos.x + size.x, pos.y + size.y); }
};

/// A bar between two panels that resizes them when dragged (app/layout.cpp).
struct Splitter {
  enum class Kind : uint8_t { Left, Right, Outliner, Map };
  Kind kind = Kind::Left;
  PanelRect rect;  ///< the gap between the two panels; empty when one of them is not shown
};

/// Font and style sizes the layout depends on (the theme's values at the UI scale).
struct LayoutMetrics {
  float fontSize = 15.0f;
  float framePaddingY = 4.0f;
  float itemSpacingY = 6.0f;
  float windowPaddingY = 8.0f;
  float itemSpacingX = 8.0f;
  float windowPaddingX = 10.0f;
};

/// Screen rectangles of the tiled layout, computed every frame from the display size, the shown panels and
/// the sizes set with the splitters. Docked rectangles never overlap (they may touch); only a floating map
/// lies over the viewport.
struct PanelLayout {
  float menuHeight = 0;
  PanelRect outliner, species, inspector, viewport, map, timeline, status;
  bool mapFloating = false;   ///< `map` is the floating window's first position
  bool mapCollapsed = false;  ///< `map` is a one-line bar that shows it again
  int timelineRows = 1;       ///< 2 when the viewport is too narrow for the scrub beside the other controls,
                              ///< 3 when the other controls do not fit one row either
  float leftWidth = 0, rightWidth = 0;     ///< columns as laid out (0: not shown)
  float columnTop = 0, columnBottom = 0;   ///< y range of the side columns
  float gap = 0;                           ///< px between tiled panels (the splitters' width)
  Splitter splitters[4];
};

/// The layout for a display of `display` pixels with the panels of `visible` and the user's `sizes`. Pure.
[[nodiscard]] PanelLayout computeLayout(ImVec2 display, const PanelVisibility& visible, const PanelSizes& sizes,
                                        const LayoutMetrics& metrics);
/// The metrics of the current ImGui style and font.
[[nodiscard]] LayoutMetrics currentLayoutMetrics();
/// What dragging `splitter` to the mouse position `mouse` sets in `sizes`. Pure.
void dragSplitter(PanelSizes& sizes, const PanelLayout& layout, Splitter::Kind splitter, ImVec2 mouse, ImVec2 display);
/// Draws the splitters of `layout` (hover highlight, resize cursor) and applies their drags; double-click
/// resets one to its default.
void drawSplitters(App& app, const PanelLayout& layout);
/// Begins the map's window for its placement: docked (a tiled panel), floating (movable, resizable) or
/// collapsed (a bar that shows it again, and false is returned). Always pair with ImGui::End().
bool beginMapPanel(App& app, const PanelLayout& layout);
/// The map's placement button and menu (dock left / right, float, collapse, hide), drawn in the map.
void drawMapPlacementButton(App& app);
/// The same choices as menu items (View > Map placement).
void drawMapPlacementItems(App& app);
/// SameLine when an item `width` px wide still fits on the current line of the window, else a new line:
/// toolbars that wrap instead of running out of their panel at large UI scales.
void sameLineOrWrap(float width, float spacing = -1.0f);
/// The width of a button labelled `label` in the current style.
[[nodiscard]] float buttonWidth(const char* label);

/// Begins a fixed, docked-looking window at `pos` with `size` (not movable or resizable; stays behind
/// popups); `floating` panels stay in front of the docked ones. Always pair with ImGui::End().
bool beginPanel(const char* name, ImVec2 pos, ImVec2 size, ImGuiWindowFlags extra = 0, bool floating = false);

/// File / Edit / View menus and their shortcuts.
void drawMainMenu(App& app);
/// Trees, winds and species of the document; click selects, buttons queue add/remove.
widgets::EditResult drawOutliner(App& app, const PanelLayout& layout);
/// The species panel of the selected species, with validation problems.
widgets::EditResult drawSpeciesWindow(App& app, const PanelLayout& layout);
/// Fields of the selection (tree, wind, species entry, global wind).
widgets::EditResult drawInspector(App& app, const PanelLayout& layout);
/// The 3D viewport: the scene image, camera controls, picking and grabbing.
void drawViewport(App& app, const PanelLayout& layout);
/// The 2D map of trees and winds.
widgets::EditResult drawMap(App& app, const PanelLayout& layout);
/// Play / pause, time scrub, speed, loop.
void drawTimeline(App& app, const PanelLayout& layout);
/// Lighting and detail of the viewport.
void drawRenderSettings(App& app);
/// fps, triangles, physical records, file and dirty mark, status message.
void drawStatusBar(App& app, const PanelLayout& layout);
/// The error modal of a failed open or save (Messages::modalTitle non-empty).
void drawMessageModal(App& app);

}  // namespace seedwood::editor
