#pragma once
/// Forward kinematics: skeleton + pose + instance transform → world frame of every branch.
#include <span>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include <seedwood/skeleton/pose.h>
#include <seedwood/skeleton/skeleton.h>

namespace seedwood::core {

struct Transform;

/// World placement of one branch: base point and rotation (world ← branch; column 2 = branch axis z_i).
struct BranchFrame {
  glm::vec3 origin{0.0f};
  glm::mat3 rotation{1.0f};
};

/// The rotation of the mother's frame at a child's insertion point, times the child's joint
/// rotation, for given joint angles: R_child = R_mother · B_mother(h) · J(θ, φ). Pure.
[[nodiscard]] glm::mat3 jointRotation(const Branch& child, float theta, float phi);

/// Computes every branch's world frame, parents first, into `out` (resized, capacity reused).
/// `root` is the tree's instance frame (rotation and origin); scale applies to positions only.
void forwardKinematics(const Skeleton& s, const Pose& pose, const BranchFrame& root, float scale,
                       std::vector<BranchFrame>& out);

/// Where each branch sits on its mother, which does not depend on the pose: the mother's centreline point
/// and rotation at the branch's offset (identity for the trunk). Cache it per skeleton to skip the
/// centreline noise in every frame's forward kinematics. It also holds each branch's rotation relative to its
/// mother at its rest angles: with animation LOD most branches of most trees are at rest (fixed), and their
/// frames then cost a comparison and one product instead of two sines and cosines and three products.
struct InsertionCache {
  std::vector<glm::vec3> point;
  std::vector<glm::mat3> rotation;
  std::vector<glm::vec2> restAngles;  ///< (restTheta, phi0)
  std::vector<glm::mat3> restLocal;   ///< rotation · jointRotation(b, restTheta, phi0) (the trunk: the joint alone)
};

/// Fills `out` (resized, capacity reused) for skeleton `s`. Pure apart from writing `out`.
void cacheInsertions(const Skeleton& s, InsertionCache& out);

/// forwardKinematics with the insertions taken from `cache` (made by cacheInsertions for `s`): the same
/// operations in the same order, so the frames are bit-identical to the uncached form.
void forwardKinematics(const Skeleton& s, const Pose& pose, const BranchFrame& root, float scale,
                       const InsertionCache& cache, std::vector<BranchFrame>& out);

/// The instance frame of a tree transform (yaw about z, position). Pure.
[[nodiscard]] BranchFrame instanceFrame(const Transform& t);

}  // namespace seedwood::core
