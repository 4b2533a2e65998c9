#pragma once
/// Every panel of the editor, one free function each, in menu order. Panels edit the document in place,
/// queue structural edits into `actions` and return what happened; they keep no state of their own.
#include <imgui.h>

#include "app/app.h"
#include "widgets/edit_result.h"

namespace seedwood::editor {

/// Screen rectangles of the fixed layout, computed once per frame from the display size.
struct PanelLayout {
  ImVec2 menuBar{0, 0};         ///< height only (y)
  ImVec2 leftPos, leftSize;     ///< Outliner (top) + Species (bottom)
  float outlinerHeight = 0;
  ImVec2 rightPos, rightSize;   ///< Inspector
  ImVec2 centrePos, centreSize; ///< Viewport
  ImVec2 mapPos, mapSize;       ///< Map, over the viewport's lower-right corner
  ImVec2 timelinePos, timelineSize;
  ImVec2 statusPos, statusSize;
};

/// The layout for a display of `display` pixels with the panels of `visible`.
[[nodiscard]] PanelLayout computeLayout(ImVec2 display, const PanelVisibility& visible, float fontSize);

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
