#pragma once
/// Validation of a SpeciesParams against species/param_table.h, plus the explosion guard: an
/// upper bound of what the species can generate, so a seed cannot ask for millions of branches.
#include <string>
#include <vector>

#include "species/species_params.h"

namespace seedwood::core {

/// One thing wrong with a value: where (JSON pointer in the seed file layout, e.g.
/// "/levels/1/children") and what was expected ("must be in [0, 64], got 80").
struct Problem {
  std::string pointer;
  std::string message;
  bool operator==(const Problem&) const = default;
};

/// Most branches a species may generate per tree.
inline constexpr double kMaxBranches = 100000;
/// Most leaves a species may generate per tree.
inline constexpr double kMaxLeaves = 1000000;
/// Most mesh vertices a species may generate per tree at full detail.
inline constexpr double kMaxVertices = 8000000;

/// Upper bounds of what one tree of a species generates at full detail (doubles: they may be huge).
struct SpeciesCounts {
  double branches = 0;
  double leaves = 0;
  double vertices = 0;
  double triangles = 0;
  bool operator==(const SpeciesCounts&) const = default;
};

/// Upper bounds of branch, leaf, vertex and triangle counts of any tree of `s` (any seed):
/// children per mother ≤ ceil(children + childrenVariation + noiseAmplitude × children),
/// leaves per twig ≤ ceil(leavesPerBranch × (1 + noiseAmplitude)), 9 × 5 vertices and 64 triangles
/// per branch, 4 vertices and 2 triangles per leaf. Pure; `levels` is clamped to [0, kMaxLevels].
[[nodiscard]] SpeciesCounts estimateMaxCounts(const SpeciesParams& s);

/// Every problem of `s`, in table order: ranges and finiteness of each field of the used levels,
/// insertMin ≤ insertMax, levels in [0, kMaxLevels], name length, then (only when everything else
/// is valid) the explosion guard at "/levels". Empty means valid. Pure and deterministic.
[[nodiscard]] std::vector<Problem> validateSpecies(const SpeciesParams& s);

/// Shortest decimal text that reads back as the same float: plain digits for magnitudes in
/// [1e-4, 1e15) ("0.33", "80", "100000"), scientific otherwise ("1e+20"), "nan", "inf".
[[nodiscard]] std::string formatFloat(float v);
/// Same as formatFloat for a double ("0.01", "100000", "1e+300").
[[nodiscard]] std::string formatDouble(double v);
/// Number of Unicode code points of a UTF-8 string (continuation bytes are not counted).
[[nodiscard]] std::size_t utf8Length(const std::string& s);

}  // namespace seedwood::core
