#pragma once
/// What a forest file holds: species used, tree instances, wind primitives, camera. Plain values
/// the editor saves and undoes; everything else (skeletons, poses, meshes) is derived from it.
#include <cstdint>
#include <string>
#include <vector>

#include <seedwood/math/transform.h>
#include <seedwood/species/species_params.h>
#include <seedwood/view/camera.h>
#include <seedwood/wind/animation_mode.h>
#include <seedwood/wind/wind_primitive.h>

namespace seedwood::core {

/// A species as used by a forest: its id in the forest, the file it came from (relative to the
/// forest file, may be empty for an embedded species) and its parameters.
struct SpeciesEntry {
  std::string id;
  std::string path;
  SpeciesParams params;
  bool operator==(const SpeciesEntry&) const = default;
};

/// One tree: a species (index into ForestDesc::species), a 32-bit seed and a transform.
struct TreeInstance {
  uint32_t species = 0;
  uint32_t seed = 1;
  Transform transform;
  bool operator==(const TreeInstance&) const = default;
};

/// A whole forest document.
struct ForestDesc {
  std::string name = "forest";
  std::vector<SpeciesEntry> species;
  std::vector<TreeInstance> trees;
  std::vector<WindPrimitive> winds;
  GlobalWind globalWind;
  Camera camera;
  AnimationMode animationMode = AnimationMode::Default;
  bool operator==(const ForestDesc&) const = default;
};

}  // namespace seedwood::core
