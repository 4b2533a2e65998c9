#pragma once
/// The model constants one tree animates with: the forest's (ForestSettings::params) with its species'
/// physical response applied (SpeciesParams::physics; docs/animation.md, "Per-species response").
#include <seedwood/animation/animation_params.h>
#include <seedwood/species/species_params.h>

namespace seedwood::core {

/// `base` with c_k and c_m scaled by the species' stiffness and mass scales, and β, the grab force limit,
/// the settle time and the blend time replaced by the species' own. A default SpeciesPhysics with a default
/// `base` gives exactly AnimationParams{} (docs/model.md §9). Pure.
[[nodiscard]] AnimationParams speciesAnimationParams(const AnimationParams& base, const SpeciesPhysics& physics);

}  // namespace seedwood::core
