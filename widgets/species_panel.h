#pragma once
/// The species parameter panel: one slider per row of core's parameter table, with its unit,
/// range and help as tooltip. Adding a parameter to the table adds it here.
#include <span>

#include "species/species_params.h"
#include "species/validate_species.h"
#include "widgets/edit_result.h"

namespace seedwood::widgets {

/// Draws every field of `species` (grouped as in the file format) and edits it in place. Fields named by
/// a `problems` pointer (validateSpecies) are drawn in the error colour with the message as tooltip; the
/// problems themselves are listed above the fields.
EditResult drawSpeciesPanel(core::SpeciesParams& species, std::span<const core::Problem> problems = {});

}  // namespace seedwood::widgets
