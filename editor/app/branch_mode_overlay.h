#pragma once
/// "Why does this tree move?": the animation partition of the paper's Fig. 3 drawn over the viewport, each
/// branch's centreline coloured by how it is animated this frame (physical, blending, procedural, fixed),
/// with a legend counting the branches per mode. Toggled in View > Branch modes overlay (or the toolbar's
/// Modes button); live while grabbing and as trees change animation LOD.
#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "app/app.h"

namespace seedwood::editor {

/// The four modes in legend order: physical, blending, procedural, fixed (animation/animate_tree.h).
inline constexpr int kBranchModes = 4;

/// One branch centreline of the overlay (world, m) and its mode index in legend order.
struct ModeSegment {
  glm::vec3 base{0.0f}, tip{0.0f};
  int mode = 0;
  int depth = 0;
};

/// Legend index of a core::BranchMode.
[[nodiscard]] int legendIndex(core::BranchMode m);
/// The colour of legend index `i` (ImGui packed ABGR), as in the paper's Fig. 3: physical red, blending
/// orange, procedural green, fixed grey-blue.
[[nodiscard]] uint32_t modeColor(int i);
/// Appends the centrelines of tree `t` as animated by `forest` now. Pure apart from writing `out`.
void appendModeSegments(const core::Forest& forest, core::TreeId t, std::vector<ModeSegment>& out);
/// The trees the overlay shows: the selected (and the grabbed) tree, else every tree of a forest of at
/// most 24 trees.
[[nodiscard]] std::vector<core::TreeId> overlayTrees(const App& app);
/// Draws the overlay and its legend over the viewport image (origin and size in screen px).
void drawBranchModeOverlay(App& app, glm::vec2 origin, glm::vec2 size);

}  // namespace seedwood::editor
