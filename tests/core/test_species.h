#pragma once
// Small hand-made species for core tests: exact counts when variation and noise are off.
#include "species/species_params.h"

namespace seedwood::core::test {

/// A 3-level tree with fixed counts (3, 4, 2 children), no random variation and no noise.
inline SpeciesParams regularSpecies() {
  SpeciesParams s;
  s.name = "regular";
  s.levels = 3;
  s.noiseAmplitude = 0;
  s.wobble = 0;
  const float counts[] = {3, 4, 2};
  for (int l = 0; l < 3; ++l) {
    s.level[l].children = counts[l];
    s.level[l].childrenVar = 0;
    s.level[l].radiusRatio = 0.4f;
    s.level[l].angle = 50;
  }
  s.leavesPerBranch = 5;
  return s;
}

/// The default broad tree with its noise and curvature, as a designer would start.
inline SpeciesParams naturalSpecies() {
  SpeciesParams s;
  s.levels = 3;
  s.trunkCurvature = 3;
  s.level[0].curvature = 8;
  s.level[1].curvature = -15;
  s.level[1].leader = true;
  return s;
}

}  // namespace seedwood::core::test
