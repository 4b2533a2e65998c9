#include <string>

#include <imgui.h>

#include "app/panels.h"
#include "app/script/item_registry.h"

namespace seedwood::editor {
namespace {

/// `text` cut to `width` px with "..." at the end (whole UTF-8 characters).
std::string fitText(const std::string& text, float width) {
  if (ImGui::CalcTextSize(text.c_str()).x <= width) return text;
  const float dots = ImGui::CalcTextSize("...").x;
  size_t n = text.size();
  while (n > 0 && ImGui::CalcTextSize(text.c_str(), text.c_str() + n).x + dots > width) {
    --n;
    while (n > 0 && (static_cast<unsigned char>(text[n]) & 0xC0u) == 0x80u) --n;
  }
  return n == 0 ? std::string() : text.substr(0, n) + "...";
}

}  // namespace

void drawStatusBar(App& app, const PanelLayout& layout) {
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(10, 4));
  ImGui::PushStyleColor(ImGuiCol_WindowBg, ImGui::GetStyle().Colors[ImGuiCol_MenuBarBg]);
  const bool open = beginPanel("##status", layout.status.pos, layout.status.size,
                               ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoInputs);
  ImGui::PopStyleColor();
  ImGui::PopStyleVar();
  if (open) {
    const core::Forest& forest = app.scene.forest;
    // Right: the statistics, the longest form that leaves room for the file name; left: the file and the
    // status message, cut to what is left. Nothing overlaps at any width or UI scale.
    char full[192], shortStats[96];
    // Wall-clock frame time (app.stats), not ImGui's delta-time average: true headless and windowed.
    const double ms = app.stats.shownMs;
    std::snprintf(full, sizeof full, "%zu trees   %zu triangles%s   %zu physical records   %.1f ms (%.0f fps)",
                  forest.treeCount(), app.scene.triangles, app.view.lod.enabled ? " (LOD)" : "",
                  forest.physicalStore().size(), ms, ms > 0.0 ? 1000.0 / ms : 0.0);
    std::snprintf(shortStats, sizeof shortStats, "%zu trees   %.1f ms", forest.treeCount(), ms);
    const std::string file = (app.document.path.empty() ? std::string("untitled") : app.document.path) +
                             (isDirty(app.document) ? " *" : "");
    const float right = ImGui::GetWindowContentRegionMax().x, left = ImGui::GetCursorPosX();
    const float gap = ImGui::GetFontSize() * 1.5f;
    const float fileW = ImGui::CalcTextSize(file.c_str()).x;
    const char* stats = ImGui::CalcTextSize(full).x + fileW + gap <= right - left ? full : shortStats;
    const float statsW = ImGui::CalcTextSize(stats).x;
    const std::string shownFile = fitText(file, right - left - statsW - gap);
    ImGui::TextUnformatted(shownFile.c_str());
    registerItem("##status.file");
    const float after = ImGui::GetItemRectMax().x - ImGui::GetWindowPos().x + gap;
    const std::string message = fitText(app.messages.status, right - statsW - gap - after);
    if (!message.empty()) {
      ImGui::SameLine(after);
      ImGui::TextDisabled("%s", message.c_str());
      registerItem("##status.message");
    }
    ImGui::SameLine(right - statsW);
    ImGui::TextUnformatted(stats);
    registerItem("##status.stats");
  }
  ImGui::End();
}

}  // namespace seedwood::editor
