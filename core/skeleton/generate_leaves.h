#pragma once
/// The leaves of a generated skeleton, regenerated from its branches alone (internal).
#include <cstdint>
#include <vector>

#include <seedwood/skeleton/skeleton.h>
#include <seedwood/species/species_params.h>

#include "math/rng.h"

namespace seedwood::core {

/// Writes into `out` (cleared first, capacity reused) the Leaf array that generateSkeleton(species, seed) gives a
/// skeleton whose branches are `s.branches`, bit for bit, without generating the branches again: each leaf
/// depends only on the seed, the species and its branch. A memory-bounded Forest regenerates a dropped Leaf
/// array this way. Defined in generate_skeleton.cpp, next to the leaf rule it shares.
void generateLeaves(const SpeciesParams& species, uint32_t seed, const Skeleton& s, std::vector<Leaf>& out);
/// generateSkeleton without the Leaf array: the branches, each with its leaf count and first leaf as the array
/// numbers them, and Skeleton::leaves holding the array's first leaf only (the form of a dropped array, which
/// generateLeaves or BranchLeafGenerator complete). A memory-bounded Forest builds its trees so: most never
/// need the whole array.
void generateWithoutLeafArray(const SpeciesParams& species, uint32_t seed, Skeleton& out);
/// What a tree's build reads from its leaves, without the Leaf array: writes into `area` (resized) per branch the
/// sum of leafArea over its leaves, in leaf order, and returns the largest size + width of a leaf (maxLeafReach),
/// bit for bit what the array gives. Each leaf's length is drawn alone from its branch's stream.
[[nodiscard]] float leafAreas(const SpeciesParams& species, uint32_t seed, const Skeleton& s, std::vector<float>& area);
/// The leaves of one branch of a generated skeleton, each alone (its branch's random stream skipped to it): leaf j
/// is Skeleton::leaves[firstLeaf + j] of the Leaf array, bit for bit. What the meshers read when the array was
/// dropped (LeafSource, mesh/build_mesh.h). Holds references to `species` and the branch: use it while they live.
class BranchLeafGenerator {
 public:
  BranchLeafGenerator(const SpeciesParams& species, uint32_t seed, const Skeleton& s, BranchIndex branch);
  [[nodiscard]] Leaf operator()(uint32_t j) const;

 private:
  const SpeciesParams& species_;
  const Branch& branch_;
  BranchIndex index_;
  Rng stream_;  // at the branch's first leaf
};

}  // namespace seedwood::core
