#pragma once
/// Inspector fields of one tree instance: species, seed (with a dice), position, yaw, scale.
#include <span>

#include "forest/forest_desc.h"
#include "widgets/edit_result.h"

namespace seedwood::widgets {

/// Fields drawn red: their value is out of the file's range (a forest opened for repair).
struct TreeFieldMarks {
  bool position = false, yaw = false, scale = false;
};

/// Edits `tree` in place; `species` lists the forest's species (for the combo; `tree.species` indexes it).
/// The dice replaces the seed by the next SplitMix64 value of the current one (deterministic). A marked
/// field is drawn red and shows its value as it is until edited.
EditResult drawTreeEditor(core::TreeInstance& tree, std::span<const core::SpeciesEntry> species, const TreeFieldMarks& marks = {});

}  // namespace seedwood::widgets
