#pragma once
// Small hand-made species for core tests: exact counts when variation and noise are off.
#include <numbers>
#include <optional>

#include <glm/vec3.hpp>

#include "forest/forest_desc.h"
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

/// The 53-branch test tree of docs/model.md §7: no noise, no taper, no leaves.
inline SpeciesParams modelTree() {
  SpeciesParams s;
  s.name = "model-test";
  s.levels = 3;
  s.trunkLength = 6;
  s.trunkDiameter = 0.30f;
  s.taper = 1;
  s.noiseAmplitude = 0;
  s.wobble = 0;
  s.leavesPerBranch = 0;
  const float children[] = {4, 3, 3}, length[] = {0.5f, 0.4f, 0.4167f}, radius[] = {0.3333f, 0.35f, 0.343f},
              angle[] = {50, 40, 35};
  for (int l = 0; l < 3; ++l) {
    LevelParams& p = s.level[l];
    p.children = children[l];
    p.childrenVar = 0;
    p.lengthRatio = length[l];
    p.radiusRatio = radius[l];
    p.angle = angle[l];
    p.angleVar = 0;
    p.rollVar = 0;
    p.insertMin = 0.55f;
    p.insertMax = 0.95f;
  }
  return s;
}

/// modelTree (with `physics`) alone in a forest, seed 1, camera at 10 m, animated in `mode`; with `wind`, a
/// 40 m disk of that force pulsing at π rad/s over it (a zero force still makes the disk).
inline ForestDesc modelTreeForest(AnimationMode mode, std::optional<glm::vec3> wind, const SpeciesPhysics& physics = {}) {
  ForestDesc d;
  SpeciesParams s = modelTree();
  s.physics = physics;
  d.species.push_back(SpeciesEntry{"t", "", s});
  d.trees.push_back(TreeInstance{0, 1, Transform{}});
  if (wind) {
    WindPrimitive w;
    w.radius = 40;
    w.force = *wind;
    w.pulsation = std::numbers::pi_v<float>;
    d.winds.push_back(w);
  }
  d.animationMode = mode;
  d.camera.distance = 10;
  return d;
}

}  // namespace seedwood::core::test
