#include <imgui.h>
#include <imgui_stdlib.h>

#include "app/apply_authoring_edits.h"
#include "app/panels.h"
#include "app/shortcuts.h"
#include "app/script/item_registry.h"
#include "app/script/tracked_items.h"
#include "mesh/build_mesh.h"
#include "widgets/ui_probe.h"
#include "widgets/tree_editor.h"
#include "widgets/wind_editor.h"

namespace seedwood::editor {
namespace {

/// Whether a number at `pointer` (or below it) is out of range this frame (app.forestProblems).
bool hasProblem(const App& app, const std::string& pointer) {
  for (const core::LoadError& p : app.forestProblems) {
    if (p.pointer == pointer || p.pointer.rfind(pointer + "/", 0) == 0) return true;
  }
  return false;
}

/// The out-of-range numbers under `prefix` (a file opened for repair), in red, with their ranges.
void listProblems(const App& app, const std::string& prefix) {
  bool any = false;
  for (const core::LoadError& p : app.forestProblems) {
    if (p.pointer.rfind(prefix, 0) != 0) continue;
    if (!any) {
      ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(240, 110, 100, 255));
      ImGui::PushTextWrapPos(0.0f);
      any = true;
    }
    ImGui::Text("%s %s", p.pointer.c_str(), p.message.c_str());
  }
  if (!any) return;
  ImGui::PopTextWrapPos();
  ImGui::PopStyleColor();
  registerItem("##forest-problems");
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("Out of range: the scene runs the default until fixed; the file cannot be saved.");
  ImGui::PopStyleColor();
}

/// Draws the editor that follows red when `marked` (a wind or the global wind with numbers out of range).
void markFields(bool marked) {
  if (marked) ImGui::PushStyleColor(ImGuiCol_FrameBg, IM_COL32(150, 40, 40, 255));
}
void unmarkFields(bool marked) {
  if (marked) ImGui::PopStyleColor();
}

widgets::EditResult treeInspector(App& app, uint32_t index) {
  core::ForestDesc& f = app.document.forest;
  core::TreeInstance& tree = f.trees[index];
  ImGui::Text("Tree %u", index);
  const std::string p = "/trees/" + std::to_string(index);
  listProblems(app, p + "/");
  const widgets::TreeFieldMarks marks{hasProblem(app, p + "/position"), hasProblem(app, p + "/yaw"), hasProblem(app, p + "/scale")};
  widgets::EditResult r = widgets::drawTreeEditor(tree, f.species, marks);
  app.selection.species = tree.species;

  const core::Forest& forest = app.scene.forest;
  if (index < forest.treeCount()) {
    const core::TreeId id{index};
    ImGui::Separator();
    if (forest.treeResident(id)) {
      ImGui::TextDisabled("%zu branches, %zu leaves", forest.skeleton(id).branches.size(),
                          core::skeletonLeafCount(forest.skeleton(id)));  // also when its Leaf array is dropped
    } else {
      ImGui::TextDisabled("not built yet (out of view)");  // for a frame: the App keeps the selection built
    }
    ImGui::TextDisabled("%zu physical records%s", forest.physicalStore().countTree(index),
                        forest.grabbedTree() == std::optional<core::TreeId>(id) ? " (held)" : "");
  }
  ImGui::Spacing();
  if (tracked::Button("Duplicate")) app.actions.push_back({EditAction::Kind::DuplicateTree, index, 0, {}});
  ImGui::SameLine();
  if (tracked::Button("Delete")) app.actions.push_back({EditAction::Kind::RemoveTree, index, 0, {}});
  return r;
}

/// Several trees selected on the map (Shift/Ctrl+click, box select): change species or delete them all,
/// one undo step each. Moving them is a drag on the map.
void multiTreeInspector(App& app) {
  const core::ForestDesc& f = app.document.forest;
  const std::vector<uint32_t>& trees = app.view.map.trees;
  ImGui::Text("%zu trees selected", trees.size());
  ImGui::TextDisabled("Drag one of them on the map to move them all.");
  if (ImGui::BeginCombo("Species", "change to...")) {
    for (size_t i = 0; i < f.species.size(); ++i) {
      if (ImGui::Selectable(f.species[i].id.c_str())) {
        app.view.authoring.edits.push_back({AuthoringEdit::Kind::SetSpecies, static_cast<uint32_t>(i), 0, {}, trees, {}, {}});
      }
    }
    ImGui::EndCombo();
  }
  widgets::probeLastItem("inspector.multi.species");
  if (ImGui::Button("Delete selected trees")) {
    app.view.authoring.edits.push_back({AuthoringEdit::Kind::DeleteTrees, 0, 0, {}, trees, {}, {}});
  }
  widgets::probeLastItem("inspector.multi.delete");
}

widgets::EditResult windInspector(App& app, uint32_t index) {
  core::WindPrimitive& wind = app.document.forest.winds[index];
  const std::string p = "/winds/" + std::to_string(index);
  listProblems(app, p + "/");
  const bool marked = hasProblem(app, p);
  markFields(marked);
  const widgets::WindEditResult r = widgets::drawWindEditor(wind, app.clock.time);
  unmarkFields(marked);
  if (r.addKey) app.actions.push_back({EditAction::Kind::AddKey, index, 0, {}});
  if (r.removeKey >= 0) app.actions.push_back({EditAction::Kind::RemoveKey, index, static_cast<uint32_t>(r.removeKey), {}});
  ImGui::Spacing();
  if (tracked::Button("Delete wind")) app.actions.push_back({EditAction::Kind::RemoveWind, index, 0, {}});
  return r.edit;
}

void drawShortcutSheet() {
  if (ImGui::CollapsingHeader("Mouse and keys", ImGuiTreeNodeFlags_DefaultOpen)) drawShortcutTables();  // app/shortcuts.h
}

}  // namespace

widgets::EditResult drawInspector(App& app, const PanelLayout& layout) {
  widgets::EditResult result;
  if (beginPanel("Inspector", layout.inspector.pos, layout.inspector.size)) {
    const Selection sel = app.selection;
    core::ForestDesc& f = app.document.forest;
    switch (sel.kind) {
      case Selection::Kind::Tree:
        if (app.view.map.trees.size() > 1) {
          multiTreeInspector(app);
        } else {
          result = treeInspector(app, sel.index);
        }
        break;
      case Selection::Kind::Wind: result = windInspector(app, sel.index); break;
      case Selection::Kind::GlobalWind: {
        ImGui::TextUnformatted("Global wind");
        listProblems(app, "/globalWind/");
        const bool marked = hasProblem(app, "/globalWind");
        markFields(marked);
        result = widgets::drawGlobalWindEditor(f.globalWind);
        unmarkFields(marked);
        break;
      }
      case Selection::Kind::Species: {
        core::SpeciesEntry& s = f.species[sel.index];
        ImGui::Text("Species '%s'", s.id.c_str());
        ImGui::TextDisabled("%s", s.path.empty() ? "embedded in the forest file" : s.path.c_str());
        ImGui::TextWrapped("Its parameters are in the Species panel. Save writes them to its species file.");
        if (tracked::Button("Add a tree of this species")) app.actions.push_back({EditAction::Kind::AddTree, sel.index, 0, {}});
        const std::string inUse = speciesInUse(f, sel.index);
        ImGui::BeginDisabled(!inUse.empty());
        if (ImGui::Button("Delete species")) {
          app.view.authoring.edits.push_back({AuthoringEdit::Kind::RemoveSpecies, sel.index, 0, {}, {}, {}, {}});
        }
        ImGui::EndDisabled();
        widgets::probeLastItem("inspector.species.delete");
        if (!inUse.empty()) ImGui::TextDisabled("Cannot delete: %s.", inUse.c_str());
        break;
      }
      case Selection::Kind::None: {
        ImGui::TextUnformatted("Forest");
        ImGui::SetNextItemWidth(-ImGui::GetFontSize() * 5.0f);
        const bool c = ImGui::InputText("Name", &f.name);
        result |= widgets::lastItemResult(c);
        ImGui::TextDisabled("%zu species, %zu trees, %zu winds", f.species.size(), f.trees.size(), f.winds.size());
        if (!app.forestProblems.empty()) {  // a file opened for repair: every number out of range, to select and fix
          listProblems(app, "/");
          if (hasProblem(app, "/camera") && tracked::Button("Store the current camera")) {
            app.actions.push_back({EditAction::Kind::StoreCamera, 0, 0, {}});
          }
        }
        ImGui::Spacing();
        if (ImGui::CollapsingHeader("Global wind")) result |= widgets::drawGlobalWindEditor(f.globalWind);
        ImGui::Spacing();
        ImGui::TextWrapped("Select a tree, a wind or a species in the Outliner, the Map or the viewport.");
        ImGui::Spacing();
        drawShortcutSheet();
        break;
      }
    }
  }
  ImGui::End();
  return result;
}

}  // namespace seedwood::editor
