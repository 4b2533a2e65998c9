#pragma once
/// What the inspector shows and the viewport highlights. Indices into the document; fixed up by the
/// actions that add or remove things (app/edit_action.h), so it never points past the end.
#include <cstdint>

namespace seedwood::editor {

/// The selected object.
struct Selection {
  enum class Kind : uint8_t { None, Tree, Wind, Species, GlobalWind };
  Kind kind = Kind::None;
  uint32_t index = 0;    ///< tree, wind or species index (Kind::Tree / Wind / Species)
  uint32_t species = 0;  ///< species shown in the species panel: follows the selected tree
  bool operator==(const Selection&) const = default;
};

}  // namespace seedwood::editor
