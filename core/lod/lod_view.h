#pragma once
/// What per-branch LOD and culling need to know about the camera for one frame (docs/model.md §2.7):
/// the eye, the view-projection, the pixels-per-metre factor κ
/// and the six frustum planes. Built from Seedwood's orbit Camera, or from a game's own view and
/// projection matrices (world z up; view/up_axis.h converts a y-up engine's).
#include <array>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <seedwood/view/camera.h>

namespace seedwood::core {

/// The camera as seen by LOD and culling for one frame. Plain values.
struct LodView {
  glm::vec3 eye{0.0f};                 ///< m, world position of the eye
  glm::mat4 viewProjection{1.0f};      ///< world → clip, OpenGL conventions
  float viewportHeightPx = 1;          ///< H_px
  float kappa = 1;                     ///< κ = H_px / (2 tan(fov_y / 2)): px per metre at distance 1 m
  std::array<glm::vec4, 6> planes{};   ///< left, right, bottom, top, near, far; unit inward normal in xyz,
                                       ///< a point p is inside a plane iff dot(xyz, p) + w ≥ 0
  /// Whether a Forest culls by this view: false animates and meshes every tree (LOD still applies).
  bool cull = true;
};

/// The LOD view of camera `c` for a viewport of widthPx × heightPx pixels (both > 0). Pure.
[[nodiscard]] LodView makeLodView(const Camera& c, float widthPx, float heightPx);

/// The LOD view of a game's camera: its world → view matrix (rigid, z-up world), its perspective
/// projection (OpenGL-style clip space; a [0, 1]-depth or reversed-z projection only culls a little less
/// near the eye) and its viewport height in pixels (> 0). κ comes from the projection's vertical scale
/// (projection[1][1] = 1 / tan(fov_y / 2)), the eye from the inverse view. Pure.
[[nodiscard]] LodView makeLodView(const glm::mat4& view, const glm::mat4& projection, float heightPx);

/// `makeLodView(c, 1, 1)` with culling off: a Forest animates and meshes every tree, the eye still drives
/// animation LOD. What tools and tests that want the whole forest use. Pure.
[[nodiscard]] LodView unculledView(const Camera& c);

/// True unless the sphere (world centre, radius m) lies entirely outside one frustum plane. Conservative:
/// may keep a sphere near a frustum corner that is in fact outside. Pure.
[[nodiscard]] bool sphereVisible(const LodView& v, const glm::vec3& center, float radius);

}  // namespace seedwood::core
