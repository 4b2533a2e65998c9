// An upper bound of a tree's reach from its species (skeleton/reach_bound.h), following generateSkeleton's
// rules (skeleton/generate_skeleton.cpp) with every noise term (|noise1| ≤ 1) and jitter at its extreme.
#include "skeleton/reach_bound.h"

#include <algorithm>
#include <cmath>

#include "skeleton/skeleton.h"

namespace seedwood::core {

float skeletonReachBound(const SpeciesParams& sp) {
  const float amp = std::fabs(sp.noiseAmplitude);
  const float wobble = std::fabs(sp.wobble);
  const float leafReach = std::fabs(sp.leafSize) * 1.2f * (1.0f + std::fabs(sp.leafAspect));
  const int levels = std::clamp(sp.levels, 0, kMaxLevels);
  float length = std::fabs(sp.trunkLength) * (1.0f + 0.5f * amp);  // the trunk's
  float diameter = std::fabs(sp.trunkDiameter);
  float base = 0;  // farthest a branch origin of this depth lies from the root
  float reach = 0;
  for (int d = 0; d <= levels; ++d) {
    // A branch reaches its length along its arc (a chord is never longer), the wobble, its base diameter and,
    // if it carries leaves, the largest leaf.
    reach = std::max(reach, base + length + 1.5f * wobble * length + diameter + leafReach);
    if (d == levels) break;
    const LevelParams& lp = sp.level[static_cast<size_t>(d)];
    // Children sit at up to `along` of the mother's length (a leader at her tip), the wobble there at most
    // √2 · wobble · along of it.
    const float along = std::max({1.0f, std::fabs(lp.insertMin), std::fabs(lp.insertMax)});
    base += along * length * (1.0f + 1.5f * wobble);
    const float falloff = std::max(1.0f, std::fabs(1.0f - lp.lengthFalloff));
    length = std::max(0.01f, length * std::fabs(lp.lengthRatio) * falloff * (1.0f + amp));
    // Never thicker than the mother where it starts: her diameter there is at most (1 + |taper − 1| along) hers.
    diameter = std::max(0.0005f, diameter * (1.0f + std::fabs(sp.taper - 1.0f) * along));
  }
  return reach;
}

float treeBoundsRadiusBound(const SpeciesParams& species, float scale) {
  return 1.001f * 2.7321f * std::fabs(scale) * skeletonReachBound(species) + 1e-3f;
}

}  // namespace seedwood::core
