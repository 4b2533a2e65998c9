#pragma once
/// The single source of truth for the numbers of a wind primitive and of the global wind in a forest
/// file: JSON key, label, unit, hard range (what the loader accepts, core/io/forest_io.cpp), soft range
/// (what the editor's sliders span, widgets/wind_editor.cpp; typed input may go to the hard range), help
/// (tooltips and the generated reference in docs/seed-format.md). Defaults are the default member
/// initializers of WindPrimitive / GlobalWind. Like core/species/param_table.h for species.
#include <glm/vec3.hpp>

#include "io/forest_io.h"
#include "species/param_table.h"
#include "wind/wind_primitive.h"

namespace seedwood::core {

/// Calls v(field, info) for every number of a wind primitive (float or glm::vec3), in file order.
/// W is WindPrimitive or const WindPrimitive. info.group is "" (the keys sit in the wind object).
template <class W, class V>
void visitWindFields(W& w, V&& v) {
  v(w.radius, FieldInfo{"", "radius", "Radius", "m", kMinWindRadius, kMaxWindRadius, 0.5, 200, "Radius of the disk of influence.", FieldScale::Log});
  v(w.force, FieldInfo{"", "force", "Force", "", -kMaxWindForce, kMaxWindForce, -10, 10, "Force vector F (model units); whirlwind and blast use its x as the strength."});
  v(w.pulsation, FieldInfo{"", "pulsation", "Pulsation", "rad/s", 0, kMaxPulsation, 0, 20, "Angular frequency w of F sin(wt + phase)."});
  v(w.phase, FieldInfo{"", "phase", "Phase", "rad", -kMaxCoordinate, kMaxCoordinate, 0, 6.2832, "Phase of the sinusoid."});
  v(w.edgeSoftness, FieldInfo{"", "edgeSoftness", "Edge softness", "", 0, 1, 0, 1, "Fraction of the radius over which the force fades out (default mode)."});
  v(w.mean, FieldInfo{"", "mean", "Mean gust", "", -kMaxWindMean, kMaxWindMean, -1, 1, "Mean part a0 of the travelling gust (default mode)."});
  v(w.turbulence, FieldInfo{"", "turbulence", "Turbulence", "", 0, kMaxTurbulence, 0, 2, "Perlin turbulence, fraction of the force (default mode)."});
}

/// The trajectory's playback speed (a number of the trajectory object).
inline constexpr FieldInfo kTrajectorySpeedInfo{"trajectory", "speed", "Speed", "x", 0, kMaxTrajectorySpeed, 0, 10, "Playback rate of the path."};

/// Calls v(field, info) for every number of the global wind (float or glm::vec3), in file order.
template <class G, class V>
void visitGlobalWindFields(G& g, V&& v) {
  v(g.force, FieldInfo{"", "force", "Force", "", -kMaxWindForce, kMaxWindForce, -10, 10, "Mean force vector over the whole map (model units)."});
  v(g.gustAmplitude, FieldInfo{"", "gustAmplitude", "Gusts", "", 0, kMaxTurbulence, 0, 2, "Gust amplitude, fraction of the force."});
  v(g.gustPulsation, FieldInfo{"", "gustPulsation", "Gust pulsation", "rad/s", 0, kMaxPulsation, 0, 10, "Angular frequency of the gusts."});
  v(g.turbulence, FieldInfo{"", "turbulence", "Turbulence", "", 0, kMaxTurbulence, 0, 2, "Perlin turbulence, fraction of the force."});
}

}  // namespace seedwood::core
