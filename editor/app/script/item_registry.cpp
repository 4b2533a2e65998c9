#include "app/script/item_registry.h"

#include <imgui.h>
#include <imgui_internal.h>

namespace seedwood::editor {
namespace {

struct Registry {
  std::vector<RegisteredItem> filling, complete;
};

Registry& registry() {
  static Registry r;
  return r;
}

std::string_view visibleText(std::string_view label) {
  const size_t hashes = label.find("##");
  return hashes == std::string_view::npos ? label : label.substr(0, hashes);
}

bool labelMatches(std::string_view label, std::string_view q) {
  if (label == q) return true;
  if (q.rfind("##", 0) == 0) {
    const size_t hashes = label.find("##");
    return hashes != std::string_view::npos && label.substr(hashes) == q;
  }
  return !q.empty() && visibleText(label) == q;
}

}  // namespace

void registerItem(std::string_view label) {
  if (ImGui::GetCurrentContext() == nullptr || !ImGui::IsItemVisible()) return;
  const ImGuiWindow* w = ImGui::GetCurrentWindow();
  // A window's first frame may be laid out hidden (popups are measured first): not where it will be drawn.
  if (w && (w->Hidden || (w->RootWindow && w->RootWindow->Hidden))) return;
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  registry().filling.push_back(
      {std::string(label), w ? std::string(w->Name) : std::string(), ImGui::GetItemID(), {a.x, a.y}, {b.x, b.y}});
}

void registerRect(std::string_view label, glm::vec2 min, glm::vec2 max) {
  const ImGuiWindow* w = ImGui::GetCurrentContext() ? ImGui::GetCurrentWindow() : nullptr;
  registry().filling.push_back({std::string(label), w ? std::string(w->Name) : std::string(), 0, min, max});
}

void beginItemFrame() {
  Registry& r = registry();
  r.complete.swap(r.filling);
  r.filling.clear();
}

const std::vector<RegisteredItem>& registeredItems() { return registry().complete; }

const RegisteredItem* findItem(std::string_view query) {
  const std::vector<RegisteredItem>& items = registry().complete;
  for (auto it = items.rbegin(); it != items.rend(); ++it) {
    if (labelMatches(it->label, query)) return &*it;
  }
  // "Window/label": the window name may itself be "Title###id", so compare its visible text too.
  for (size_t slash = query.find('/'); slash != std::string_view::npos; slash = query.find('/', slash + 1)) {
    const std::string_view window = query.substr(0, slash), label = query.substr(slash + 1);
    for (auto it = items.rbegin(); it != items.rend(); ++it) {
      if ((it->window == window || visibleText(it->window) == window) && labelMatches(it->label, label)) return &*it;
    }
  }
  return nullptr;
}

}  // namespace seedwood::editor
