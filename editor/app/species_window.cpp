#include <algorithm>
#include <cstdio>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "app/panels.h"
#include "app/script/item_registry.h"
#include "io/species_binary.h"
#include "math/rng.h"
#include "widgets/map_view.h"
#include "widgets/randomize_species.h"
#include "widgets/species_panel.h"
#include "widgets/ui_probe.h"

namespace seedwood::editor {
namespace {

/// The species' shipped size: its binary seed (core/io/species_binary.h) against the 1 KB promise.
void drawSizeMeter(const core::SpeciesParams& params) {
  const size_t bytes = core::encodeSpeciesBinary(params).size();
  const float fraction = static_cast<float>(bytes) / static_cast<float>(core::kMaxSpeciesBinaryBytes);
  char label[64];
  std::snprintf(label, sizeof label, "seed %zu B / %zu B", bytes, core::kMaxSpeciesBinaryBytes);
  const bool over = bytes > core::kMaxSpeciesBinaryBytes;
  ImGui::PushStyleColor(ImGuiCol_PlotHistogram, over ? ImVec4(0.85f, 0.3f, 0.25f, 1.0f) : ImVec4(0.42f, 0.66f, 0.36f, 1.0f));
  ImGui::ProgressBar(fraction > 1.0f ? 1.0f : fraction, ImVec2(ImGui::GetFontSize() * 10.0f, 0.0f), label);
  widgets::probeLastItem("species.size");
  ImGui::PopStyleColor();
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("Bytes of this species in its binary form (what a game ships), live.\n"
                      "The promise: every species fits in 1 KB (%zu bytes).", core::kMaxSpeciesBinaryBytes);
  }
}

}  // namespace

widgets::EditResult drawSpeciesWindow(App& app, const PanelLayout& layout) {
  widgets::EditResult result;
  if (beginPanel("Species", layout.species.pos, layout.species.size)) {
    core::ForestDesc& f = app.document.forest;
    const uint32_t index = app.selection.species;
    if (index >= f.species.size()) {
      ImGui::TextDisabled("No species in this forest.");
    } else {
      core::SpeciesEntry& entry = f.species[index];
      widgets::SpeciesPanelState& state = app.view.authoring.speciesPanel;
      const ImVec4 color = ImGui::ColorConvertU32ToFloat4(widgets::speciesColor(index));
      ImGui::TextColored(color, "%s", entry.params.name.c_str());
      ImGui::SameLine();
      ImGui::TextDisabled("%s", entry.path.empty() ? "(embedded)" : entry.path.c_str());
      drawSizeMeter(entry.params);
      const bool randomize = ImGui::Button("Randomize");
      widgets::probeLastItem("species.randomize");
      if (randomize) {
        const core::SpeciesParams before = entry.params;
        widgets::randomizeSpecies(entry.params, state.locks, core::deriveSeed(0x5EED, ++state.randomizeCount));
        const bool c = !(entry.params == before);
        result |= widgets::EditResult{c, c};
      }
      if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("Draw every unlocked parameter from its slider range (one undo step).\n"
                          "Right-click a parameter or a section header to lock it.");
      }
      ImGui::SameLine();
      bool& galleryOpen = app.view.authoring.gallery.open;
      if (ImGui::Button(galleryOpen ? "Gallery *" : "Gallery")) galleryOpen = !galleryOpen;
      widgets::probeLastItem("species.gallery");
      registerItem("Gallery");
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("The variation gallery: this species with 16 seeds, or one parameter stepped.");
      if (!state.locks.pointers.empty()) {
        ImGui::SameLine();
        ImGui::TextDisabled("%zu locked", state.locks.pointers.size());
        ImGui::SameLine();
        if (ImGui::SmallButton("Unlock all")) state.locks.pointers.clear();
      }
      // The field keeps room to type in: beside its label when the panel is wide enough, else under it
      // (a narrow panel at UI scale 2 once squeezed it to nothing).
      const float font = ImGui::GetFontSize();
      const float avail = ImGui::GetContentRegionAvail().x;
      const float label = ImGui::CalcTextSize("Id in forest").x + ImGui::GetStyle().ItemInnerSpacing.x;
      const float beside = avail - font * 9.0f >= font * 6.0f ? avail - font * 9.0f : avail - label;  // 9 em: the sliders' labels
      bool c = false;
      const float field = beside >= font * 6.0f ? beside : avail;
      if (beside >= font * 6.0f) {
        ImGui::SetNextItemWidth(field);
        c = ImGui::InputText("Id in forest", &entry.id);
      } else {
        ImGui::TextDisabled("Id in forest");
        ImGui::SetNextItemWidth(field);
        c = ImGui::InputText("##Id in forest", &entry.id);
      }
      const ImVec2 fieldMin = ImGui::GetItemRectMin(), fieldMax = ImGui::GetItemRectMax();
      registerRect("##species.id", {fieldMin.x, fieldMin.y}, {fieldMin.x + field, fieldMax.y});  // the field, not its label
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
      result |= widgets::drawSpeciesPanel(entry.params, problems, &state);
      ImGui::EndChild();
    }
  }
  ImGui::End();
  return result;
}

}  // namespace seedwood::editor
