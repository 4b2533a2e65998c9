#include <algorithm>
#include <cmath>

#include <imgui.h>

#include "app/branch_mode_overlay.h"
#include "app/stiffness_overlay.h"
#include "app/camera_controls.h"
#include "app/panels.h"
#include "app/scene_lines.h"
#include "app/viewport_wind.h"
#include "app/walk_mode.h"
#include "app/script/tracked_items.h"
#include "forest/picking.h"
#include "widgets/ui_probe.h"

namespace seedwood::editor {
namespace {

constexpr float kClickTravel = 4.0f;  // px: a press that moves less than this is a click

bool toolButton(const char* label, bool active, const char* tip) {
  if (active) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyle().Colors[ImGuiCol_SliderGrab]);
  const bool clicked = tracked::Button(label);
  if (active) ImGui::PopStyleColor();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tip);
  return clicked;
}

void toggleButton(const char* label, bool& value, const char* tip) {
  if (toolButton(label, value, tip)) value = !value;
}

void setWalking(App& app, bool on) {
  WalkState& w = app.view.authoring.walk;
  if (on && !w.active) {
    enterWalk(w, app.view.camera);
    app.view.camera = walkCamera(w, app.view.camera);
    app.messages.status = "Walk mode: W/A/S/D move, drag looks, Ctrl+drag grabs, Esc leaves";
  } else if (!on && w.active) {
    app.view.camera = leaveWalk(w);
    app.messages.status = "Orbit camera";
  }
}

void drawToolbar(App& app) {
  ViewState& v = app.view;
  if (toolButton("Select", v.tool == ViewportTool::Select, "Click a tree to select it, drag to orbit (Ctrl+drag grabs)")) {
    v.tool = ViewportTool::Select;
  }
  sameLineOrWrap(buttonWidth("Grab"), 2.0f);  // app/layout.cpp: the toolbar wraps instead of overflowing
  if (toolButton("Grab", v.tool == ViewportTool::Grab, "Drag a branch: physics takes over where you pull (G)")) {
    v.tool = ViewportTool::Grab;
  }
  sameLineOrWrap(buttonWidth("Winds"), 16.0f);
  toggleButton("Winds", v.showWinds, "Show wind disks and force arrows");
  sameLineOrWrap(buttonWidth("Paths"), 2.0f);
  toggleButton("Paths", v.showTrajectories, "Show wind trajectories and their keys");
  sameLineOrWrap(buttonWidth("Modes"), 2.0f);
  const bool modesBefore = v.authoring.showBranchModes, stiffnessBefore = v.authoring.showStiffness;
  toggleButton("Modes", v.authoring.showBranchModes,
               "Colour each branch by how it is animated now (the paper's Fig. 3):\n"
               "physical (red), blending back (orange), procedural (green), fixed (grey).\n"
               "The selected or grabbed tree, else every tree of a small forest.");
  if (v.authoring.showBranchModes && !modesBefore) v.authoring.showStiffness = false;  // one overlay at a time
  sameLineOrWrap(buttonWidth("Stiffness"), 2.0f);
  toggleButton("Stiffness", v.authoring.showStiffness,
               "Colour each branch by its joint stiffness k, softest blue to stiffest yellow (log scale):\n"
               "where a grab or the wind bends the tree most. Same trees as Modes.");
  if (v.authoring.showStiffness && !stiffnessBefore) v.authoring.showBranchModes = false;
  sameLineOrWrap(buttonWidth("Walk"), 2.0f);
  bool walking = v.authoring.walk.active;
  toggleButton("Walk", walking,
               "Walk through the forest as a player: W/A/S/D move (Shift runs), drag looks around,\n"
               "wheel sets the speed, Ctrl+drag grabs a branch, Esc leaves");
  widgets::probeLastItem("viewport.walk");
  if (walking != v.authoring.walk.active) setWalking(app, walking);
  sameLineOrWrap(buttonWidth("Frame all"), 16.0f);
  if (tracked::Button("Frame all")) app.actions.push_back({EditAction::Kind::FrameAll, 0, 0, {}});
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Fit the whole forest in the view (F)");
  const bool faithful = app.document.forest.animationMode == core::AnimationMode::Faithful;
  const char* mode = faithful ? "paper-faithful animation" : "Seedwood default animation";
  // Right-aligned after the buttons, or on a line of its own when it does not fit beside them.
  const float width = ImGui::CalcTextSize(mode).x;
  sameLineOrWrap(width + 16.0f);
  ImGui::SetCursorPosX(std::max(ImGui::GetCursorPosX(), ImGui::GetWindowContentRegionMax().x - width - 10.0f));
  ImGui::TextDisabled("%s", mode);
  registerItem("##viewport.mode");
}

void selectUnder(App& app, glm::vec2 px) {
  const core::Ray ray = core::cameraRay(app.view.camera, px.x, px.y, app.view.viewportSize.x, app.view.viewportSize.y);
  const std::optional<core::PickHit> hit = core::pickBranch(app.scene.forest, ray);
  if (hit && hit->tree.value < app.document.forest.trees.size()) {
    app.selection = {Selection::Kind::Tree, hit->tree.value, app.document.forest.trees[hit->tree.value].species};
  } else {
    app.selection = {Selection::Kind::None, 0, app.selection.species};
  }
}

void handleInput(App& app, glm::vec2 px, bool hovered, bool active) {
  ViewState& v = app.view;
  const ImGuiIO& io = ImGui::GetIO();
  const bool valid = io.MouseDelta.x > -1e6f && io.MouseDelta.y > -1e6f;
  const float dx = valid ? io.MouseDelta.x : 0.0f, dy = valid ? io.MouseDelta.y : 0.0f;

  if (ImGui::IsItemActivated() && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    const bool wantGrab = v.tool == ViewportTool::Grab || io.KeyCtrl;
    v.dragTravel = 0.0f;
    v.orbiting = !(wantGrab && beginGrab(app, px));
  }
  if (v.grab.active) {
    if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
      dragGrab(app, px);
    } else {
      endGrab(app);
    }
  }
  WalkState& walk = v.authoring.walk;
  WalkInput step;
  if (v.orbiting) {
    if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
      v.dragTravel += std::abs(dx) + std::abs(dy);
      if (v.dragTravel >= kClickTravel) {
        if (walk.active) step.lookPixels = {dx, dy};
        else orbitCamera(v.camera, dx, dy);
      }
    } else {
      if (v.dragTravel < kClickTravel) selectUnder(app, px);
      v.orbiting = false;
    }
  }
  if (walk.active) {  // app/walk_mode.h: the camera follows the walker
    const bool keys = !io.WantTextInput && (hovered || active || ImGui::IsWindowFocused());
    // Letter keys are GLFW key codes, ASCII capitals (as in app/main_menu.cpp).
    step.forward = keys && ImGui::IsKeyDown('W');
    step.back = keys && ImGui::IsKeyDown('S') && !io.KeyCtrl;
    step.left = keys && ImGui::IsKeyDown('A') && !io.KeyCtrl;
    step.right = keys && ImGui::IsKeyDown('D');
    step.run = io.KeyShift;
    step.wheel = hovered ? io.MouseWheel : 0.0f;
    stepWalk(walk, step, io.DeltaTime);
    v.camera = walkCamera(walk, v.camera);
    if (keys && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) setWalking(app, false);
    return;
  }
  if (active && (ImGui::IsMouseDown(ImGuiMouseButton_Right) || ImGui::IsMouseDown(ImGuiMouseButton_Middle))) {
    panCamera(v.camera, dx, dy, v.viewportSize.y);
  }
  if (hovered && io.MouseWheel != 0.0f) zoomCamera(v.camera, io.MouseWheel);
}

/// The grab spring drawn over the image too: a 1-pixel GL line is hard to see on foliage.
void drawSpring(const App& app) {
  glm::vec3 held;
  glm::vec2 a, b;
  if (!app.view.grab.active || !grabbedPoint(app.scene.forest, app.view.grab.tree, held)) return;
  if (!projectToScreen(app, held, a) || !projectToScreen(app, app.view.grab.target, b)) return;
  ImDrawList& dl = *ImGui::GetWindowDrawList();
  const ImU32 spring = IM_COL32(255, 110, 80, 230);
  dl.AddLine(ImVec2(a.x, a.y), ImVec2(b.x, b.y), IM_COL32(0, 0, 0, 90), 5.0f);
  dl.AddLine(ImVec2(a.x, a.y), ImVec2(b.x, b.y), spring, 2.5f);
  dl.AddCircleFilled(ImVec2(a.x, a.y), 4.5f, spring);
  dl.AddCircle(ImVec2(b.x, b.y), 7.0f, spring, 24, 2.0f);
  dl.AddCircleFilled(ImVec2(b.x, b.y), 2.5f, IM_COL32(255, 255, 255, 230));
}

void drawHint(App& app, ImVec2 origin, ImVec2 size) {
  ImDrawList& dl = *ImGui::GetWindowDrawList();
  const char* text = app.view.grab.active ? "Holding a branch: release the mouse to let it settle"
                     : app.view.authoring.walk.active ? "WASD: walk (Shift: run)   Drag: look   Ctrl+drag: grab   Esc: leave"
                     : app.view.tool == ViewportTool::Grab ? "Grab tool: drag a branch"
                     : "Drag: orbit   Right-drag: pan   Wheel: zoom   Ctrl+drag: grab a branch";
  if (ImGui::CalcTextSize(text).x + 32.0f > size.x && !app.view.grab.active && app.view.tool == ViewportTool::Select) {
    text = "Drag: orbit   Right: pan   Ctrl+drag: grab";  // a narrow viewport (large UI scale)
    if (ImGui::CalcTextSize(text).x + 32.0f > size.x) text = "Drag: orbit   Ctrl+drag: grab";
  }
  const ImVec2 ts = ImGui::CalcTextSize(text);
  registerRect("##viewport.hint", {origin.x + 4.0f, origin.y + size.y - ts.y - 13.0f},
               {origin.x + 16.0f + ts.x, origin.y + size.y - 7.0f});
  const ImVec2 p(origin.x + 10.0f, origin.y + size.y - ts.y - 10.0f);
  dl.AddRectFilled(ImVec2(p.x - 6, p.y - 3), ImVec2(p.x + ts.x + 6, p.y + ts.y + 3), IM_COL32(20, 22, 26, 150), 4.0f);
  dl.AddText(p, app.view.grab.active ? IM_COL32(255, 140, 110, 255) : IM_COL32(220, 224, 228, 200), text);
}

}  // namespace

void drawViewport(App& app, const PanelLayout& layout) {
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  const bool open = beginPanel("Viewport", layout.viewport.pos, layout.viewport.size,
                               ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse |
                                   ImGuiWindowFlags_NoTitleBar);
  ImGui::PopStyleVar();
  if (open) {
    ImGui::SetCursorPos(ImVec2(6.0f, 5.0f));
    drawToolbar(app);
    ImGui::SetCursorPosY(ImGui::GetCursorPosY() + 2.0f);
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImVec2 size = ImGui::GetContentRegionAvail();
    size.x = std::floor(std::max(size.x, 1.0f));
    size.y = std::floor(std::max(size.y, 1.0f));
    app.view.viewportOrigin = {origin.x, origin.y};
    app.view.viewportSize = {size.x, size.y};
    app.viewport.addImage(*ImGui::GetWindowDrawList(), origin, ImVec2(origin.x + size.x, origin.y + size.y));
    ImGui::InvisibleButton("##viewport", size,
                           ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                               ImGuiButtonFlags_MouseButtonMiddle);
    registerItem("##viewport");
    const bool hovered = ImGui::IsItemHovered(), active = ImGui::IsItemActive();
    app.view.viewportHovered = hovered;
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    // The wind labels and the selected disk's handles first: a drag on a handle neither orbits nor grabs.
    if (!drawViewportWind(app, {origin.x, origin.y}, {size.x, size.y})) {
      handleInput(app, {mouse.x - origin.x, mouse.y - origin.y}, hovered, active);
    }
    drawSpring(app);
    drawBranchModeOverlay(app, {origin.x, origin.y}, {size.x, size.y});
    drawStiffnessOverlay(app, {origin.x, origin.y}, {size.x, size.y});
    drawHint(app, origin, size);
  }
  ImGui::End();
}

}  // namespace seedwood::editor
