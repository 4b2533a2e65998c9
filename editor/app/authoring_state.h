#pragma once
/// View state of the authoring tools (species locks, gallery, map tools, overlays, plots): not saved in
/// the document and not undone. One member of ViewState.
#include <vector>

#include "app/authoring_edit.h"
#include "widgets/species_panel.h"

namespace seedwood::editor {

/// Everything the authoring panels and tools remember between frames.
struct AuthoringState {
  widgets::SpeciesPanelState speciesPanel;  ///< locks and the randomize counter of the Species panel
  std::vector<AuthoringEdit> edits;         ///< queued this frame, applied after the panels (applyAuthoringEdits)
  ScatterRequest scatter;                   ///< the Scatter tools' settings (region and species set per use)
  uint32_t scatterCount = 0;                ///< scatters so far: each draws from the next scatter seed
};

}  // namespace seedwood::editor
