#include <imgui.h>

#include "app/panels.h"

namespace seedwood::editor {

namespace {

void drawConfirmDiscard(App& app) {
  Messages& m = app.messages;
  if (!m.confirmDiscard) return;
  if (!ImGui::IsPopupOpen("Unsaved changes")) ImGui::OpenPopup("Unsaved changes");
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.4f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::Text("%s has unsaved changes.", app.document.path.empty() ? "This forest" : app.document.path.c_str());
    ImGui::Spacing();
    const float w = ImGui::GetFontSize() * 8.0f;
    if (ImGui::Button("Save first", ImVec2(w, 0))) {
      if (app.document.path.empty()) {
        app.view.fileDialog = {true, true, "untitled.forest.json"};  // choose a file; the user leaves afterwards
      } else {
        app.actions.push_back({EditAction::Kind::Save, 0, 0, {}});
        app.actions.push_back(*m.confirmDiscard);  // skipped if the save fails (its error stops the queue)
      }
      m.confirmDiscard.reset();
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard changes", ImVec2(w, 0))) {
      app.actions.push_back(*m.confirmDiscard);
      m.confirmDiscard.reset();
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(w, 0)) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
      m.confirmDiscard.reset();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

}  // namespace

void drawMessageModal(App& app) {
  drawConfirmDiscard(app);
  Messages& m = app.messages;
  if (m.modalTitle.empty()) return;
  const std::string id = m.modalTitle + "###message";
  if (!ImGui::IsPopupOpen("###message")) ImGui::OpenPopup(id.c_str());
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.4f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSizeConstraints(ImVec2(ImGui::GetFontSize() * 24.0f, 0), ImVec2(display.x * 0.7f, display.y * 0.7f));
  if (ImGui::BeginPopupModal(id.c_str(), nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::PushTextWrapPos(display.x * 0.65f);
    ImGui::TextUnformatted(m.modalText.c_str());
    ImGui::PopTextWrapPos();
    ImGui::Spacing();
    ImGui::TextDisabled("The current document was kept as it was.");
    ImGui::Spacing();
    if (ImGui::Button("OK", ImVec2(ImGui::GetFontSize() * 6.0f, 0)) ||
        ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter)) ||
        ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
      m.modalTitle.clear();
      m.modalText.clear();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

}  // namespace seedwood::editor
