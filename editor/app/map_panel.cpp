#include <imgui.h>

#include "app/panels.h"
#include "widgets/map_view.h"

namespace seedwood::editor {
namespace {

widgets::MapItem toMapItem(const Selection& s) {
  switch (s.kind) {
    case Selection::Kind::Tree: return {widgets::MapItem::Kind::Tree, s.index, 0};
    case Selection::Kind::Wind: return {widgets::MapItem::Kind::Wind, s.index, 0};
    default: return {};
  }
}

Selection fromMapItem(const widgets::MapItem& m, const App& app) {
  switch (m.kind) {
    case widgets::MapItem::Kind::Tree:
      return {Selection::Kind::Tree, m.index, app.document.forest.trees[m.index].species};
    case widgets::MapItem::Kind::Wind:
    case widgets::MapItem::Kind::Key: return {Selection::Kind::Wind, m.index, app.selection.species};
    case widgets::MapItem::Kind::None: break;
  }
  return {Selection::Kind::None, 0, app.selection.species};
}

}  // namespace

widgets::EditResult drawMap(App& app, const PanelLayout& layout) {
  widgets::EditResult result;
  ImGui::SetNextWindowBgAlpha(0.92f);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(4, 4));
  const bool open = beginPanel("Map", layout.mapPos, layout.mapSize,
                               ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse, true);
  ImGui::PopStyleVar();
  if (open) {
    widgets::MapItem selected = toMapItem(app.selection);
    const widgets::MapItem before = selected;
    if (ImGui::SmallButton("Fit")) app.view.map.fitted = false;
    ImGui::SameLine();
    ImGui::TextDisabled("t = %.1f s", app.clock.time);
    const widgets::MapResult r = widgets::drawMapView(app.document.forest, app.view.map, app.clock.time, selected,
                                                      ImGui::GetContentRegionAvail(), app.scene.crowns,
                                                      &app.view.camera);
    if (r.selectionChanged && !(selected == before)) app.selection = fromMapItem(selected, app);
    result = r.edit;
  }
  ImGui::End();
  return result;
}

}  // namespace seedwood::editor
