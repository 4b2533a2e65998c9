#pragma once
/// The paper's procedural response to wind, equations (1)-(2) (docs/model.md §4): closed form in time,
/// axes and reference points from the rest pose, analytic first and second time derivatives.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "animation/animation_params.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/skeleton.h"
#include "wind/wind_field.h"

namespace seedwood::core {

/// Per-tree constants of eq. (1)-(2), computed once from the rest pose in world space.
struct ProceduralRest {
  std::vector<glm::vec3> gainFirst;   ///< (l/m)(a_1 × z): Δθ (or Δb) = gainFirst · f
  std::vector<glm::vec3> gainSecond;  ///< (l/m)(a_2 × z): Δφ = gainSecond · f
  std::vector<glm::vec2> ground;      ///< π(P_i): ground projection of the rest midpoint, m
  std::vector<float> area;            ///< frontal area l d̄ (+ leaf area on terminal branches), m²
  glm::vec2 root{0.0f};               ///< ground position of the trunk base, m
  float crownRadius = 0;              ///< ground radius of the rest crown around `root`, m
};

/// Builds the rest constants of a tree placed by `root` with uniform `scale`. Allocates (per skeleton change).
void buildProceduralRest(const Skeleton& s, const BranchFrame& root, float scale, const AnimationParams& params,
                         ProceduralRest& out);
/// The same with each branch's leaf area given (`branchLeafArea`, one per branch: the sum of leafArea over its
/// leaves, as the other form adds them up from Skeleton::leaves): for a skeleton whose Leaf array was not made.
void buildProceduralRest(const Skeleton& s, const BranchFrame& root, float scale, const AnimationParams& params,
                         std::span<const float> branchLeafArea, ProceduralRest& out);

/// One joint's motion: deviation from rest (rad) of both angles and their first two time derivatives.
struct JointMotion {
  float dev[2] = {0, 0};
  float rate[2] = {0, 0};
  float accel[2] = {0, 0};
};

/// Inputs of one evaluation of eq. (1)-(2) for a tree at time t.
struct ProceduralInput {
  const WindField* field = nullptr;
  std::span<const glm::vec2> centers;  ///< windCenters at t
  std::span<const uint32_t> active;    ///< primitives reaching this tree
  double time = 0;
  std::span<const float> levelAlpha;   ///< α per depth (§4.5); depth ≥ size counts as 0
  std::span<const float> levelRate;    ///< dα/dt per depth, same size
  float softClamp = 0;                 ///< Δmax of the tanh clamp; 0 disables it (faithful mode)
  /// Faithful mode: the paper's linear response, held within ±hardClamp (AnimationParams::faithfulLimit) where a force far
  /// beyond any storm would swing it further; 0 disables it. Rates and accelerations are 0 while held.
  float hardClamp = 0;
};

/// Writes the applied procedural motion θ0 + α(θ_w − θ0) (as deviations) of the first out.size() branches
/// into `out` (at most the branch count; all of them for the whole tree): zero where α = 0, without
/// evaluating the wind there. Returns the number of joints evaluated. Pure apart from `out`; no allocation.
uint32_t evaluateProcedural(const Skeleton& s, const ProceduralRest& rest, const ProceduralInput& in,
                            std::span<JointMotion> out);

}  // namespace seedwood::core
