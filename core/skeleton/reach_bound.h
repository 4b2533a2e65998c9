#pragma once
/// An upper bound of a tree's reach from its species alone, before any skeleton is generated: a Forest bounded
/// by the view (forest/forest.h) uses it to leave trees that cannot be seen unbuilt.
#include "species/species_params.h"

namespace seedwood::core {

/// At scale 1, an upper bound of |origin_i − root| + reach_i over the branches i of every skeleton
/// generateSkeleton(species, seed) makes, any seed, in any pose (joints turn branches, never stretch them):
/// origin_i its frame's origin, reach_i what treeBounds adds around it (length, 1.5 × wobble, base diameter,
/// the largest leaf's size + width). From the generator's rules with every noise term at ±1 and every
/// insertion at its farthest. Pure.
[[nodiscard]] float skeletonReachBound(const SpeciesParams& species);

/// The radius about the root of a sphere that holds treeBounds of every such skeleton posed and scaled by
/// `scale`: treeBounds' centre is within √3/2 of the bound of the root, so 1 + √3 times the bound (and a
/// little for rounding) holds it. Pure.
[[nodiscard]] float treeBoundsRadiusBound(const SpeciesParams& species, float scale);

}  // namespace seedwood::core
