#include "app/species_menu.h"

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <imgui.h>

#include "widgets/ui_probe.h"

namespace seedwood::editor {
namespace {

/// The species presets shipped with the editor.
std::vector<std::string> speciesPresets() {
  namespace fs = std::filesystem;
  std::vector<std::string> out;
  std::vector<fs::path> dirs = {"presets/species"};
#ifdef SEEDWOOD_PRESETS_DIR
  dirs.push_back(fs::path(SEEDWOOD_PRESETS_DIR) / "species");
#endif
  for (const fs::path& dir : dirs) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      if (entry.path().extension() == ".json") out.push_back(entry.path().lexically_normal().string());
    }
    if (!out.empty()) break;  // the first directory that has them
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

void drawNewSpeciesMenu(App& app) {
  if (!ImGui::BeginMenu("New species")) return;
  if (ImGui::MenuItem("From defaults")) {
    AuthoringEdit e;
    e.kind = AuthoringEdit::Kind::NewSpecies;
    app.view.authoring.edits.push_back(e);
  }
  widgets::probeLastItem("menu:new-species");
  if (ImGui::MenuItem("Browse presets...")) app.view.authoring.presets.open = true;  // with thumbnails
  widgets::probeLastItem("menu:browse-presets");
  ImGui::Separator();
  for (const std::string& path : speciesPresets()) {
    const std::string name = std::filesystem::path(path).stem().string();
    if (ImGui::MenuItem(("From preset: " + name).c_str())) {
      AuthoringEdit e;
      e.kind = AuthoringEdit::Kind::SpeciesFromFile;
      e.path = path;
      app.view.authoring.edits.push_back(e);
    }
  }
  ImGui::EndMenu();
}

}  // namespace seedwood::editor
