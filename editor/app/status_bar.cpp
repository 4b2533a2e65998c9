#include <imgui.h>

#include "app/panels.h"

namespace seedwood::editor {

void drawStatusBar(App& app, const PanelLayout& layout) {
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(10, 4));
  ImGui::PushStyleColor(ImGuiCol_WindowBg, ImGui::GetStyle().Colors[ImGuiCol_MenuBarBg]);
  const bool open = beginPanel("##status", layout.statusPos, layout.statusSize,
                               ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoInputs);
  ImGui::PopStyleColor();
  ImGui::PopStyleVar();
  if (open) {
    const ImGuiIO& io = ImGui::GetIO();
    const core::Forest& forest = app.scene.forest;
    const std::string file = app.document.path.empty() ? std::string("untitled") : app.document.path;
    ImGui::Text("%s%s", file.c_str(), isDirty(app.document) ? " *" : "");
    ImGui::SameLine(0.0f, 24.0f);
    ImGui::TextDisabled("%s", app.messages.status.c_str());
    char stats[192];
    std::snprintf(stats, sizeof stats, "%zu trees   %zu triangles   %zu physical records   %.0f fps",
                  forest.treeCount(), app.scene.mesh.triangleCount(), forest.physicalStore().size(),
                  static_cast<double>(io.Framerate));
    ImGui::SameLine(ImGui::GetWindowContentRegionMax().x - ImGui::CalcTextSize(stats).x);
    ImGui::TextUnformatted(stats);
  }
  ImGui::End();
}

}  // namespace seedwood::editor
