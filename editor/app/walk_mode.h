#pragma once
/// Walk mode: a first-person player walking through the forest, as in the paper's game setting (§1, §6:
/// a player among the trees who pushes branches aside). W/A/S/D move on the ground at the walking speed
/// (Shift runs), a left drag looks around, the wheel changes the speed, Ctrl+drag still grabs a branch,
/// Esc (or the toolbar's Walk button) goes back to the orbit camera. The viewport's camera is derived from
/// the walker each frame, so rendering, LOD and picking see the player's eye.
#include <glm/vec2.hpp>

#include "view/camera.h"

namespace seedwood::editor {

/// The walker: where it stands and looks, and the orbit camera to return to.
struct WalkState {
  bool active = false;
  glm::vec2 position{0.0f};  ///< m, on the ground (z = 0)
  float heading = 0;         ///< degrees about +z, 0 looks along +y (as core::Camera::yaw)
  float look = 0;            ///< degrees above the horizon, in [-80, 80]
  float eyeHeight = 1.7f;    ///< m above the ground
  float speed = 1.5f;        ///< m/s walking (a walking pace); Shift: 3x
  core::Camera orbit;        ///< the orbit camera when the walk started
};

/// One frame of walking input.
struct WalkInput {
  bool forward = false, back = false, left = false, right = false;
  bool run = false;           ///< Shift: three times the speed
  glm::vec2 lookPixels{0.0f}; ///< mouse drag this frame, px (right turns right, down looks down)
  float wheel = 0;            ///< wheel steps: each multiplies the speed by 1.25 (0.2 to 20 m/s)
};

/// Starts walking where the orbit camera's eye stands, looking its way (level); keeps `camera` to return to.
void enterWalk(WalkState& w, const core::Camera& camera);
/// Moves and turns the walker by one frame of `dt` seconds. Pure.
void stepWalk(WalkState& w, const WalkInput& in, float dt);
/// The camera at the walker's eye, looking where it looks (the field of view and planes of `like`). Pure.
[[nodiscard]] core::Camera walkCamera(const WalkState& w, const core::Camera& like);
/// Stops walking; returns the orbit camera to use again.
[[nodiscard]] core::Camera leaveWalk(WalkState& w);

}  // namespace seedwood::editor
