#pragma once
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace seedwood::editor {

/// How the scene is lit and framed. Plain values; colours are linear RGB. Defaults: late-afternoon sun.
struct RenderSettings {
  glm::vec3 sunDirection = glm::normalize(glm::vec3(-0.60f, 0.50f, 0.50f));  ///< unit, world, points towards the sun
  glm::vec3 sunColor{1.0f, 0.80f, 0.58f};     ///< linear RGB of sunlight (multiplied by sunIntensity)
  float sunIntensity = 3.0f;                  ///< relative radiance of the sun vs the sky colours
  float exposure = 1.0f;                      ///< multiplier before tone mapping
  bool shadows = true;                        ///< directional sun shadow map
  int shadowMapSize = 2048;                   ///< texels per side, in [256, 8192]
  float shadowRadius = 0.0f;                  ///< m; 0 fits the mesh bounds, > 0: this radius around cam.target
  int shadowFilter = 1;                       ///< PCF kernel radius in taps (each a 2x2 hardware PCF): 1 = 3x3, 0 = one tap
  /// Frames in a row the shadow map may be kept although its casters moved (same light and size): 0 draws it
  /// whenever they move, 1 every other frame, 2 every third (the viewport's cheap mode on a software renderer
  /// while things move: the shadows of swaying leaves at most two frames late).
  int shadowReuseFrames = 0;
  glm::vec3 skyZenith{0.06f, 0.18f, 0.56f};   ///< sky colour straight up
  glm::vec3 skyHorizon{0.56f, 0.64f, 0.76f};  ///< sky colour at the horizon; also the fog colour
  glm::vec3 groundColor{0.075f, 0.12f, 0.03f}; ///< albedo of the grass
  float fogDistance = 600.0f;                 ///< m, fog reaches 63 % here; the ground disk ends at 2.5x this
  float leafTranslucency = 0.55f;             ///< share of sunlight passing through a leaf lit from behind, in [0, 1]
  bool drawGround = true;                     ///< ground disk at z = 0
  bool drawSky = true;                        ///< sky gradient behind everything (else clears to skyHorizon)
  bool operator==(const RenderSettings&) const = default;
};

}  // namespace seedwood::editor
