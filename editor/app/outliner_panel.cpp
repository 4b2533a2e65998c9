#include <cstdio>

#include <imgui.h>

#include "app/panels.h"
#include "app/script/tracked_items.h"
#include "widgets/map_view.h"

namespace seedwood::editor {
namespace {

constexpr const char* kKinds[] = {"disk", "whirlwind", "blast"};

void colourDot(ImU32 color) {
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float h = ImGui::GetTextLineHeight();
  ImGui::GetWindowDrawList()->AddCircleFilled(ImVec2(p.x + h * 0.35f, p.y + h * 0.5f), h * 0.28f, color);
  ImGui::Dummy(ImVec2(h * 0.7f, h));
  ImGui::SameLine();
}

/// A section header with a right-aligned "+" button; returns whether the section is open.
bool section(const char* title, const char* addTip, bool* add) {
  const bool open = ImGui::CollapsingHeader(title, ImGuiTreeNodeFlags_DefaultOpen | ImGuiTreeNodeFlags_AllowItemOverlap);
  ImGui::SameLine(ImGui::GetWindowContentRegionMax().x - ImGui::GetFrameHeight());
  ImGui::PushID(title);
  *add = ImGui::SmallButton("+");
  registerItem(std::string("+##") + title);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", addTip);
  ImGui::PopID();
  return open;
}

}  // namespace

widgets::EditResult drawOutliner(App& app, const PanelLayout& layout) {
  const core::ForestDesc& f = app.document.forest;
  Selection& sel = app.selection;
  if (beginPanel("Outliner", layout.outliner.pos, layout.outliner.size)) {
    bool add = false;
    char label[160];
    if (section("Trees", "Add a tree of the selected species (Edit > Add tree)", &add)) {
      for (size_t i = 0; i < f.trees.size(); ++i) {
        const core::TreeInstance& t = f.trees[i];
        colourDot(widgets::speciesColor(t.species));
        std::snprintf(label, sizeof label, "%s  #%u##tree%zu",
                      t.species < f.species.size() ? f.species[t.species].id.c_str() : "?", t.seed, i);
        const bool selected = sel.kind == Selection::Kind::Tree && sel.index == i;
        if (tracked::Selectable(label, selected)) sel = {Selection::Kind::Tree, static_cast<uint32_t>(i), t.species};
        if (selected && ImGui::IsWindowAppearing()) ImGui::SetScrollHereY();
      }
    }
    if (add) app.actions.push_back({EditAction::Kind::AddTree, sel.species, 0, {}});
    if (section("Winds", "Add a wind primitive at the camera target", &add)) {
      const bool global = sel.kind == Selection::Kind::GlobalWind;
      colourDot(f.globalWind.enabled ? IM_COL32(96, 178, 230, 255) : IM_COL32(96, 104, 114, 255));
      std::snprintf(label, sizeof label, "Global wind%s##global", f.globalWind.enabled ? "" : "  (off)");
      if (tracked::Selectable(label, global)) sel = {Selection::Kind::GlobalWind, 0, sel.species};
      for (size_t i = 0; i < f.winds.size(); ++i) {
        colourDot(IM_COL32(96, 178, 230, 255));
        std::snprintf(label, sizeof label, "%s  (%s)##wind%zu", f.winds[i].name.c_str(),
                      kKinds[static_cast<int>(f.winds[i].kind)], i);
        const bool selected = sel.kind == Selection::Kind::Wind && sel.index == i;
        if (tracked::Selectable(label, selected)) sel = {Selection::Kind::Wind, static_cast<uint32_t>(i), sel.species};
      }
    }
    if (add) app.actions.push_back({EditAction::Kind::AddWind, 0, 0, {}});
    if (section("Species", "Add an embedded copy of the selected species", &add)) {
      for (size_t i = 0; i < f.species.size(); ++i) {
        colourDot(widgets::speciesColor(i));
        const bool bad = i < app.scene.problems.size() && !app.scene.problems[i].empty();
        std::snprintf(label, sizeof label, "%s%s##species%zu", f.species[i].id.c_str(), bad ? "  (!)" : "", i);
        const bool selected = sel.kind == Selection::Kind::Species && sel.index == i;
        if (tracked::Selectable(label, selected)) {
          sel = {Selection::Kind::Species, static_cast<uint32_t>(i), static_cast<uint32_t>(i)};
        }
        if (ImGui::IsItemHovered()) {
          ImGui::SetTooltip("%s", f.species[i].path.empty() ? "embedded in the forest file" : f.species[i].path.c_str());
        }
      }
    }
    if (add) app.actions.push_back({EditAction::Kind::AddSpecies, sel.species, 0, {}});
  }
  ImGui::End();
  return {};
}

}  // namespace seedwood::editor
