#pragma once
/// Inspector fields of one tree instance: species, seed (with a dice), position, yaw, scale.
#include <span>

#include "forest/forest_desc.h"
#include "widgets/edit_result.h"

namespace seedwood::widgets {

/// Edits `tree` in place; `species` lists the forest's species (for the combo; `tree.species` indexes it).
/// The dice replaces the seed by the next SplitMix64 value of the current one (deterministic).
EditResult drawTreeEditor(core::TreeInstance& tree, std::span<const core::SpeciesEntry> species);

}  // namespace seedwood::widgets
