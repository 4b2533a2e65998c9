#include "widgets/tree_editor.h"

#include <algorithm>

#include <imgui.h>

#include "math/rng.h"

namespace seedwood::widgets {

namespace {

/// Draws the next field red when `marked`; pair with unmark().
void mark(bool marked) {
  if (!marked) return;
  ImGui::PushStyleColor(ImGuiCol_FrameBg, IM_COL32(150, 40, 40, 255));
  ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(255, 200, 190, 255));
}
void unmark(bool marked) {
  if (marked) ImGui::PopStyleColor(2);
}

}  // namespace

EditResult drawTreeEditor(core::TreeInstance& tree, std::span<const core::SpeciesEntry> species, const TreeFieldMarks& marks) {
  EditResult result;
  const float avail = ImGui::GetContentRegionAvail().x;  // fields keep half the panel when labels would squeeze them
  ImGui::PushItemWidth(std::max(avail - ImGui::GetFontSize() * 6.5f, avail * 0.55f));

  const char* current = tree.species < species.size() ? species[tree.species].id.c_str() : "?";
  if (ImGui::BeginCombo("Species", current)) {
    for (size_t i = 0; i < species.size(); ++i) {
      const bool selected = i == tree.species;
      if (ImGui::Selectable(species[i].id.c_str(), selected) && !selected) {
        tree.species = static_cast<uint32_t>(i);
        result |= EditResult{true, true};
      }
    }
    ImGui::EndCombo();
  }

  const float diceWidth = ImGui::GetFrameHeight() * 2.2f;
  ImGui::SetNextItemWidth(ImGui::CalcItemWidth() - diceWidth - ImGui::GetStyle().ItemInnerSpacing.x);
  bool c = ImGui::InputScalar("##seed", ImGuiDataType_U32, &tree.seed, nullptr, nullptr, "%u");
  result |= lastItemResult(c);
  ImGui::SameLine(0.0f, ImGui::GetStyle().ItemInnerSpacing.x);
  if (ImGui::Button("Dice", ImVec2(diceWidth, 0.0f))) {
    tree.seed = static_cast<uint32_t>(core::mix64(tree.seed) >> 32);
    result |= EditResult{true, true};
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("A new seed: same species, another individual.");
  ImGui::SameLine(0.0f, ImGui::GetStyle().ItemInnerSpacing.x);
  ImGui::TextUnformatted("Seed");

  mark(marks.position);
  c = ImGui::DragFloat2("Position (m)", &tree.transform.position.x, 0.05f, -1e5f, 1e5f, "%.2f");
  unmark(marks.position);
  result |= lastItemResult(c);
  mark(marks.yaw);
  c = ImGui::SliderFloat("Yaw (deg)", &tree.transform.yaw, 0.0f, 360.0f, "%.1f");
  unmark(marks.yaw);
  result |= lastItemResult(c);
  mark(marks.scale);
  c = ImGui::DragFloat("Scale", &tree.transform.scale, 0.005f, 0.05f, 100.0f, marks.scale ? "%g" : "%.3f", ImGuiSliderFlags_AlwaysClamp);
  unmark(marks.scale);
  if (c) tree.transform.scale = std::clamp(tree.transform.scale, 0.05f, 100.0f);
  result |= lastItemResult(c);

  ImGui::PopItemWidth();
  return result;
}

}  // namespace seedwood::widgets
