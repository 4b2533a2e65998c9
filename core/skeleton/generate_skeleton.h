#pragma once
/// Species + seed → skeleton. Pure and deterministic: the same (species, seed) gives a
/// bit-identical skeleton on every run and build.
#include <cstdint>

#include <seedwood/skeleton/skeleton.h>
#include <seedwood/species/species_params.h>

namespace seedwood::core {

/// Generates the rest skeleton of one tree into `out` (cleared first, capacity reused).
/// Precondition: validateSpecies(species) is empty (limits are enforced there, not here).
void generateSkeleton(const SpeciesParams& species, uint32_t seed, Skeleton& out);

/// Convenience form returning a new skeleton.
[[nodiscard]] Skeleton generateSkeleton(const SpeciesParams& species, uint32_t seed);

/// The fixed botanical rule (docs/model.md §2.4, Murray 1926): the largest angle, in radians, between
/// a branch and its mother for a diameter ratio rho = d_child / d_mother in (0, 1].
[[nodiscard]] float maxBranchAngle(float rho);

}  // namespace seedwood::core
