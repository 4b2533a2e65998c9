#include <imgui.h>
#include <imgui_stdlib.h>

#include "app/panels.h"
#include "widgets/map_view.h"
#include "widgets/species_panel.h"

namespace seedwood::editor {

widgets::EditResult drawSpeciesWindow(App& app, const PanelLayout& layout) {
  widgets::EditResult result;
  const float top = app.view.panels.outliner ? layout.outlinerHeight : 0.0f;
  const ImVec2 pos(layout.leftPos.x, layout.leftPos.y + top);
  const ImVec2 size(layout.leftSize.x, layout.leftSize.y - top);
  if (beginPanel("Species", pos, size)) {
    core::ForestDesc& f = app.document.forest;
    const uint32_t index = app.selection.species;
    if (index >= f.species.size()) {
      ImGui::TextDisabled("No species in this forest.");
    } else {
      core::SpeciesEntry& entry = f.species[index];
      const ImVec4 color = ImGui::ColorConvertU32ToFloat4(widgets::speciesColor(index));
      ImGui::TextColored(color, "%s", entry.params.name.c_str());
      ImGui::SameLine();
      ImGui::TextDisabled("%s", entry.path.empty() ? "(embedded)" : entry.path.c_str());
      ImGui::SetNextItemWidth(-ImGui::GetFontSize() * 9.0f);
      const bool c = ImGui::InputText("Id in forest", &entry.id);
      result |= widgets::lastItemResult(c);
      const std::vector<core::Problem> none;
      const auto& problems = index < app.scene.problems.size() ? app.scene.problems[index] : none;
      if (!problems.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.95f, 0.55f, 0.45f, 1.0f));
        ImGui::TextWrapped("Not regenerated: the trees keep the last valid shape until these are fixed.");
        ImGui::PopStyleColor();
      }
      ImGui::Separator();
      ImGui::BeginChild("##params", ImVec2(0, 0), false);
      result |= widgets::drawSpeciesPanel(entry.params, problems);
      ImGui::EndChild();
    }
  }
  ImGui::End();
  return result;
}

}  // namespace seedwood::editor
