#pragma once
/// What a game designer sets for a tree species (a "seed"): plain values, no caches, no state.
/// Every field is described once, in species/param_table.h, which drives JSON, validation,
/// the editor's sliders and docs/seed-format.md.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <seedwood/math/color.h>

namespace seedwood::core {

/// Most recursion levels below the trunk a species may have (trunk = depth 0).
inline constexpr int kMaxLevels = 4;

/// How the branches of one depth (≥ 1) are made from their mother branch.
struct LevelParams {
  float children = 4;          ///< mean number of children per mother branch
  float childrenVar = 1;       ///< ± variation of the count (uniform, rounded)
  float insertMin = 0.45f;     ///< first insertion point, fraction of the mother's length
  float insertMax = 0.95f;     ///< last insertion point, fraction of the mother's length
  float lengthRatio = 0.5f;    ///< child length / mother length
  float lengthFalloff = 0;     ///< 0: same length everywhere; 1: children shrink to 0 towards the mother's tip (cones)
  float radiusRatio = 0.5f;    ///< child base diameter / mother diameter at the insertion point (≤ 1, the fixed rule)
  float angle = 45;            ///< insertion angle from the mother's axis, degrees (clamped by the fixed rule)
  float angleVar = 10;         ///< ± variation of the insertion angle, degrees
  float rollStep = 137.5f;     ///< roll increment about the mother between siblings, degrees (phyllotaxis)
  float rollVar = 15;          ///< ± variation of the roll, degrees
  float curvature = 0;         ///< gravitropism, degrees per metre: > 0 bends up, < 0 bends down (weeping)
  bool leader = false;         ///< the last child continues the mother's axis from her tip (a leader)
  bool operator==(const LevelParams&) const = default;
};

/// How trees of a species answer wind and grabs (docs/animation.md, "Per-species response"): scales of the
/// model's constants and the species' own times. Changes no tree's shape. The defaults are the model's
/// (docs/model.md §9), so a species without them animates exactly as before; files hold them only when one
/// differs (param_table.h, group "physics").
struct SpeciesPhysics {
  float stiffnessScale = 1;    ///< × c_k (k = c_k d̄²/l): stiffer joints, faster and smaller swings
  float massScale = 1;         ///< × c_m (m = c_m l d̄²): heavier branches answer the wind less
  float dampingTime = 0.08f;   ///< β in ν = β k, s
  float grabStrength = 6;      ///< cap of a grab's force, in units of the branch's k_g · l
  float settleTime = 3;        ///< after a release, physics continues at most this long, s
  float blendTime = 1.5f;      ///< then the physical→procedural blend back lasts this long, s
  bool operator==(const SpeciesPhysics&) const = default;
};

/// A tree species: trunk, levels, noise, leaves and bark. Defaults make a broad tree.
struct SpeciesParams {
  std::string name = "tree";   ///< display name

  float trunkLength = 6;       ///< m
  float trunkDiameter = 0.35f; ///< m, at the base
  float taper = 0.6f;          ///< tip diameter / base diameter of every branch
  float trunkCurvature = 0;    ///< degrees per metre: bend of the trunk, in a direction drawn per tree
  int levels = 3;              ///< recursion depth below the trunk, 0..kMaxLevels (the JSON array length)
  std::array<LevelParams, kMaxLevels> level{};  ///< level[0] makes depth-1 branches, etc.

  float noiseAmplitude = 0.15f; ///< relative Perlin perturbation of lengths, angles and counts
  float noiseFrequency = 1.0f;  ///< frequency of that noise along the branch coordinate
  float wobble = 0.03f;         ///< render-only centreline wobble, fraction of the branch length

  float leavesPerBranch = 12;  ///< leaves on each terminal branch (0: leafless)
  float leafSize = 0.08f;      ///< m, leaf length
  float leafAspect = 0.5f;     ///< width / length
  float leafShape = 0.5f;      ///< 0: needle, 0.5: elliptic, 1: round
  float leafDroop = 20;        ///< degrees the leaves hang below their branch
  Color leafColor{0.22f, 0.42f, 0.12f};
  float leafColorVar = 0.15f;  ///< ± variation of the leaf colour, per leaf
  Color barkColor{0.36f, 0.27f, 0.2f};

  /// Seeds the designer kept (the editor's variation gallery stars them); a game or a scatter may draw its
  /// trees' seeds from them. Changes no tree. At most kMaxCuratedSeeds, no duplicates (param_table.h).
  std::vector<uint32_t> curatedSeeds;

  SpeciesPhysics physics;      ///< physical response (no effect on the shape)

  bool operator==(const SpeciesParams&) const = default;
};

}  // namespace seedwood::core
