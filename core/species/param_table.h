#pragma once
/// The single source of truth for every species parameter: JSON key, label, unit, hard range (what a
/// file may hold: validation), soft range (the useful span the editor's sliders and randomize cover),
/// help and scale. Defaults are the default member initializers of SpeciesParams / LevelParams.
/// Adding a parameter is one line here (and one field in species_params.h).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "species/species_params.h"

namespace seedwood::core {

/// How a number is shown and stepped in the editor (the file always holds a plain number).
enum class FieldScale : uint8_t {
  Linear,   ///< a linear slider
  Log,      ///< a logarithmic slider (spans from centimetres to metres); needs uiMin > 0
  Integer,  ///< a count: the slider steps whole numbers (a typed value may still have decimals)
};

/// Static description of one parameter.
struct FieldInfo {
  std::string_view group;  ///< JSON object holding the field ("" for top level, "level" for per-level)
  std::string_view key;    ///< JSON key inside its group
  std::string_view label;  ///< UI label
  std::string_view unit;   ///< unit shown to the user ("" if none)
  double min = 0;          ///< hard range, inclusive: what validation accepts (typed input may go here)
  double max = 0;
  double uiMin = 0;        ///< soft range, inclusive, within [min, max]: what the slider and randomize span
  double uiMax = 0;
  std::string_view help;   ///< one-line help (tooltip and docs)
  FieldScale scale = FieldScale::Linear;
};

/// Calls v(field, info) for every per-level field in table order. P is LevelParams or const LevelParams.
template <class P, class V>
void visitLevelFields(P& l, V&& v) {
  v(l.children, FieldInfo{"level", "children", "Children", "", 0, 64, 0, 24, "Mean number of children per mother branch.", FieldScale::Integer});
  v(l.childrenVar, FieldInfo{"level", "childrenVariation", "Children ±", "", 0, 32, 0, 8, "Random variation of the children count.", FieldScale::Integer});
  v(l.insertMin, FieldInfo{"level", "insertMin", "Insert from", "fraction", 0, 1, 0, 1, "First insertion point along the mother."});
  v(l.insertMax, FieldInfo{"level", "insertMax", "Insert to", "fraction", 0, 1, 0, 1, "Last insertion point along the mother."});
  v(l.lengthRatio, FieldInfo{"level", "lengthRatio", "Length ratio", "", 0.01, 2, 0.1, 2, "Child length over mother length."});
  v(l.lengthFalloff, FieldInfo{"level", "lengthFalloff", "Length falloff", "", 0, 1, 0, 1, "Children shorten towards the mother's tip (1: conical)."});
  v(l.radiusRatio, FieldInfo{"level", "radiusRatio", "Radius ratio", "", 0.05, 1, 0.1, 0.9, "Child base diameter over the mother's diameter where it starts."});
  v(l.angle, FieldInfo{"level", "angle", "Angle", "deg", 0, 180, 0, 100, "Insertion angle from the mother's axis; capped by the diameter rule."});
  v(l.angleVar, FieldInfo{"level", "angleVariation", "Angle ±", "deg", 0, 90, 0, 30, "Random variation of the insertion angle."});
  v(l.rollStep, FieldInfo{"level", "rollStep", "Roll step", "deg", 0, 360, 0, 360, "Roll between successive siblings about the mother (137.5: golden angle)."});
  v(l.rollVar, FieldInfo{"level", "rollVariation", "Roll ±", "deg", 0, 180, 0, 45, "Random variation of the roll."});
  v(l.curvature, FieldInfo{"level", "curvature", "Curvature", "deg/m", -90, 90, -60, 30, "Gravitropism: > 0 bends up, < 0 droops (weeping)."});
  v(l.leader, FieldInfo{"level", "leader", "Leader", "", 0, 1, 0, 1, "The last child continues the mother's axis from her tip."});
}

/// Calls v(field, info) for every species-wide field in table order. P is SpeciesParams or const SpeciesParams.
template <class P, class V>
void visitSpeciesFields(P& s, V&& v) {
  v(s.name, FieldInfo{"", "name", "Name", "", 0, 64, 0, 64, "Display name of the species (at most 64 characters)."});
  v(s.trunkLength, FieldInfo{"trunk", "length", "Trunk length", "m", 0.1, 60, 0.5, 30, "Height of the trunk before any bend.", FieldScale::Log});
  v(s.trunkDiameter, FieldInfo{"trunk", "diameter", "Trunk diameter", "m", 0.005, 4, 0.02, 1.5, "Diameter of the trunk at the ground.", FieldScale::Log});
  v(s.taper, FieldInfo{"trunk", "taper", "Taper", "", 0.05, 1, 0.05, 1, "Tip diameter over base diameter of every branch."});
  v(s.trunkCurvature, FieldInfo{"trunk", "curvature", "Trunk bend", "deg/m", 0, 30, 0, 10, "Bend of the trunk, in a direction drawn per tree."});
  v(s.noiseAmplitude, FieldInfo{"noise", "amplitude", "Noise amplitude", "", 0, 1, 0, 0.5, "Relative Perlin perturbation of lengths, angles and counts."});
  v(s.noiseFrequency, FieldInfo{"noise", "frequency", "Noise frequency", "", 0, 10, 0, 4, "Frequency of that noise along the branching coordinate."});
  v(s.wobble, FieldInfo{"noise", "wobble", "Wobble", "fraction", 0, 0.3, 0, 0.15, "Render-only wobble of each branch's centreline, fraction of its length."});
  v(s.leavesPerBranch, FieldInfo{"leaves", "perBranch", "Leaves per twig", "", 0, 200, 0, 60, "Leaves on each terminal branch (0: leafless).", FieldScale::Integer});
  v(s.leafSize, FieldInfo{"leaves", "size", "Leaf size", "m", 0.005, 2, 0.01, 0.5, "Length of one leaf.", FieldScale::Log});
  v(s.leafAspect, FieldInfo{"leaves", "aspect", "Leaf aspect", "", 0.05, 2, 0.1, 1.5, "Leaf width over leaf length."});
  v(s.leafShape, FieldInfo{"leaves", "shape", "Leaf shape", "", 0, 1, 0, 1, "0: needle, 0.5: elliptic, 1: round."});
  v(s.leafDroop, FieldInfo{"leaves", "droop", "Leaf droop", "deg", -90, 90, -30, 80, "How far leaves hang below their twig."});
  v(s.leafColor, FieldInfo{"leaves", "color", "Leaf colour", "rgb", 0, 1, 0.05, 0.6, "Base leaf colour (linear RGB)."});
  v(s.leafColorVar, FieldInfo{"leaves", "colorVariation", "Colour ±", "", 0, 1, 0, 0.5, "Per-leaf variation of the leaf colour."});
  v(s.barkColor, FieldInfo{"bark", "color", "Bark colour", "rgb", 0, 1, 0.05, 0.5, "Bark colour (linear RGB)."});
  // The physical response (group kPhysicsGroup): last, and written only when one of them is not its default.
  v(s.physics.stiffnessScale, FieldInfo{"physics", "stiffnessScale", "Stiffness scale", "", 0.05, 20, 0.25, 4, "Scale of the joints' stiffness k: stiffer branches swing faster and less.", FieldScale::Log});
  v(s.physics.massScale, FieldInfo{"physics", "massScale", "Mass scale", "", 0.05, 20, 0.25, 4, "Scale of the branches' mass m: heavier branches answer wind and grabs less.", FieldScale::Log});
  v(s.physics.dampingTime, FieldInfo{"physics", "dampingTime", "Damping", "s", 0, 1, 0.01, 0.4, "Joint damping time: how fast a swing dies out (nu = damping x k).", FieldScale::Log});
  v(s.physics.grabStrength, FieldInfo{"physics", "grabStrength", "Grab strength", "", 0.1, 20, 0.5, 12, "Cap of a grab's pull, in units of the grabbed branch's own spring force.", FieldScale::Log});
  v(s.physics.settleTime, FieldInfo{"physics", "settleTime", "Settle time", "s", 0, 30, 0.2, 8, "After a release, physics goes on until the motion settles, at most this long."});
  v(s.physics.blendTime, FieldInfo{"physics", "blendTime", "Blend back", "s", 0.05, 10, 0.1, 5, "Then the branches blend back to the procedural wind motion in this time."});
}

/// JSON group of the physical response fields (SpeciesParams::physics).
inline constexpr std::string_view kPhysicsGroup = "physics";

/// Most seeds a species' curated seed list may hold.
inline constexpr std::size_t kMaxCuratedSeeds = 16;
/// The curated seed list (SpeciesParams::curatedSeeds): a top-level JSON array of whole numbers, each in
/// [min, max], at most kMaxCuratedSeeds of them, no duplicates. Not a slider, so it is not visited with the
/// scalar fields above; written only when non-empty (older files without it load with an empty list).
inline constexpr FieldInfo kCuratedSeedsInfo{
    "", "curatedSeeds", "Curated seeds", "", 0, 4294967295.0, 0, 4294967295.0,
    "Seeds kept from the variation gallery (at most 16, no duplicates); a game may draw its seeds from them.",
    FieldScale::Integer};

}  // namespace seedwood::core
