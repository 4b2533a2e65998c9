#pragma once
/// Applies the queued authoring edits (app/authoring_edit.h) after every panel has drawn.
#include <string>

#include "app/app.h"

namespace seedwood::editor {

/// Applies and clears app.view.authoring.edits in order; an edit that changed the document asks for one
/// undo step (App::pendingCommit). A refused edit (deleting a species trees use) leaves the document as it
/// was and says why in the status line.
void applyAuthoringEdits(App& app);

/// Why species `index` cannot be deleted ("3 trees use it: #0, #6, #9"), or "" when it can. Pure.
[[nodiscard]] std::string speciesInUse(const core::ForestDesc& forest, uint32_t index);

}  // namespace seedwood::editor
