#pragma once
/// The species parameter panel: one slider per row of core's parameter table, with its unit,
/// range and help as tooltip. Adding a parameter to the table adds it here.
#include "species/species_params.h"
#include "widgets/edit_result.h"

namespace seedwood::widgets {

/// Draws every field of `species` (grouped as in the file format) and edits it in place.
EditResult drawSpeciesPanel(core::SpeciesParams& species);

}  // namespace seedwood::widgets
