#include <cstdio>
#include <optional>
#include <vector>
#include <string>

#include <imgui.h>

#include "app/export_job.h"
#include "app/panels.h"
#include "app/script/item_registry.h"
#include "app/script/tracked_items.h"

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
    std::optional<LeaveAnswer> answer;
    if (tracked::Button("Save first", ImVec2(w, 0))) answer = LeaveAnswer::SaveFirst;
    ImGui::SameLine();
    if (tracked::Button("Discard changes", ImVec2(w, 0))) answer = LeaveAnswer::Discard;
    ImGui::SameLine();
    if (tracked::Button("Cancel", ImVec2(w, 0)) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
      answer = LeaveAnswer::Cancel;
    }
    if (answer) {
      ImGui::CloseCurrentPopup();
      answerLeavePrompt(app, *answer);
    }
    ImGui::EndPopup();
  }
}

void drawSavePrompt(App& app) {
  if (!app.messages.savePrompt) return;
  const SavePrompt& p = *app.messages.savePrompt;
  const char* title = p.aboutDrops ? "Save species file?###saveprompt" : "Shared species files###saveprompt";
  if (!ImGui::IsPopupOpen("###saveprompt")) ImGui::OpenPopup(title);
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.4f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (!ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) return;
  ImGui::PushTextWrapPos(display.x * 0.6f);
  std::optional<SaveAnswer> answer;
  const float w = ImGui::GetFontSize() * 11.0f;
  if (p.aboutDrops) {
    std::string list;
    for (const std::string& d : p.plan.dropped) list += (list.empty() ? "" : ", ") + d;
    ImGui::Text("%s is a species file: it holds the species only.", p.path.c_str());
    ImGui::Text("Saving it would drop %s.", list.c_str());
    ImGui::Spacing();
    if (tracked::Button("Save as forest...", ImVec2(w, 0))) answer = SaveAnswer::SaveAsForest;
    ImGui::SameLine();
    if (tracked::Button("Save species only", ImVec2(w, 0))) answer = SaveAnswer::DropExtras;
  } else {
    ImGui::TextUnformatted("Species edited here are used by other forests too:");
    for (const SharedSpeciesFile& s : p.plan.shared) {
      std::string users;
      for (const std::string& u : s.users) users += (users.empty() ? "" : ", ") + u;
      ImGui::BulletText("%s: used by %s", s.file.c_str(), users.c_str());
    }
    ImGui::Spacing();
    if (tracked::Button("Overwrite shared files", ImVec2(w, 0))) answer = SaveAnswer::OverwriteShared;
    ImGui::SameLine();
    if (tracked::Button("Save copies next to the forest", ImVec2(w * 1.4f, 0))) answer = SaveAnswer::CopyShared;
  }
  ImGui::SameLine();
  if (tracked::Button("Cancel", ImVec2(ImGui::GetFontSize() * 6.0f, 0)) ||
      ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
    answer = SaveAnswer::Cancel;
  }
  ImGui::PopTextWrapPos();
  if (answer) {
    ImGui::CloseCurrentPopup();
    answerSavePrompt(app, *answer);
  }
  ImGui::EndPopup();
}

/// A document opening in the background (app/open_job.h): its progress and a Cancel button.
void drawOpening(App& app) {
  const char* title = "Opening###opening";
  if (app.opening && !ImGui::IsPopupOpen(title)) ImGui::OpenPopup(title);
  if (!ImGui::IsPopupOpen(title)) return;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.4f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (!ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) return;
  if (!app.opening) {
    ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    return;
  }
  const OpenJob& job = *app.opening;
  ImGui::Text("Opening %s", job.path().c_str());
  const size_t built = job.treesBuilt(), total = job.treeCount();
  char label[64];
  if (total == 0) {
    std::snprintf(label, sizeof label, "reading the file");
  } else {
    std::snprintf(label, sizeof label, "%zu / %zu trees", built, total);
  }
  const float share = total == 0 ? 0.0f : static_cast<float>(built) / static_cast<float>(total);
  ImGui::ProgressBar(share, ImVec2(ImGui::GetFontSize() * 22.0f, 0), label);
  ImGui::TextDisabled("The current document stays open until this one is ready.");
  if (tracked::Button("Cancel", ImVec2(ImGui::GetFontSize() * 6.0f, 0)) ||
      ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
    app.opening->cancel();
  }
  ImGui::EndPopup();
}

/// An export running in the background (app/export_job.h): a small window, not modal (editing goes on: the
/// export works on a copy), with its progress and a Cancel button.
void drawExporting(App& app) {
  if (!app.exporting) return;
  const ExportJob& job = *app.exporting;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const float font = ImGui::GetFontSize();
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y - font * 4.0f), ImGuiCond_Always, ImVec2(0.5f, 1.0f));
  ImGui::SetNextWindowBgAlpha(0.92f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoFocusOnAppearing;
  if (ImGui::Begin("Exporting###exporting", nullptr, flags)) {
    ImGui::Text("Exporting %s: %s", job.what().c_str(), job.path().c_str());
    char label[32];
    std::snprintf(label, sizeof label, "%.0f %%", static_cast<double>(job.progress()) * 100.0);
    ImGui::ProgressBar(job.progress(), ImVec2(font * 22.0f, 0), label);
    registerItem("##export-progress");
    ImGui::SameLine();
    if (tracked::Button(job.cancelled() ? "Cancelling...##export" : "Cancel##export")) app.exporting->cancel();
    if (app.quitAfterExport) {
      ImGui::TextUnformatted("The editor quits once this file is written.");
      ImGui::SameLine();
      if (tracked::Button("Don't quit##export")) app.quitAfterExport = false;
    } else {
      ImGui::TextDisabled("Editing goes on: the export works on a copy. Cancel writes nothing.");
    }
  }
  ImGui::End();
}

/// Recovery files left by an editor that did not exit cleanly: restore or discard each, or decide later.
void drawRecoveryOffer(App& app) {
  const char* title = "Recover unsaved work###recovery";
  std::vector<Recovery>& offered = app.autosave.offered;
  if (!offered.empty() && !ImGui::IsPopupOpen(title) && !app.opening) ImGui::OpenPopup(title);
  if (!ImGui::IsPopupOpen(title)) return;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.4f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (!ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) return;
  ImGui::TextUnformatted("Seedwood did not exit cleanly. Unsaved work was autosaved:");
  ImGui::Spacing();
  std::optional<size_t> restore, discard;
  for (size_t i = 0; i < offered.size(); ++i) {
    const Recovery& r = offered[i];
    ImGui::PushID(static_cast<int>(i));
    ImGui::BulletText("%s: %zu trees, %zu species", r.documentPath.empty() ? "untitled forest" : r.documentPath.c_str(),
                      r.document.forest.trees.size(), r.document.forest.species.size());
    ImGui::SameLine();
    if (tracked::Button("Restore")) restore = i;
    ImGui::SameLine();
    if (tracked::Button("Discard")) discard = i;
    ImGui::PopID();
  }
  ImGui::Spacing();
  ImGui::TextDisabled("Restore opens it as an unsaved document; the file on disk is not changed until you save.");
  bool later = tracked::Button("Later", ImVec2(ImGui::GetFontSize() * 6.0f, 0)) ||
               ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape));
  if (later) offered.clear();  // the files stay; offered again at the next start
  if (restore) restoreRecovery(app, *restore);
  if (discard) discardRecovery(app, *discard);
  if (offered.empty() || restore) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

}  // namespace

void drawMessageModal(App& app) {
  drawOpening(app);
  drawExporting(app);
  drawRecoveryOffer(app);
  drawConfirmDiscard(app);
  drawSavePrompt(app);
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
    if (m.modalTitle.rfind("Could not", 0) == 0) ImGui::TextDisabled("The current document was kept as it was.");
    ImGui::Spacing();
    if (tracked::Button("OK", ImVec2(ImGui::GetFontSize() * 6.0f, 0)) ||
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
