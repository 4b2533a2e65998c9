#include "app/help_menu.h"

#include <algorithm>

#include <imgui.h>

#include "app/app.h"
#include "app/script/tracked_items.h"
#include "app/shortcuts.h"
#include "version.h"

namespace seedwood::editor {
namespace {

/// A window in the middle of the display, `em` font sizes wide, closed by its close button or Esc.
bool beginHelpWindow(const char* title, bool* open, float em) {
  if (!*open) return false;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.45f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(std::min(ImGui::GetFontSize() * em, display.x * 0.9f), 0.0f), ImGuiCond_Appearing);
  ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(display.x * 0.95f, display.y * 0.85f));
  if (!ImGui::Begin(title, open, ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::End();
    return false;
  }
  if (ImGui::IsWindowFocused() && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) *open = false;
  return true;
}

void step(const char* title, const char* text) {
  ImGui::TextUnformatted(title);
  ImGui::Indent();
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextDisabled("%s", text);
  ImGui::PopTextWrapPos();
  ImGui::Unindent();
  ImGui::Spacing();
}

}  // namespace

std::string aboutVersion() {
  const Version v = version();
  return "Seedwood " + std::to_string(v.major) + "." + std::to_string(v.minor) + "." + std::to_string(v.patch);
}

void drawHelpMenu(App& app) {
  if (!tracked::BeginMenu("Help")) return;
  HelpWindows& h = app.view.help;
  if (tracked::MenuItem("Getting started")) h.gettingStarted = true;
  if (tracked::MenuItem("Keyboard shortcuts", "F1")) h.shortcuts = true;
  ImGui::Separator();
  if (tracked::MenuItem("About Seedwood")) h.about = true;
  ImGui::EndMenu();
}

void drawHelpWindows(App& app) {
  HelpWindows& h = app.view.help;
  if (beginHelpWindow("Keyboard shortcuts###help.shortcuts", &h.shortcuts, 30.0f)) {
    drawShortcutTables();
    ImGui::End();
  }
  if (beginHelpWindow("Getting started###help.start", &h.gettingStarted, 34.0f)) {
    step("1. Look around", "Drag in the viewport to orbit, right-drag to pan, wheel to zoom. F frames the whole forest.");
    step("2. Pick a tree", "Click a tree in the viewport, the Outliner or the Map. The Inspector shows its seed and place; "
                           "the Species panel the parameters all trees of its species share.");
    step("3. Shape the species", "Drag the sliders in the Species panel: the trees regenerate as you drag. Values "
                                 "outside the allowed range are marked red and the trees keep their last valid shape.");
    step("4. Add wind", "Edit > Add wind puts a wind primitive in the forest; drag its keys on the Map to give it a "
                        "trajectory and press Space to play.");
    step("5. Touch a branch", "Ctrl + drag a branch (or the Grab tool, G): physics takes over where you pull and hands "
                              "back to the procedural motion when you let go.");
    step("6. Save", "Ctrl+S writes the forest and the species files it uses. Unsaved work is also autosaved and offered "
                    "again after a crash. File > Open Recent lists the last files.");
    ImGui::TextDisabled("More in the user guide that comes with Seedwood (docs/user-guide.md).");
    ImGui::End();
  }
  if (beginHelpWindow("About Seedwood###help.about", &h.about, 26.0f)) {
    ImGui::TextUnformatted(aboutVersion().c_str());
    registerItem("##about.version");
    ImGui::Spacing();
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextDisabled("Trees and forests that move in the wind and under the hand, after \"An Interactive Forest\" "
                        "(Di Giacomo, Capo, Faure, 2001): procedural animation far away, physics where you touch.");
    ImGui::Spacing();
    ImGui::TextDisabled("Built with Dear ImGui %s, GLFW, OSMesa, GLM, nlohmann/json, tinygltf, meshoptimizer and stb.",
                        IMGUI_VERSION);
    ImGui::PopTextWrapPos();
    ImGui::End();
  }
}

}  // namespace seedwood::editor
