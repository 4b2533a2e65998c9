#pragma once
/// The single source of truth for every species parameter: JSON key, label, unit, range,
/// help. Defaults are the default member initializers of SpeciesParams / LevelParams.
/// Adding a parameter is one line here (and one field in species_params.h).
#include <string_view>

#include "species/species_params.h"

namespace seedwood::core {

/// Static description of one parameter.
struct FieldInfo {
  std::string_view group;  ///< JSON object holding the field ("" for top level, "level" for per-level)
  std::string_view key;    ///< JSON key inside its group
  std::string_view label;  ///< UI label
  std::string_view unit;   ///< unit shown to the user ("" if none)
  double min = 0;          ///< inclusive lower bound
  double max = 0;          ///< inclusive upper bound
  std::string_view help;   ///< one-line help (tooltip and docs)
};

/// Calls v(field, info) for every per-level field in table order. P is LevelParams or const LevelParams.
template <class P, class V>
void visitLevelFields(P& l, V&& v) {
  v(l.children, FieldInfo{"level", "children", "Children", "", 0, 64, "Mean number of children per mother branch."});
  v(l.childrenVar, FieldInfo{"level", "childrenVariation", "Children ±", "", 0, 32, "Random variation of the children count."});
  v(l.insertMin, FieldInfo{"level", "insertMin", "Insert from", "fraction", 0, 1, "First insertion point along the mother."});
  v(l.insertMax, FieldInfo{"level", "insertMax", "Insert to", "fraction", 0, 1, "Last insertion point along the mother."});
  v(l.lengthRatio, FieldInfo{"level", "lengthRatio", "Length ratio", "", 0.01, 2, "Child length over mother length."});
  v(l.lengthFalloff, FieldInfo{"level", "lengthFalloff", "Length falloff", "", 0, 1, "Children shorten towards the mother's tip (1: conical)."});
  v(l.radiusRatio, FieldInfo{"level", "radiusRatio", "Radius ratio", "", 0.05, 1, "Child base diameter over the mother's diameter where it starts."});
  v(l.angle, FieldInfo{"level", "angle", "Angle", "deg", 0, 180, "Insertion angle from the mother's axis; capped by the diameter rule."});
  v(l.angleVar, FieldInfo{"level", "angleVariation", "Angle ±", "deg", 0, 90, "Random variation of the insertion angle."});
  v(l.rollStep, FieldInfo{"level", "rollStep", "Roll step", "deg", 0, 360, "Roll between successive siblings about the mother (137.5: golden angle)."});
  v(l.rollVar, FieldInfo{"level", "rollVariation", "Roll ±", "deg", 0, 180, "Random variation of the roll."});
  v(l.curvature, FieldInfo{"level", "curvature", "Curvature", "deg/m", -90, 90, "Gravitropism: > 0 bends up, < 0 droops (weeping)."});
  v(l.leader, FieldInfo{"level", "leader", "Leader", "", 0, 1, "The last child continues the mother's axis from her tip."});
}

/// Calls v(field, info) for every species-wide field in table order. P is SpeciesParams or const SpeciesParams.
template <class P, class V>
void visitSpeciesFields(P& s, V&& v) {
  v(s.name, FieldInfo{"", "name", "Name", "", 0, 64, "Display name of the species (at most 64 characters)."});
  v(s.trunkLength, FieldInfo{"trunk", "length", "Trunk length", "m", 0.1, 60, "Height of the trunk before any bend."});
  v(s.trunkDiameter, FieldInfo{"trunk", "diameter", "Trunk diameter", "m", 0.005, 4, "Diameter of the trunk at the ground."});
  v(s.taper, FieldInfo{"trunk", "taper", "Taper", "", 0.05, 1, "Tip diameter over base diameter of every branch."});
  v(s.trunkCurvature, FieldInfo{"trunk", "curvature", "Trunk bend", "deg/m", 0, 30, "Bend of the trunk, in a direction drawn per tree."});
  v(s.noiseAmplitude, FieldInfo{"noise", "amplitude", "Noise amplitude", "", 0, 1, "Relative Perlin perturbation of lengths, angles and counts."});
  v(s.noiseFrequency, FieldInfo{"noise", "frequency", "Noise frequency", "", 0, 10, "Frequency of that noise along the branching coordinate."});
  v(s.wobble, FieldInfo{"noise", "wobble", "Wobble", "fraction", 0, 0.3, "Render-only wobble of each branch's centreline, fraction of its length."});
  v(s.leavesPerBranch, FieldInfo{"leaves", "perBranch", "Leaves per twig", "", 0, 200, "Leaves on each terminal branch (0: leafless)."});
  v(s.leafSize, FieldInfo{"leaves", "size", "Leaf size", "m", 0.005, 2, "Length of one leaf."});
  v(s.leafAspect, FieldInfo{"leaves", "aspect", "Leaf aspect", "", 0.05, 2, "Leaf width over leaf length."});
  v(s.leafShape, FieldInfo{"leaves", "shape", "Leaf shape", "", 0, 1, "0: needle, 0.5: elliptic, 1: round."});
  v(s.leafDroop, FieldInfo{"leaves", "droop", "Leaf droop", "deg", -90, 90, "How far leaves hang below their twig."});
  v(s.leafColor, FieldInfo{"leaves", "color", "Leaf colour", "rgb", 0, 1, "Base leaf colour (linear RGB)."});
  v(s.leafColorVar, FieldInfo{"leaves", "colorVariation", "Colour ±", "", 0, 1, "Per-leaf variation of the leaf colour."});
  v(s.barkColor, FieldInfo{"bark", "color", "Bark colour", "rgb", 0, 1, "Bark colour (linear RGB)."});
}

}  // namespace seedwood::core
