#pragma once
/// The map: a 2D top view of a forest (x right, y up) with trees as dots coloured by species, wind disks at
/// their current centre, trajectories as polylines with draggable keys. Click selects, left-drag moves trees,
/// wind centres and keys, right/middle-drag pans, the wheel zooms about the cursor.
#include <cstdint>
#include <span>

#include <imgui.h>
#include <glm/vec2.hpp>

#include "forest/forest_desc.h"
#include "widgets/edit_result.h"

namespace seedwood::widgets {

/// Something on the map: a tree, a wind (its disk) or one key of a wind's trajectory.
struct MapItem {
  enum class Kind : uint8_t { None, Tree, Wind, Key };
  Kind kind = Kind::None;
  uint32_t index = 0;  ///< tree or wind index in the ForestDesc
  uint32_t key = 0;    ///< trajectory key index (Kind::Key)
  bool operator==(const MapItem&) const = default;
};

/// Caller-owned view and gesture state of one map (not part of the document).
struct MapView {
  glm::vec2 center{0.0f, 0.0f};  ///< m, world point at the middle of the widget
  float pixelsPerMetre = 6.0f;   ///< zoom, > 0
  bool fitted = false;           ///< false: the next draw frames the whole forest
  MapItem drag;                  ///< item being dragged (Kind::None when no drag)
  glm::vec2 dragOffset{0.0f};    ///< m, item position minus the cursor at the press
  glm::vec2 dragLast{0.0f};      ///< m, last applied item position (wind drags translate every key)
  bool dragMoved = false;        ///< the current drag changed the document
  glm::vec2 canvasOrigin{0.0f};  ///< screen px of the canvas's top-left at the last draw
  glm::vec2 canvasSize{1.0f};    ///< px, canvas size at the last draw
};

/// Screen pixel of the world ground point `w` (m) in the map as last drawn. Pure.
[[nodiscard]] glm::vec2 mapToScreen(const MapView& view, glm::vec2 w);

/// What the map did: document edits (one committed step per finished drag) and selection changes.
struct MapResult {
  EditResult edit;
  bool selectionChanged = false;
};

/// Draws the map of `forest` at time `time` (s) into a `size` pixel canvas at the cursor, editing
/// positions in place. `selected` is read and written (a click selects, a click on empty ground clears).
/// `crowns` (m, one per tree, may be empty) are the crown radii drawn around the dots (else an estimate from
/// the species); `camera` (may be null) is drawn as an eye marker.
MapResult drawMapView(core::ForestDesc& forest, MapView& view, double time, MapItem& selected, ImVec2 size,
                      std::span<const float> crowns = {}, const core::Camera* camera = nullptr);

/// A calm, distinct colour for species `index` (the same in the map, the outliner and the viewport). Pure.
[[nodiscard]] ImU32 speciesColor(size_t index);

}  // namespace seedwood::widgets
