#include "app/shortcuts.h"

#include <imgui.h>

#include "render/gl.h"  // before GLFW: glad must be the only GL header
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>  // key codes only

namespace seedwood::editor {
namespace {

using C = ShortcutCommand;
constexpr Shortcut kShortcuts[] = {
    {GLFW_KEY_N, true, false, "Ctrl+N", "new forest", C::New},
    {GLFW_KEY_O, true, false, "Ctrl+O", "open a file", C::Open},
    {GLFW_KEY_S, true, false, "Ctrl+S", "save", C::Save},
    {GLFW_KEY_S, true, true, "Ctrl+Shift+S", "save as", C::SaveAs},
    {GLFW_KEY_Q, true, false, "Ctrl+Q", "quit", C::Quit},
    {GLFW_KEY_Z, true, false, "Ctrl+Z", "undo", C::Undo},
    {GLFW_KEY_Y, true, false, "Ctrl+Y", "redo", C::Redo},
    {GLFW_KEY_Z, true, true, "Ctrl+Shift+Z", "redo", C::Redo},
    {GLFW_KEY_D, true, false, "Ctrl+D", "duplicate the selected tree", C::DuplicateTree},
    {GLFW_KEY_DELETE, false, false, "Del", "delete the selected trees or wind", C::Delete},
    {GLFW_KEY_F, false, false, "F", "frame all", C::FrameAll},
    {GLFW_KEY_G, false, false, "G", "grab tool on / off", C::GrabTool},
    {GLFW_KEY_SPACE, false, false, "Space", "play / pause the wind", C::PlayPause},
    {GLFW_KEY_F1, false, false, "F1", "this sheet", C::ShortcutSheet},
};

constexpr OtherBinding kOther[] = {
    {"Drag", "orbit", "Viewport"},
    {"Right / middle drag", "pan", "Viewport"},
    {"Wheel", "zoom", "Viewport"},
    {"Click", "select a tree", "Viewport"},
    {"Ctrl + drag", "grab a branch", "Viewport"},
    {"Click", "select; Shift/Ctrl + click adds", "Map"},
    {"Drag on the ground", "box-select", "Map"},
    {"Drag a tree or key", "move it", "Map"},
    {"Wheel", "zoom", "Map"},
    {"Shift + drag", "fine adjustment", "Sliders"},
    {"Ctrl + click", "type a value", "Sliders"},
    {"Enter", "confirm", "Dialogs"},
    {"Up / Down", "move the selection", "File browser"},
    {"Enter, double-click", "open the folder, or confirm the file", "File browser"},
    {"Backspace, Alt + Up", "the parent folder", "File browser"},
    {"Esc", "cancel", "Dialogs"},
    {"Walk button", "walk through the forest as a player", "Viewport"},
    {"W / A / S / D (Shift runs)", "move", "Walk mode"},
    {"Drag, wheel", "look around, set the speed", "Walk mode"},
    {"Esc", "leave", "Walk mode"},
    {"Drag", "resize the panels", "Splitters"},
    {"Double-click", "default size", "Splitters"},
};

}  // namespace

std::span<const Shortcut> keyboardShortcuts() { return kShortcuts; }
std::span<const OtherBinding> otherBindings() { return kOther; }

const Shortcut* findShortcut(int key, bool ctrl, bool shift) {
  for (const Shortcut& s : kShortcuts) {
    if (s.key == key && s.ctrl == ctrl && s.shift == shift) return &s;
  }
  return nullptr;
}

void drawShortcutTables() {
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp;
  if (ImGui::BeginTable("##keys", 2, flags)) {
    for (const Shortcut& s : kShortcuts) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(s.keys);
      ImGui::TableNextColumn();
      ImGui::TextDisabled("%s", s.what);
    }
    ImGui::EndTable();
  }
  ImGui::Spacing();
  if (ImGui::BeginTable("##mouse", 2, flags)) {
    for (const OtherBinding& b : kOther) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::Text("%s: %s", b.where, b.input);
      ImGui::TableNextColumn();
      ImGui::TextDisabled("%s", b.what);
    }
    ImGui::EndTable();
  }
}

}  // namespace seedwood::editor
