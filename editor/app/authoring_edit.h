#pragma once
/// Structural edits of the authoring tools (species list, gallery, map tools), queued by panels into
/// AuthoringState::edits and applied after every panel has drawn, like app/edit_action.h. Each applied
/// edit that changes the document is one undo step.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "app/scatter_trees.h"

namespace seedwood::editor {

/// One queued authoring edit.
struct AuthoringEdit {
  enum class Kind : uint8_t {
    NewSpecies,       ///< an embedded species with the table's defaults
    SpeciesFromFile,  ///< an embedded species loaded from `path` (a preset)
    RemoveSpecies,    ///< species `index`; refused with the reason while a tree uses it
    UseSeed,          ///< the selected tree of species `index` takes `seed` (else a new tree of it does)
    PlaceTree,        ///< a tree of species `index` with `seed` at `at`
    DeleteTrees,      ///< the trees `trees`
    SetSpecies,       ///< the trees `trees` take species `index`
    Scatter,          ///< `scatter` applied to the forest
  };
  Kind kind = Kind::NewSpecies;
  uint32_t index = 0;
  uint32_t seed = 0;
  glm::vec2 at{0.0f};
  std::vector<uint32_t> trees;
  std::string path;
  ScatterRequest scatter;
};

}  // namespace seedwood::editor
