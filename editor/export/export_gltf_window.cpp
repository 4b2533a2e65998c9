#include "export/export_gltf_window.h"

#include <filesystem>
#include <memory>
#include <string>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "app/app.h"
#include "app/export_job.h"
#include "app/file_browser.h"
#include "app/script/tracked_items.h"
#include "export/gltf_export.h"

namespace seedwood::editor {
namespace {

/// The window's state: one per process (there is one editor window).
struct ExportWindow {
  bool open = false, requested = false;
  std::string path = "tree.glb";
  bool selectedOnly = false, skin = false, lods = false;
  float clipSeconds = 0;
};

/// Thrown from the export's progress report when it was cancelled: the export stops before writing.
struct Cancelled {};

ExportWindow& state() {
  static ExportWindow w;
  return w;
}

std::string defaultPath(const App& app) {
  if (app.document.path.empty()) return "tree.glb";
  return std::filesystem::path(app.document.path).replace_extension(".glb").string();
}

}  // namespace

ExportJob::Work gltfExportWork(core::ForestDesc forest, GltfExportOptions options, std::string path) {
  return [forest = std::move(forest), options = std::move(options), path = std::move(path)](const ExportJob::Progress& progress) {
    ExportResult r;
    std::string error;
    GltfExportStats stats;
    try {
      if (!exportGltf(forest, options, path, &stats, &error, [&](float f) {
            if (!progress(f)) throw Cancelled{};  // before the file is written: a cancel leaves none
          })) {
        r.message = "Export failed: " + error;
        return r;
      }
    } catch (const Cancelled&) {
      r.cancelled = true;
      r.message = "Export cancelled";
      return r;
    }
    r.ok = true;
    r.message = "Exported " + path + ": " + std::to_string(stats.bytes) + " bytes (" + std::to_string(stats.trees) + " trees, " +
                std::to_string(stats.triangles) + " triangles)";
    return r;
  };
}

void setExportGltfPath(const std::string& path) { state().path = path; }

void openExportGltfWindow(App& app) {
  ExportWindow& w = state();
  if (!w.open) w.path = defaultPath(app);
  w.open = true;
  w.requested = true;
}

void drawExportGltfWindow(App& app) {
  ExportWindow& w = state();
  if (!w.open) return;
  if (w.requested) {
    ImGui::SetNextWindowFocus();
    w.requested = false;
  }
  ImGui::SetNextWindowSize(ImVec2(ImGui::GetFontSize() * 30.0f, 0.0f), ImGuiCond_Appearing);
  if (!ImGui::Begin("Export glTF", &w.open, ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::End();
    return;
  }
  const bool running = app.exporting != nullptr;  // app/export_job.h: its progress bar and Cancel
  ImGui::BeginDisabled(running);
  const float browse = ImGui::CalcTextSize("Browse...").x + ImGui::GetStyle().FramePadding.x * 2.0f;
  ImGui::SetNextItemWidth(-(browse + ImGui::GetStyle().ItemSpacing.x));
  ImGui::InputText("##path", &w.path);
  registerItem("##path");  // scripts: "Export glTF/##path"
  ImGui::SameLine();
  if (tracked::Button("Browse...##gltf")) openFileBrowser(app, FileBrowserPurpose::ExportGltf, w.path);  // app/file_browser.h
  ImGui::TextDisabled(".glb: one binary file; .gltf: JSON with the data embedded (docs/export.md)");
  const bool treeSelected = app.selection.kind == Selection::Kind::Tree;
  if (!treeSelected) w.selectedOnly = false;
  ImGui::BeginDisabled(!treeSelected);
  tracked::Checkbox("Selected tree only (at the origin)", &w.selectedOnly);
  ImGui::EndDisabled();
  tracked::Checkbox("Levels of detail (full, 1/2, 1/4)", &w.lods);
  tracked::Checkbox("Skin (branches as joints)", &w.skin);
  ImGui::BeginDisabled(!w.skin);
  ImGui::SliderFloat("Wind clip, s", &w.clipSeconds, 0.0f, 10.0f, w.clipSeconds > 0.0f ? "%.1f" : "none");
  ImGui::EndDisabled();
  const bool go = tracked::Button("Export##gltf", ImVec2(ImGui::GetFontSize() * 6.0f, 0.0f));
  ImGui::EndDisabled();

  if (go && !running) {
    GltfExportOptions o;
    o.tree = w.selectedOnly ? static_cast<int>(app.selection.index) : -1;
    o.skin = w.skin;
    o.windClipSeconds = w.skin ? static_cast<double>(w.clipSeconds) : 0.0;
    if (w.lods) o.lodDivisors = {1, 2, 4};
    const std::string lower = [&] {
      std::string s = w.path;
      for (char& c : s) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
      return s;
    }();
    o.binary = !(lower.size() >= 5 && lower.substr(lower.size() - 5) == ".gltf");
    // The worker exports a copy of the forest, so editing goes on while it runs; the file is written
    // atomically at the end, so a cancel leaves none.
    (void)startExport(app, std::make_unique<ExportJob>("glTF", w.path, gltfExportWork(app.document.forest, o, w.path)));
  }
  if (running) ImGui::TextDisabled("Exporting %s...", app.exporting->path().c_str());
  ImGui::End();
}

}  // namespace seedwood::editor
