#pragma once
/// The Help menu: the keyboard shortcut sheet (app/shortcuts.h), Getting started (a few steps, no links)
/// and About (the library's version, core's version()).
#include <string>

namespace seedwood::editor {

struct App;

/// The Help menu's items; inside ImGui::BeginMainMenuBar.
void drawHelpMenu(App& app);
/// The windows the Help menu opened (app.view.help).
void drawHelpWindows(App& app);
/// "Seedwood 0.1.0" from core's version(). Pure.
[[nodiscard]] std::string aboutVersion();

}  // namespace seedwood::editor
