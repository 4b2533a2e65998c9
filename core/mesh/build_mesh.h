#pragma once
/// Skeleton + world frames → renderable mesh: branches as generalized cylinders swept along their
/// centrelines, leaves as alpha-tested quads. Runs every frame for every visible tree (the paper
/// rebuilds geometry at each redraw), so it only appends into caller-owned, reused buffers.
#include <span>

#include "mesh/mesh.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/skeleton.h"

namespace seedwood::core {

/// How much geometry to emit. Levels of detail drive these values per tree.
struct MeshDetail {
  int radialSegments = 8;   ///< around each branch, 3..32 (thinner branches get fewer, never below 3)
  int lengthSegments = 4;   ///< along each branch, 1..16
  float leafDensity = 1;    ///< fraction of leaves kept, (0, 1]; kept leaves grow to keep the total area
  float minDiameterPx = 0;  ///< reserved for LOD: 0 keeps every branch
  bool operator==(const MeshDetail&) const = default;
};

/// Appends the tree's geometry to `out` (does not clear it: a forest appends many trees).
/// `frames` come from forwardKinematics with the same `scale`. Pure apart from writing `out`.
void buildMesh(const Skeleton& s, std::span<const BranchFrame> frames, float scale, const MeshDetail& detail,
               Mesh& out);

}  // namespace seedwood::core
