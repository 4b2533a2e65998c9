#pragma once
/// The rest shape of one tree, generated from (species, seed): branches stored flat, parents
/// before children and the children of a branch adjacent (breadth-first), leaves as attachments
/// of terminal branches. Geometry follows Di Giacomo et al. 2001 Fig. 1 as docs/model.md §2.1 reconstructs it.
#include <cstdint>
#include <vector>

namespace seedwood::core {

/// Index of a branch inside its skeleton.
using BranchIndex = uint32_t;
inline constexpr BranchIndex kNoBranch = 0xFFFFFFFFu;

/// How a branch is jointed to its mother (docs/model.md §2.1).
enum class JointKind : uint8_t {
  Paper,   ///< R = R_mother · B(h) · Rz(θ) · Ry(φ): θ rolls about the mother's axis, φ lifts away from it
  Leader,  ///< R = R_mother · B(h) · Rz(θ0) · Rx(b) · Ry(φ): a universal joint for branches near the mother's axis
};

/// One branch: a rigid, possibly curved generalized cylinder. Lengths in metres, angles in radians.
struct Branch {
  uint64_t id = 0;            ///< stable id: the path of child indices from the root, 8 bits per level (trunk = 1)
  BranchIndex parent = kNoBranch;
  BranchIndex firstChild = 0; ///< children are [firstChild, firstChild + childCount)
  uint32_t childCount = 0;
  uint32_t firstLeaf = 0;     ///< leaves are [firstLeaf, firstLeaf + leafCount) in Skeleton::leaves
  uint32_t leafCount = 0;
  uint8_t depth = 0;          ///< trunk = 0
  JointKind joint = JointKind::Paper;
  float offset = 0;           ///< h: arc length along the mother where this branch starts
  float theta0 = 0;           ///< rest roll about the mother's axis
  float phi0 = 0;             ///< rest insertion angle away from the mother's axis
  float length = 1;
  float baseDiameter = 0.1f;
  float tipDiameter = 0.05f;
  float curvature = 0;        ///< rad/m: the centreline is an arc bending towards local direction bendAzimuth
  float bendAzimuth = 0;      ///< rad about the local z axis (0 = local x)
  float wobble = 0;           ///< m: amplitude of the centreline noise
  float noisePhase = 0;       ///< per-branch offset into the noise
};

/// One leaf, attached to a terminal branch.
struct Leaf {
  BranchIndex branch = 0;
  float along = 1;            ///< arc length along the branch, m
  float azimuth = 0;          ///< rad about the branch axis
  float pitch = 0.6f;         ///< rad away from the branch axis
  float size = 0.1f;          ///< m, length
  float width = 0.05f;        ///< m
  uint32_t color = 0;         ///< RGBA8, alpha = leaf shape
};

/// The frontal area of a leaf `size` long and `width` wide, an ellipse, m²: what the wind pushes (docs/model.md §2.2).
[[nodiscard]] inline float leafArea(float size, float width) { return 0.785398f * size * width; }

/// The generated rest shape of a tree, in the tree's local frame (z up, trunk base at the origin).
struct Skeleton {
  std::vector<Branch> branches;
  std::vector<Leaf> leaves;
  uint32_t barkColor = 0;     ///< RGBA8
  uint8_t levels = 0;         ///< recursion depth of the species (the deepest depth present may be less)
  float leafDroop = 0;        ///< rad: how far leaves hang towards the ground (applied in world space by the mesher)

  void clear() { branches.clear(); leaves.clear(); }
};

/// Hash of every generated value (FNV-1a over the bits), for golden tests and caches.
[[nodiscard]] uint64_t hashSkeleton(const Skeleton& s);

}  // namespace seedwood::core
