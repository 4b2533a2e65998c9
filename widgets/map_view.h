#pragma once
/// The map: a 2D top view of a forest (x right, y up) with trees as dots coloured by species, wind disks at
/// their current centre, trajectories as polylines with draggable keys, the global wind as an arrow and,
/// on request, the sampled wind field as arrows on a grid. Tools: Select (click selects, Shift/Ctrl+click
/// adds or removes a tree, a drag on empty ground box-selects, left-drag moves the selected trees, wind
/// centres, keys, a selected wind's radius ring and force arrow; clicking a selected wind's path inserts a
/// key, right-clicking a key deletes it), Place (click places a tree), Scatter (drag a rectangle or a
/// circle) and Path (click points to draw a new trajectory for the selected wind). Right/middle-drag
/// pans, the wheel zooms about the cursor. Labels never overprint (widgets/label_placer.h).
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <imgui.h>
#include <glm/vec2.hpp>

#include "forest/forest_desc.h"
#include "widgets/edit_result.h"

namespace seedwood::widgets {

/// Something on the map: a tree, a wind (its disk), one key of a wind's trajectory, or a handle of the
/// selected wind (its radius ring, its force arrow's tip).
struct MapItem {
  enum class Kind : uint8_t { None, Tree, Wind, Key, Radius, Force };
  Kind kind = Kind::None;
  uint32_t index = 0;  ///< tree or wind index in the ForestDesc
  uint32_t key = 0;    ///< trajectory key index (Kind::Key)
  bool operator==(const MapItem&) const = default;
};

/// What a left press on the map does.
enum class MapTool : uint8_t {
  Select,         ///< select, box-select, move, wind handles
  Place,          ///< click places a tree (MapResult::placeAt)
  ScatterRect,    ///< drag a rectangle to scatter in (MapResult::region)
  ScatterCircle,  ///< drag from a centre out to scatter in a circle (MapResult::region)
  Path,           ///< click points: a new trajectory for the selected wind
};

/// A region dragged with a Scatter tool, in metres.
struct MapRegion {
  bool circle = false;
  glm::vec2 a{0.0f};  ///< rectangle corner or circle centre
  glm::vec2 b{0.0f};  ///< opposite corner or a point on the circle
};

/// Pixels per unit of force of the force arrow (so its tip is a handle: tip = centre + force × this).
inline constexpr float kForcePixels = 22.0f;
/// A new trajectory key drawn with the Path tool comes this many seconds per metre after the last.
inline constexpr float kPathSecondsPerMetre = 0.2f;

/// Caller-owned view and gesture state of one map (not part of the document).
struct MapView {
  glm::vec2 center{0.0f, 0.0f};  ///< m, world point at the middle of the widget
  float pixelsPerMetre = 6.0f;   ///< zoom, > 0
  bool fitted = false;           ///< false: the next draw frames the whole forest
  MapTool tool = MapTool::Select;
  std::vector<uint32_t> trees;   ///< trees selected together (multi-selection), sorted
  bool showField = false;        ///< draw the sampled wind field
  MapItem drag;                  ///< item being dragged (Kind::None when no drag)
  glm::vec2 dragOffset{0.0f};    ///< m, item position minus the cursor at the press
  glm::vec2 dragLast{0.0f};      ///< m, last applied item position (wind and multi drags translate)
  bool dragMoved = false;        ///< the current drag changed the document
  bool boxing = false;           ///< a box selection or a region drag is in progress
  glm::vec2 boxStart{0.0f}, boxEnd{0.0f};  ///< m, its corners
  bool pathStarted = false;      ///< the Path tool has placed its first key
  glm::vec2 pressPos{0.0f};      ///< px, where the right button went down (a right click, not a pan)
  glm::vec2 canvasOrigin{0.0f};  ///< screen px of the canvas's top-left at the last draw
  glm::vec2 canvasSize{1.0f};    ///< px, canvas size at the last draw
};

/// Screen pixel of the world ground point `w` (m) in the map as last drawn. Pure.
[[nodiscard]] glm::vec2 mapToScreen(const MapView& view, glm::vec2 w);
/// World ground point (m) under screen pixel `s` in the map as last drawn. Pure.
[[nodiscard]] glm::vec2 mapToWorld(const MapView& view, glm::vec2 s);

/// What the map did: document edits in place (one committed step per finished drag) and selection changes,
/// and requests for the caller (new trees go through the caller's undoable edits).
struct MapResult {
  EditResult edit;
  bool selectionChanged = false;
  std::optional<glm::vec2> placeAt;  ///< Place tool: a click at this point (m)
  std::optional<MapRegion> region;   ///< Scatter tools: a finished region drag
};

/// Draws the map of `forest` at time `time` (s) into a `size` pixel canvas at the cursor, editing
/// positions, radii, forces and keys in place. `selected` is read and written (a click selects, a click on
/// empty ground clears). `crowns` (m, one per tree, may be empty) are the crown radii drawn around the
/// dots (else an estimate from the species); `camera` (may be null) is drawn as an eye marker.
MapResult drawMapView(core::ForestDesc& forest, MapView& view, double time, MapItem& selected, ImVec2 size,
                      std::span<const float> crowns = {}, const core::Camera* camera = nullptr);

/// A calm, distinct colour for species `index` (the same in the map, the outliner and the viewport). Pure.
[[nodiscard]] ImU32 speciesColor(size_t index);

/// Inserts a key into `path` at `point` between keys `k` and `k + 1`, at the time a fraction `s` in (0, 1)
/// between theirs; returns the new key's index.
uint32_t insertTrajectoryKey(core::Trajectory& path, uint32_t k, float s, glm::vec2 point);

}  // namespace seedwood::widgets
