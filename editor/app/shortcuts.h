#pragma once
/// Every keyboard shortcut of the editor in one table: the key handling (app/main_menu.cpp) dispatches from
/// it and Help > Keyboard shortcuts (and the Inspector's sheet) lists it, so the two cannot drift apart.
/// The mouse and in-dialog keys, which widgets handle themselves, are listed beside it.
#include <cstdint>
#include <span>

namespace seedwood::editor {

/// What a keyboard shortcut does (app/main_menu.cpp runs it).
enum class ShortcutCommand : uint8_t {
  New, Open, Save, SaveAs, Quit, Undo, Redo, DuplicateTree, Delete, FrameAll, GrabTool, PlayPause, ShortcutSheet,
};

/// One keyboard shortcut: a GLFW key code with exact modifiers.
struct Shortcut {
  int key;             ///< GLFW key code (letters are ASCII capitals)
  bool ctrl, shift;    ///< modifiers that must be held (and only those)
  const char* keys;    ///< as shown, e.g. "Ctrl+Shift+S"
  const char* what;    ///< what it does
  ShortcutCommand command;
};

/// A mouse gesture or a key handled inside a widget (not dispatched from the table).
struct OtherBinding {
  const char* input;   ///< e.g. "Ctrl + drag"
  const char* what;
  const char* where;   ///< "Viewport", "Map", "Sliders", "Dialogs"
};

/// The keyboard shortcuts, in the order the sheet shows them.
[[nodiscard]] std::span<const Shortcut> keyboardShortcuts();
/// The mouse gestures and widget keys.
[[nodiscard]] std::span<const OtherBinding> otherBindings();
/// The shortcut of `key` with exactly these modifiers, or null. Pure.
[[nodiscard]] const Shortcut* findShortcut(int key, bool ctrl, bool shift);
/// Both tables as ImGui tables (Help > Keyboard shortcuts, the Inspector's "Mouse and keys").
void drawShortcutTables();

}  // namespace seedwood::editor
