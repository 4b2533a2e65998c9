// Procedural animation after Di Giacomo et al. 2001 §4.1, as docs/model.md §4.1-4.3 reconstructs it:
// Γ = l z × f, Δθ = Γ·a_θ / m, Δφ = Γ·a_φ / m with rest-pose axes, so Δ = (l/m)(a × z)·f is linear in f
// and its time derivatives are those of f. Soft clamp (§4.3 [X]) and the fixed↔mobile α (§4.5).
#include "animation/procedural_response.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "animation/joint_axes.h"
#include "skeleton/centerline.h"

namespace seedwood::core {
namespace {

/// Δmax tanh(Δ/Δmax) applied to a signal and its derivatives (chain rule).
void softClampMotion(float limit, float& d, float& v, float& a) {
  const float th = std::tanh(d / limit);
  const float s = 1.0f - th * th;  // sech²
  const float a2 = s * a - (2.0f / limit) * th * s * v * v;
  d = limit * th;
  v = s * v;
  a = a2;
}

}  // namespace

void buildProceduralRest(const Skeleton& s, const BranchFrame& root, float scale, const AnimationParams& params,
                         ProceduralRest& out) {
  buildProceduralRest(s, root, scale, params, {}, out);
}

void buildProceduralRest(const Skeleton& s, const BranchFrame& root, float scale, const AnimationParams& params,
                         std::span<const float> branchLeafArea, ProceduralRest& out) {
  const size_t n = s.branches.size();
  Pose pose;
  restPose(s, pose);
  std::vector<BranchFrame> frames;
  forwardKinematics(s, pose, root, scale, frames);
  out.gainFirst.resize(n);
  out.gainSecond.resize(n);
  out.ground.resize(n);
  out.area.resize(n);
  out.root = glm::vec2(root.origin.x, root.origin.y);
  out.crownRadius = 0;
  for (size_t i = 0; i < n; ++i) {
    const Branch& b = s.branches[i];
    const float l = scale * b.length;
    const float d = scale * 0.5f * (b.baseDiameter + b.tipDiameter);
    const float m = params.massCoeff * l * d * d;
    const glm::mat3 ins = insertionRotation(s, static_cast<BranchIndex>(i), frames, root.rotation);
    const JointAxes ax = jointAxes(b, ins, restTheta(b));
    const glm::vec3 z = frames[i].rotation[2];
    // A branch too small for float (a tree scaled far below any loader range) has m = 0: it does not move,
    // rather than answer the wind with infinities.
    const float gain = l / m;
    const bool finite = m > 0.0f && std::isfinite(gain);
    out.gainFirst[i] = finite ? gain * glm::cross(ax.first, z) : glm::vec3(0.0f);
    out.gainSecond[i] = finite ? gain * glm::cross(ax.second, z) : glm::vec3(0.0f);
    const glm::vec3 mid = frames[i].origin + scale * (frames[i].rotation * centerlinePoint(b, 0.5f * b.length));
    const glm::vec3 tip = frames[i].origin + scale * (frames[i].rotation * centerlinePoint(b, b.length));
    out.ground[i] = glm::vec2(mid.x, mid.y);
    float leaves = 0;
    if (!branchLeafArea.empty()) {
      leaves = branchLeafArea[i];
    } else {
      for (uint32_t j = 0; j < b.leafCount; ++j) {
        const Leaf& leaf = s.leaves[b.firstLeaf + j];
        leaves += leafArea(leaf.size, leaf.width);
      }
    }
    out.area[i] = l * d + params.leafDrag * scale * scale * leaves;
    const glm::vec2 reach(tip.x - out.root.x, tip.y - out.root.y);
    out.crownRadius = std::max(out.crownRadius, std::sqrt(reach.x * reach.x + reach.y * reach.y));
  }
}

uint32_t evaluateProcedural(const Skeleton& s, const ProceduralRest& rest, const ProceduralInput& in,
                            std::span<JointMotion> out) {
  uint32_t evaluated = 0;
  const size_t levels = in.levelAlpha.size();
  const bool global = in.field != nullptr && in.field->global != nullptr && in.field->global->enabled;
  const bool windy = in.field != nullptr && (!in.active.empty() || global);
  const size_t n = std::min(s.branches.size(), out.size());
  for (size_t i = 0; i < n; ++i) {
    const size_t depth = s.branches[i].depth;
    const float alpha = depth < levels ? in.levelAlpha[depth] : 0.0f;
    JointMotion& m = out[i];
    if (alpha <= 0.0f || !windy) {
      m = JointMotion{};
      continue;
    }
    ++evaluated;
    const WindForce f = sampleWindField(*in.field, in.centers, in.active, rest.ground[i], rest.area[i], in.time);
    const float alphaRate = in.levelRate[depth];
    const glm::vec3* gains[2] = {&rest.gainFirst[i], &rest.gainSecond[i]};
    for (int k = 0; k < 2; ++k) {
      float d = glm::dot(*gains[k], f.force);
      float v = glm::dot(*gains[k], f.rate);
      float a = glm::dot(*gains[k], f.accel);
      if (in.softClamp > 0.0f) softClampMotion(in.softClamp, d, v, a);
      if (in.hardClamp > 0.0f && !(std::fabs(d) <= in.hardClamp)) {
        d = std::isnan(d) ? 0.0f : std::copysign(in.hardClamp, d);
        v = 0;
        a = 0;
      }
      m.dev[k] = alpha * d;
      m.rate[k] = alpha * v + alphaRate * d;
      m.accel[k] = alpha * a + 2.0f * alphaRate * v;
    }
  }
  return evaluated;
}

}  // namespace seedwood::core
