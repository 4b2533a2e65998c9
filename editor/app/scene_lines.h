#pragma once
/// The viewport's overlay lines: wind disks with force arrows, trajectories, the selected tree's bounding
/// circle and the grab spring.
#include <span>
#include <vector>

#include "app/selection.h"
#include "app/view_state.h"
#include "forest/forest.h"
#include "render/line_vertex.h"

namespace seedwood::editor {

/// The point of the held branch the grab spring pulls (world, m), or false when tree `t` holds no grab.
[[nodiscard]] bool grabbedPoint(const core::Forest& forest, core::TreeId t, glm::vec3& out);

/// Rebuilds `out` (cleared first) for the document `doc` animated by `forest` at `time` (s); `crowns` are the
/// trees' crown radii (m, SceneCache::crowns).
void buildSceneLines(const core::ForestDesc& doc, const core::Forest& forest, std::span<const float> crowns,
                     const Selection& selection, const ViewState& view, double time, std::vector<LineVertex>& out);

}  // namespace seedwood::editor
