#pragma once
/// The animated state of one tree for one frame: the two joint angles the paper animates, per
/// branch (docs/model.md §2.1). For a Paper joint they are (θ, φ); for a Leader joint (b, φ), rest b = 0.
#include <vector>

#include <seedwood/skeleton/skeleton.h>

namespace seedwood::core {

/// Two joint angles per branch, radians, indexed like Skeleton::branches.
struct Pose {
  std::vector<float> theta;  ///< θ (Paper joint) or b (Leader joint)
  std::vector<float> phi;    ///< φ
  bool operator==(const Pose&) const = default;
};

/// Writes the rest pose of `s` into `out` (resized, capacity reused): the tree as generated.
void restPose(const Skeleton& s, Pose& out);
/// Rest value of the first joint angle of a branch (θ0 for Paper joints, 0 for Leader joints).
[[nodiscard]] inline float restTheta(const Branch& b) { return b.joint == JointKind::Leader ? 0.0f : b.theta0; }

}  // namespace seedwood::core
