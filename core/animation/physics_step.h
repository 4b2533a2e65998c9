#pragma once
/// One fixed step of the paper's simplified rotational dynamics on the physical branches of one tree
/// (docs/model.md §5.2-5.10), with the paper's f̈ wind forcing (faithful) or the computed-torque feed-forward
/// of §6.6 (default), the user's pull (§5.4) and three integrators (§5.8-5.9).
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "animation/animation_params.h"
#include "animation/joint_axes.h"
#include "animation/procedural_response.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/skeleton.h"
#include "wind/wind_field.h"

namespace seedwood::core {

/// Dense joint state of one branch during a step: absolute angles (θ or b, φ) and rates.
struct JointState {
  float angle[2] = {0, 0};
  float rate[2] = {0, 0};
};

/// The user's pull on one branch (docs/model.md §5.4): a spring to a cursor, or a constant force.
struct Pull {
  BranchIndex branch = kNoBranch;  ///< kNoBranch: no pull on this tree
  float along = 0;                 ///< arc length of the grab point along the branch (skeleton units), m
  bool constantForce = false;      ///< true: `force` is applied as is; false: spring to `target`
  glm::vec3 target{0.0f};          ///< cursor, world, m
  glm::vec3 force{0.0f};           ///< world, model units (constant-force pulls)
  bool operator==(const Pull&) const = default;
};

/// Mass, stiffness and damping derived on the fly from a branch's geometry (docs/model.md §5.2).
struct BranchPhysics {
  float mass = 1, stiffness = 0, damping = 0, length = 1;
};
/// Floors of the length and mean diameter the physics derives m, k and ν from, m. A tree built in code far
/// below the files' scale range (kMinTreeScale) would otherwise get masses that underflow to zero and
/// accelerations that are not finite; no branch of a tree within that range comes near them.
inline constexpr float kMinPhysicalLength = 1e-5f;
inline constexpr float kMinPhysicalDiameter = 1e-6f;
/// m = c_m l d̄², k = c_k d̄²/l, ν = β k, with the tree's scale applied to l and d̄ (each floored as above).
/// Pure.
[[nodiscard]] BranchPhysics branchPhysics(const Branch& b, float scale, const AnimationParams& p);

/// The grab spring's stiffness k_g = 2 k / l² of a branch (docs/model.md §9), N/m. Pure.
[[nodiscard]] inline float grabSpringStiffness(const BranchPhysics& bp, const AnimationParams& p) {
  (void)p;
  return 2.0f * bp.stiffness / (bp.length * bp.length);
}
/// The cap of a pull's force on a branch, grabForceLimit · k_g · l = 2 grabForceLimit k / l (spring and
/// constant-force pulls alike; a non-finite force counts as none), N. Pure.
[[nodiscard]] inline float pullForceLimit(const BranchPhysics& bp, const AnimationParams& p) {
  return p.grabForceLimit * grabSpringStiffness(bp, p) * bp.length;
}

/// Reused buffers of stepPhysics (no allocation once sized).
struct PhysicsScratch {
  std::vector<BranchFrame> frames;
  std::vector<JointAxes> axes;
  std::vector<BranchPhysics> constants;  ///< m, k, ν of this step's branches, derived once per step
  std::vector<glm::vec3> jointTorque, targetJointTorque, targetAccel, angularAccel;
};

/// Everything one step reads.
struct PhysicsInput {
  const Skeleton* skeleton = nullptr;
  const ProceduralRest* rest = nullptr;
  const InsertionCache* insertions = nullptr;  ///< cacheInsertions of `skeleton`: no centreline per step
  BranchFrame root;
  float scale = 1;
  const AnimationParams* params = nullptr;
  AnimationMode mode = AnimationMode::Default;
  const WindField* field = nullptr;      ///< faithful forcing: the paper's f̈ at the branch
  std::span<const glm::vec2> centers;    ///< windCenters at `time`
  std::span<const uint32_t> active;      ///< primitives reaching the tree
  double time = 0;                       ///< start of the step, s
  float dt = 1.0f / 120.0f;
  std::span<const uint8_t> physical;     ///< per branch: 1 = integrated here (ancestor-closed)
  std::span<const JointMotion> procedural;  ///< q̃ and derivatives at `time` (non-physical neighbours, §6.6)
  Pull pull;
};

/// Advances state[i] of every physical branch by one step; other entries are ignored. Each joint then stays
/// within params->jointLimit of q̃ (default mode) or params->faithfulLimit of the rest angle (faithful mode). Preconditions:
/// the physical set is ancestor-closed; all spans have the branch count. No allocation once warm.
void stepPhysics(const PhysicsInput& in, std::span<JointState> state, PhysicsScratch& scratch);

/// World position of the grab point of `pull` with the frames of the last step (for display). Pure.
[[nodiscard]] glm::vec3 pullPoint(const Skeleton& s, std::span<const BranchFrame> frames, float scale,
                                  const Pull& pull);

}  // namespace seedwood::core
