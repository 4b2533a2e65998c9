#pragma once
/// Undo and redo over whole-document snapshots: documents are small, so a snapshot stack is the simplest
/// thing that cannot drift out of sync with the document.
#include <cstddef>
#include <vector>

#include "forest/forest_desc.h"

namespace seedwood::editor {

/// Most undo steps kept; the oldest are dropped first.
inline constexpr size_t kMaxUndoSteps = 256;

/// Snapshots before (`undo`) and after (`redo`) the committed state `current`.
struct History {
  std::vector<core::ForestDesc> undo;  ///< oldest first
  std::vector<core::ForestDesc> redo;  ///< most recently undone last
  core::ForestDesc current;            ///< the document as of the last commit, undo or redo
};

/// Forgets every step; `doc` becomes the committed state (after New or Open).
void resetHistory(History& h, const core::ForestDesc& doc);
/// Records one step if `doc` differs from the committed state (call once per finished gesture).
/// Returns whether a step was recorded; a new step clears the redo stack.
bool commitHistory(History& h, const core::ForestDesc& doc);
/// Restores the state before the last step into `doc` (uncommitted edits are dropped). False if none.
bool undoHistory(History& h, core::ForestDesc& doc);
/// Re-applies the last undone step into `doc`. False if none.
bool redoHistory(History& h, core::ForestDesc& doc);

}  // namespace seedwood::editor
