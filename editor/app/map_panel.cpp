#include <algorithm>
#include <cstdio>

#include <imgui.h>

#include "app/panels.h"
#include "app/script/tracked_items.h"
#include "math/rng.h"
#include "widgets/map_view.h"
#include "widgets/ui_probe.h"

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
    case widgets::MapItem::Kind::Key:
    case widgets::MapItem::Kind::Radius:
    case widgets::MapItem::Kind::Force: return {Selection::Kind::Wind, m.index, app.selection.species};
    case widgets::MapItem::Kind::None: break;
  }
  return {Selection::Kind::None, 0, app.selection.species};
}

bool toolButton(const char* label, const char* probe, widgets::MapTool tool, widgets::MapView& view, const char* tip) {
  const bool on = view.tool == tool;
  sameLineOrWrap(buttonWidth(label));  // app/layout.cpp: wraps at large UI scales
  if (on) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
  const bool clicked = ImGui::SmallButton(label);
  if (on) ImGui::PopStyleColor();
  widgets::probeLastItem(probe);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tip);
  if (clicked) view.tool = tool;
  return clicked;
}

/// The tools, the field toggle and, for the Scatter tools, their settings.
void drawToolbar(App& app) {
  widgets::MapView& view = app.view.map;
  if (ImGui::SmallButton("Fit")) view.fitted = false;
  toolButton("Select", "map.tool.select", widgets::MapTool::Select, view,
             "Click selects, Shift/Ctrl+click adds, drag on the ground box-selects, drag moves");
  toolButton("Place", "map.tool.place", widgets::MapTool::Place, view, "Click to place a tree of the chosen species");
  toolButton("Path", "map.tool.path", widgets::MapTool::Path, view,
             "Click points: a new trajectory for the selected wind");
  sameLineOrWrap(ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::CalcTextSize("Field").x);
  tracked::Checkbox("Field", &view.showField);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("The wind field at the current time, sampled on a grid");
  ImGui::TextDisabled("Scatter");
  toolButton("Rect", "map.tool.scatter-rect", widgets::MapTool::ScatterRect, view,
             "Drag a rectangle: it fills with trees of the chosen species");
  toolButton("Circle", "map.tool.scatter-circle", widgets::MapTool::ScatterCircle, view,
             "Drag from a centre outwards: the circle fills with trees");
  char time[32];
  std::snprintf(time, sizeof time, "t = %.1f s", app.clock.time);
  // The time on the tools' last row if it fits; else left out (the timeline shows it) so the map keeps its room.
  const float timeEnd = ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + ImGui::CalcTextSize(time).x;
  if (timeEnd <= ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x) {
    ImGui::SameLine();
    ImGui::TextDisabled("%s", time);
  }
  if (view.tool == widgets::MapTool::ScatterRect || view.tool == widgets::MapTool::ScatterCircle) {
    ScatterRequest& s = app.view.authoring.scatter;
    const float w = ImGui::GetFontSize() * 4.5f;
    int count = static_cast<int>(s.count);
    ImGui::SetNextItemWidth(w);
    if (ImGui::DragInt("trees", &count, 1.0f, 1, 5000)) s.count = static_cast<uint32_t>(std::clamp(count, 1, 5000));
    ImGui::SameLine();
    ImGui::SetNextItemWidth(w);
    ImGui::DragFloat("spacing (m)", &s.spacing, 0.05f, 0.2f, 100.0f, "%.1f", ImGuiSliderFlags_AlwaysClamp);
    ImGui::SameLine();
    int seed = static_cast<int>(s.seed & 0x7fffffff);
    ImGui::SetNextItemWidth(w);
    if (ImGui::InputInt("seed", &seed, 0)) s.seed = static_cast<uint64_t>(std::max(seed, 0));
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Scatter seed: the same seed and region give the same trees");
  } else if (view.tool == widgets::MapTool::Place) {
    const auto& species = app.document.forest.species;
    ImGui::TextDisabled("places: %s", app.selection.species < species.size() ? species[app.selection.species].id.c_str() : "?");
  }
}

}  // namespace

widgets::EditResult drawMap(App& app, const PanelLayout& layout) {
  widgets::EditResult result;
  if (beginMapPanel(app, layout)) {  // docked, floating or collapsed: app/layout.cpp
    drawMapPlacementButton(app);
    ImGui::SameLine();
    widgets::MapItem selected = toMapItem(app.selection);
    const widgets::MapItem before = selected;
    drawToolbar(app);
    const ImVec2 canvas = ImGui::GetCursorScreenPos(), canvasSize = ImGui::GetContentRegionAvail();
    registerRect("##map.canvas", {canvas.x, canvas.y}, {canvas.x + canvasSize.x, canvas.y + canvasSize.y});  // the map itself
    const widgets::MapResult r = widgets::drawMapView(app.document.forest, app.view.map, app.clock.time, selected,
                                                      ImGui::GetContentRegionAvail(), app.scene.crowns,
                                                      &app.view.camera);
    if (r.selectionChanged && !(toMapItem(fromMapItem(selected, app)) == before)) {
      app.selection = fromMapItem(selected, app);
    }
    result = r.edit;
    const uint32_t species = app.selection.species;
    if (r.placeAt && species < app.document.forest.species.size()) {
      app.view.authoring.edits.push_back({AuthoringEdit::Kind::PlaceTree, species, 0, *r.placeAt, {}, {}, {}});
    }
    if (r.region && species < app.document.forest.species.size()) {
      AuthoringEdit e;
      e.kind = AuthoringEdit::Kind::Scatter;
      e.scatter = app.view.authoring.scatter;
      e.scatter.shape = r.region->circle ? ScatterRequest::Shape::Circle : ScatterRequest::Shape::Rectangle;
      e.scatter.a = r.region->a;
      e.scatter.b = r.region->b;
      e.scatter.species = {species};
      app.view.authoring.edits.push_back(e);
    }
  }
  ImGui::End();
  return result;
}

}  // namespace seedwood::editor
