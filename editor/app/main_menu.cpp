#include <algorithm>
#include <filesystem>
#include <vector>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "app/export_pack.h"
#include "app/file_browser.h"
#include "app/help_menu.h"
#include "app/panels.h"
#include "app/recent_files.h"
#include "app/shortcuts.h"
#include "app/script/tracked_items.h"
#include "app/species_menu.h"
#include "export/export_gltf_window.h"

namespace seedwood::editor {
namespace {

void queue(App& app, EditAction::Kind kind, uint32_t index = 0) { app.actions.push_back(EditAction{kind, index, 0, {}}); }

void requestFileDialog(App& app, bool saving) {  // app/file_browser.h
  app.view.fileDialog.asForest = false;
  const std::string fallback = saving ? "untitled.forest.json" : std::string();
  openFileBrowser(app, saving ? FileBrowserPurpose::Save : FileBrowserPurpose::Open,
                  app.document.path.empty() ? fallback : app.document.path);
}

void runShortcut(App& app, ShortcutCommand command) {
  const bool tree = app.selection.kind == Selection::Kind::Tree;
  switch (command) {
    case ShortcutCommand::New: requestLeave(app, {EditAction::Kind::New, 0, 0, {}}); break;
    case ShortcutCommand::Open: requestFileDialog(app, false); break;
    case ShortcutCommand::Save:
      if (app.document.path.empty()) requestFileDialog(app, true); else queue(app, EditAction::Kind::Save);
      break;
    case ShortcutCommand::SaveAs: requestFileDialog(app, true); break;
    case ShortcutCommand::Quit: requestLeave(app, {EditAction::Kind::Quit, 0, 0, {}}); break;
    case ShortcutCommand::Undo: queue(app, EditAction::Kind::Undo); break;
    case ShortcutCommand::Redo: queue(app, EditAction::Kind::Redo); break;
    case ShortcutCommand::DuplicateTree:
      if (tree) queue(app, EditAction::Kind::DuplicateTree, app.selection.index);
      break;
    case ShortcutCommand::Delete:
      if (tree && app.view.map.trees.size() > 1) {
        app.view.authoring.edits.push_back({AuthoringEdit::Kind::DeleteTrees, 0, 0, {}, app.view.map.trees, {}, {}});
      } else if (tree) {
        queue(app, EditAction::Kind::RemoveTree, app.selection.index);
      }
      if (app.selection.kind == Selection::Kind::Wind) queue(app, EditAction::Kind::RemoveWind, app.selection.index);
      break;
    case ShortcutCommand::FrameAll: queue(app, EditAction::Kind::FrameAll); break;
    case ShortcutCommand::GrabTool:
      app.view.tool = app.view.tool == ViewportTool::Grab ? ViewportTool::Select : ViewportTool::Grab;
      break;
    case ShortcutCommand::PlayPause: app.clock.playing = !app.clock.playing; break;
    case ShortcutCommand::ShortcutSheet: app.view.help.shortcuts = true; break;
  }
}

/// The keys of the one shortcut table (app/shortcuts.h), never while a text field has the keyboard. The GLFW
/// backend indexes io.KeysDown by GLFW key codes (the headless host and scripts do the same).
void handleShortcuts(App& app) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;
  for (const Shortcut& s : keyboardShortcuts()) {
    if (s.ctrl == io.KeyCtrl && s.shift == io.KeyShift && ImGui::IsKeyPressed(s.key, false)) runShortcut(app, s.command);
  }
}

}  // namespace

void drawMainMenu(App& app) {
  handleShortcuts(app);
  if (ImGui::BeginMainMenuBar()) {
    if (tracked::BeginMenu("File")) {
      if (tracked::MenuItem("New", "Ctrl+N")) requestLeave(app, {EditAction::Kind::New, 0, 0, {}});
      if (tracked::MenuItem("Open...", "Ctrl+O")) requestFileDialog(app, false);
      if (tracked::BeginMenu("Open Recent", !app.recent.paths.empty())) {  // app/recent_files.h
        std::string chosen;
        for (const std::string& p : app.recent.paths) {
          std::error_code ec;
          if (tracked::MenuItem(p.c_str(), nullptr, false, std::filesystem::exists(p, ec))) chosen = p;
        }
        ImGui::Separator();
        if (tracked::MenuItem("Clear recent files")) clearRecentFiles(app.recent);
        if (!chosen.empty()) requestLeave(app, {EditAction::Kind::Open, 0, 0, chosen});
        ImGui::EndMenu();
      }
      if (tracked::MenuItem("Browse presets...")) app.view.authoring.presets.open = true;  // app/preset_browser.h
      if (tracked::MenuItem("Save", "Ctrl+S")) {
        if (app.document.path.empty()) requestFileDialog(app, true); else queue(app, EditAction::Kind::Save);
      }
      if (tracked::MenuItem("Save As...", "Ctrl+Shift+S")) requestFileDialog(app, true);
      if (tracked::MenuItem("Export glTF...")) openExportGltfWindow(app);  // export/export_gltf_window.h
      if (tracked::MenuItem("Export Seed Pack...")) exportSeedPackFromMenu(app);
      ImGui::Separator();
      drawNewSpeciesMenu(app);
      ImGui::Separator();
      if (tracked::MenuItem("Quit", "Ctrl+Q")) requestLeave(app, {EditAction::Kind::Quit, 0, 0, {}});
      ImGui::EndMenu();
    }
    if (tracked::BeginMenu("Edit")) {
      if (tracked::MenuItem("Undo", "Ctrl+Z", false, !app.history.undo.empty())) queue(app, EditAction::Kind::Undo);
      if (tracked::MenuItem("Redo", "Ctrl+Y", false, !app.history.redo.empty())) queue(app, EditAction::Kind::Redo);
      ImGui::Separator();
      if (tracked::MenuItem("Add tree")) queue(app, EditAction::Kind::AddTree, app.selection.species);
      const bool tree = app.selection.kind == Selection::Kind::Tree;
      if (tracked::MenuItem("Duplicate tree", "Ctrl+D", false, tree)) queue(app, EditAction::Kind::DuplicateTree, app.selection.index);
      if (tracked::MenuItem("Add wind")) queue(app, EditAction::Kind::AddWind);
      const bool removable = tree || app.selection.kind == Selection::Kind::Wind;
      if (tracked::MenuItem("Delete", "Del", false, removable)) {
        queue(app, tree ? EditAction::Kind::RemoveTree : EditAction::Kind::RemoveWind, app.selection.index);
      }
      ImGui::EndMenu();
    }
    if (tracked::BeginMenu("View")) {
      PanelVisibility& p = app.view.panels;
      tracked::MenuItem("Outliner", nullptr, &p.outliner);
      tracked::MenuItem("Species", nullptr, &p.species);
      tracked::MenuItem("Inspector", nullptr, &p.inspector);
      tracked::MenuItem("Map", nullptr, &p.map);
      if (tracked::BeginMenu("Map placement")) {  // app/layout.cpp
        drawMapPlacementItems(app);
        ImGui::EndMenu();
      }
      tracked::MenuItem("Timeline", nullptr, &p.timeline);
      tracked::MenuItem("Render settings", nullptr, &p.renderSettings);
      tracked::MenuItem("Variation gallery", nullptr, &app.view.authoring.gallery.open);
      tracked::MenuItem("Plots", nullptr, &app.view.authoring.plots.open);  // app/plots_window.h
      if (tracked::MenuItem("Reset layout")) {
        app.view.panels = PanelVisibility{};
        app.view.sizes = PanelSizes{};
      }
      ImGui::Separator();
      tracked::MenuItem("Wind disks", nullptr, &app.view.showWinds);
      tracked::MenuItem("Trajectories", nullptr, &app.view.showTrajectories);
      tracked::MenuItem("Selection outline", nullptr, &app.view.showSelection);
      AuthoringState& au = app.view.authoring;  // one overlay at a time
      if (tracked::MenuItem("Branch modes overlay", nullptr, &au.showBranchModes) && au.showBranchModes) {  // app/branch_mode_overlay.h
        au.showStiffness = false;
      }
      if (tracked::MenuItem("Stiffness overlay", nullptr, &au.showStiffness) && au.showStiffness) {  // app/stiffness_overlay.h
        au.showBranchModes = false;
      }
      ImGui::Separator();
      core::AnimationMode& mode = app.document.forest.animationMode;
      if (tracked::MenuItem("Animation: Seedwood default", nullptr, mode == core::AnimationMode::Default)) {
        mode = core::AnimationMode::Default;
        app.pendingCommit = true;
      }
      if (tracked::MenuItem("Animation: paper-faithful", nullptr, mode == core::AnimationMode::Faithful)) {
        mode = core::AnimationMode::Faithful;
        app.pendingCommit = true;
      }
      ImGui::Separator();
      if (tracked::MenuItem("Frame all", "F")) queue(app, EditAction::Kind::FrameAll);
      if (tracked::MenuItem("Store camera in document")) queue(app, EditAction::Kind::StoreCamera);
      ImGui::EndMenu();
    }
    drawHelpMenu(app);  // app/help_menu.h
    ImGui::EndMainMenuBar();
  }
  drawHelpWindows(app);

  drawExportGltfWindow(app);
}

}  // namespace seedwood::editor
