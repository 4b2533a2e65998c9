#pragma once
/// The scripted walk every forest benchmark and the forest tests play (docs/performance.md, "Measured"): a
/// straight line at 3 m above the ground, the camera 10 m behind the walker looking along the path, pitched
/// down 8°, 60° field of view, fog (far plane) at 250 m.
#include <seedwood/forest/forest_desc.h>
#include <seedwood/view/camera.h>

#include <glm/vec3.hpp>

namespace seedwood::bench {

inline constexpr float kWalkViewWidth = 1920, kWalkViewHeight = 1080;  ///< the bench's view, px
inline constexpr double kWalkFrameStep = 1.0 / 30.0;                   ///< s of wind time per walk frame

/// A walk from `from` to `to` in `frames` frames (the walker at `from` on frame 0, at `to` on the last).
struct Walk {
  glm::vec3 from{0.0f}, to{0.0f};
  int frames = 240;

  /// The camera of frame k (0 ≤ k < frames).
  [[nodiscard]] core::Camera camera(int k) const;
  /// The camera when the walker has gone `metres` along the path from `from` (may run past `to`).
  [[nodiscard]] core::Camera cameraAt(float metres) const;
};

/// The walk across a forest: its trees' bounding box, from 10 % in from one corner to 10 % in from the
/// opposite one (for presets/forests/forest256.json: (−80, −70) to (80, 70)).
[[nodiscard]] Walk walkAcross(const core::ForestDesc& desc, int frames);

}  // namespace seedwood::bench
