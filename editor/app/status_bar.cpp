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
    const core::Forest& forest = app.scene.forest;
    const std::string file = app.document.path.empty() ? std::string("untitled") : app.document.path;
    ImGui::Text("%s%s", file.c_str(), isDirty(app.document) ? " *" : "");
    ImGui::SameLine(0.0f, 24.0f);
    ImGui::TextDisabled("%s", app.messages.status.c_str());
    char stats[192];
    // Wall-clock frame time (app.stats), not ImGui's delta-time average: true headless and windowed.
    const double ms = app.stats.shownMs;
    std::snprintf(stats, sizeof stats, "%zu trees   %zu triangles%s   %zu physical records   %.1f ms (%.0f fps)",
                  forest.treeCount(), app.scene.triangles, app.view.lod.enabled ? " (LOD)" : "",
                  forest.physicalStore().size(), ms, ms > 0.0 ? 1000.0 / ms : 0.0);
    ImGui::SameLine(ImGui::GetWindowContentRegionMax().x - ImGui::CalcTextSize(stats).x);
    ImGui::TextUnformatted(stats);
  }
  ImGui::End();
}

}  // namespace seedwood::editor
