#include "app/history.h"

#include <utility>

namespace seedwood::editor {

void resetHistory(History& h, const core::ForestDesc& doc) {
  h.undo.clear();
  h.redo.clear();
  h.current = doc;
}

bool commitHistory(History& h, const core::ForestDesc& doc) {
  if (doc == h.current) return false;
  if (h.undo.size() >= kMaxUndoSteps) h.undo.erase(h.undo.begin());
  h.undo.push_back(std::move(h.current));
  h.current = doc;
  h.redo.clear();
  return true;
}

bool undoHistory(History& h, core::ForestDesc& doc) {
  if (h.undo.empty()) {
    doc = h.current;  // still drop uncommitted edits
    return false;
  }
  h.redo.push_back(std::move(h.current));
  h.current = std::move(h.undo.back());
  h.undo.pop_back();
  doc = h.current;
  return true;
}

bool redoHistory(History& h, core::ForestDesc& doc) {
  if (h.redo.empty()) return false;
  h.undo.push_back(std::move(h.current));
  h.current = std::move(h.redo.back());
  h.redo.pop_back();
  doc = h.current;
  return true;
}

}  // namespace seedwood::editor
