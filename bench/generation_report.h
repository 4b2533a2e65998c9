#pragma once
/// `seedwood bench --generate`: what regenerating one species from its seeds costs at full detail, the
/// paper's per-redraw work (§2.6) for one tree at a time.
#include <string>

#include <seedwood/species/species_params.h>

#include "bench/walk_report.h"

namespace seedwood::bench {

/// Seeds 1..256 of `species` (`path` names it in the report), each: skeleton, rest pose, forward kinematics,
/// then buildMesh at MeshDetail{} with every leaf, on the calling thread. Per tree: branches, leaves,
/// vertices, triangles and milliseconds (skeleton + FK, mesh); vertices per millisecond.
[[nodiscard]] Json generationReport(const core::SpeciesParams& species, const std::string& path);

}  // namespace seedwood::bench
