#pragma once
/// The preset browser (File > Browse presets..., File > New species > Browse presets...): the shipped
/// species and forests (presets/) as thumbnails with their names and sizes. A species offers *New species*
/// (an embedded copy in the current forest, one undo step) and *Open*; a forest offers *Open* (asking
/// about unsaved changes first). Thumbnails are made one at a time on a worker thread (a 256-tree forest
/// takes seconds) and drawn by the gallery's ThumbnailRenderer when ready, so the UI never waits.
#include <string>
#include <vector>

#include "app/app.h"

namespace seedwood::editor {

/// The JSON files of the first preset folder `sub` ("species" or "forests") found next to the working
/// directory or in the build's preset folder, sorted.
[[nodiscard]] std::vector<std::string> presetFiles(const std::string& sub);

/// The browser window, when PresetBrowserState::open. With the GL context current.
void drawPresetBrowser(App& app);
/// Waits for a thumbnail being made and frees it.
void shutdownPresetBrowser(App& app);

}  // namespace seedwood::editor
