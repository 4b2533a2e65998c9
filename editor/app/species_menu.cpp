#include "app/species_menu.h"

#include <filesystem>
#include <string>
#include <vector>

#include <imgui.h>

#include "app/preset_browser.h"
#include "widgets/ui_probe.h"

namespace seedwood::editor {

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
  for (const std::string& path : presetFiles("species")) {  // app/preset_browser.h: the same folders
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
