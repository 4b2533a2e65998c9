#pragma once
/// File > Export glTF… in the editor: the same export as `seedwood export-gltf` (export/gltf_export.h) for
/// the whole document or the selected tree, run on a worker thread (app/export_job.h) with a progress bar and Cancel.
#include <string>

#include "app/export_job.h"
#include "export/gltf_export.h"

namespace seedwood::editor {

/// The export of `forest` to `path` as an ExportJob's work: written atomically once built, stopped before
/// writing when cancelled (the result says so; no file, no temporary one).
[[nodiscard]] ExportJob::Work gltfExportWork(core::ForestDesc forest, GltfExportOptions options, std::string path);

struct App;

/// Opens the export window (called by the File menu item).
void openExportGltfWindow(App& app);
/// Sets the path the window exports to (the file browser's choice).
void setExportGltfPath(const std::string& path);
/// Draws the window when open and collects a finished export. Call once per frame.
void drawExportGltfWindow(App& app);

}  // namespace seedwood::editor
