#pragma once
/// The wind in the 3D viewport: a wind sock for the global wind, the wind field sampled at tree height (the
/// map's Field toggle), the winds' labels placed so that none overprints another, and handles on the
/// selected wind disk: drag the radius handle on its ring to resize it, the force arrow's tip to aim it
/// (each drag one undo step, within the loader's ranges of core/io/wind_field_table.h).
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "forest/forest_desc.h"
#include "render/line_vertex.h"

namespace seedwood::editor {

struct App;
struct ViewState;

/// What the viewport's wind overlay remembers between frames.
struct ViewportWindState {
  enum class Drag : uint8_t { None, Radius, Force };
  Drag drag = Drag::None;
  uint32_t wind = 0;                    ///< the wind being dragged
  glm::vec2 radiusHandle{-1e6f};        ///< screen px of the selected disk's handles in the last frame (tests, hover)
  glm::vec2 forceHandle{-1e6f};
  bool handlesShown = false;
  std::vector<glm::vec4> labels;        ///< screen rectangles (min x, min y, max x, max y) of the labels drawn
};

/// Height of the force arrows above the ground, m.
inline constexpr float kWindArrowLift = 1.5f;
/// The tip of a disk's force arrow drawn at centre `c` (on the ground): 2 m + 2.5 m per unit of horizontal force.
[[nodiscard]] glm::vec3 forceArrowTip(const core::WindPrimitive& w, glm::vec3 c);
/// The horizontal force whose arrow ends at `tip` (the inverse of forceArrowTip; z of the force kept).
[[nodiscard]] glm::vec3 forceFromTip(const core::WindPrimitive& w, glm::vec3 c, glm::vec3 tip);

/// Appends the wind sock of the global wind (where the forest starts) and, when `view.map.showField`, one arrow
/// of the sampled field per cell of a grid over the trees at their mean trunk height.
void appendViewportWindLines(const core::ForestDesc& doc, const ViewState& view, double time, std::vector<LineVertex>& out);

/// Draws the labels and the selected disk's handles over the viewport image and runs their drags; true while
/// a handle has the mouse (the viewport then neither orbits nor grabs). Call after the viewport's item.
bool drawViewportWind(App& app, glm::vec2 origin, glm::vec2 size);

}  // namespace seedwood::editor
