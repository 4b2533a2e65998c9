#pragma once
/// Gradient noise after Perlin 2002 ("Improving Noise"), our own implementation so that
/// results are bit-identical across platforms. Output is in [-1, 1], zero at integer lattice points.
#include <cstdint>

namespace seedwood::core {

/// 1D gradient noise at x. Pure; continuous with a continuous first derivative.
[[nodiscard]] float noise1(float x);
/// 2D gradient noise at (x, y). Pure.
[[nodiscard]] float noise2(float x, float y);
/// Sum of `octaves` octaves of noise1 (lacunarity 2, gain 0.5), normalised back to about [-1, 1].
[[nodiscard]] float fbm1(float x, int octaves);

}  // namespace seedwood::core
