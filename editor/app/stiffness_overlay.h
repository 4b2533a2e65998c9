#pragma once
/// "Why does this branch barely move?": each branch's centreline coloured by its joint stiffness
/// k = c_k d̄² / l (docs/model.md §5.2, with its species' stiffness scale: docs/animation.md, "Per-species
/// response"), on a log scale from the softest (blue) to the stiffest (yellow) branch shown, with a legend
/// of that range in N·m/rad. Toggled in View > Stiffness overlay or the toolbar's Stiffness button; one
/// overlay at a time (it replaces the branch-mode overlay). The same trees as app/branch_mode_overlay.h.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "app/app.h"

namespace seedwood::editor {

/// One branch centreline (world, m) and its stiffness k (N·m/rad).
struct StiffnessSegment {
  glm::vec3 base{0.0f}, tip{0.0f};
  float stiffness = 0;
  int depth = 0;
};

/// Appends the centrelines of tree `t` as posed by `forest` now, with the stiffness its physics uses.
/// Pure apart from writing `out`.
void appendStiffnessSegments(const core::Forest& forest, core::TreeId t, std::vector<StiffnessSegment>& out);
/// The colour (ImGui packed ABGR) of a position in [0, 1] on the soft → stiff ramp: blue, teal, yellow.
[[nodiscard]] uint32_t stiffnessColor(float position);
/// Where a stiffness sits on the ramp between `softest` and `stiffest` (log scale, clamped to [0, 1]).
[[nodiscard]] float stiffnessPosition(float stiffness, float softest, float stiffest);
/// Draws the overlay and its legend over the viewport image (origin and size in screen px).
void drawStiffnessOverlay(App& app, glm::vec2 origin, glm::vec2 size);

}  // namespace seedwood::editor
