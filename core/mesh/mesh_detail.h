#pragma once
/// How much geometry a uniform (non-LOD) meshing emits per branch: a plain value of the public API.

namespace seedwood::core {

/// How much geometry to emit. Levels of detail drive these values per tree.
struct MeshDetail {
  int radialSegments = 8;   ///< around each branch, 3..32 (thinner branches get fewer, never below 3)
  int lengthSegments = 4;   ///< along each branch, 1..16
  float leafDensity = 1;    ///< fraction of leaves kept, (0, 1]; kept leaves grow to keep the total area
  float minDiameterPx = 0;  ///< reserved for LOD: 0 keeps every branch
  bool operator==(const MeshDetail&) const = default;
};

}  // namespace seedwood::core
