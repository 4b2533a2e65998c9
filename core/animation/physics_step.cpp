// Physically based animation after Di Giacomo et al. 2001 §4.2, as docs/model.md §5 reconstructs it:
// linear damped angular springs Γ^J = −k Δq·a − ν q̇·a (§5.3), net torque with the children's reactions
// Γ_i = Γ^W + Γ^U + Γ^J_i − Σ_c Γ^J_c (§5.6), ω̇ = Γ/m (I = m·Id, §5.5), projection of ω̇_i − ω̇_p on
// the joint axes (§5.7), then explicit / symplectic / per-joint implicit Euler (§5.8-5.9). Step order §5.10.
// Wind: the paper's l z × f̈ (faithful) or the computed-torque feed-forward on q̃ (default, §6.6).
#include "animation/physics_step.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "skeleton/centerline.h"

namespace seedwood::core {

BranchPhysics branchPhysics(const Branch& b, float scale, const AnimationParams& p) {
  const float l = std::max(scale * b.length, kMinPhysicalLength);
  const float d = std::max(scale * 0.5f * (b.baseDiameter + b.tipDiameter), kMinPhysicalDiameter);
  BranchPhysics out;
  out.length = l;
  out.mass = p.massCoeff * l * d * d;
  out.stiffness = p.stiffnessCoeff * d * d / l;
  out.damping = p.dampingTime * out.stiffness;
  return out;
}

namespace {

/// jointRotation and jointAxes of one branch with one sine and cosine per angle: for a Paper joint
/// Rz(θ)Ry(φ) written out (the same products as the matrix form, whose other terms are zeros).
void jointFrame(const Branch& b, const glm::mat3& insertion, float first, float second, glm::mat3& rotation,
                JointAxes& axes) {
  if (b.joint == JointKind::Leader) {
    rotation = insertion * jointRotation(b, first, second);
    axes = jointAxes(b, insertion, first);
    return;
  }
  const float c = std::cos(first), s = std::sin(first);
  const float cp = std::cos(second), sp = std::sin(second);
  const glm::mat3 joint(c * cp, s * cp, -sp, -s, c, 0.0f, c * sp, s * sp, cp);
  rotation = insertion * joint;
  axes = JointAxes{insertion[2], insertion * glm::vec3(-s, c, 0.0f)};
}

}  // namespace

glm::vec3 pullPoint(const Skeleton& s, std::span<const BranchFrame> frames, float scale, const Pull& pull) {
  const BranchFrame& f = frames[pull.branch];
  return f.origin + scale * (f.rotation * centerlinePoint(s.branches[pull.branch], pull.along));
}

namespace {

/// §5.10, first two loops: frames, axes and joint torques of the physical branches and of their direct children.
void jointTorques(const PhysicsInput& in, std::span<const JointState> state, PhysicsScratch& sc) {
  const Skeleton& s = *in.skeleton;
  const InsertionCache& ins = *in.insertions;
  const AnimationParams& p = *in.params;
  const size_t n = s.branches.size();
  const bool feedForward = in.mode == AnimationMode::Default;
  // Frames, axes and joint torques of the physical branches and of their direct children (§5.10, first two
  // loops). m, k and ν follow the geometry (§5.2) but are derived once here, not in every loop below.
  for (size_t i = 0; i < n; ++i) {
    const Branch& b = s.branches[i];
    const bool parentPhysical = b.parent != kNoBranch && in.physical[b.parent] != 0;
    if (in.physical[i] == 0 && !parentPhysical) continue;
    const JointMotion& q = in.procedural[i];
    const float rest[2] = {restTheta(b), b.phi0};
    JointState js;
    if (in.physical[i] != 0) {
      js = state[i];
    } else {
      for (int k = 0; k < 2; ++k) {
        js.angle[k] = rest[k] + q.dev[k];
        js.rate[k] = q.rate[k];
      }
    }
    // R_p · B_p(h) and o_p + s R_p c_p(h), with the mother's centreline taken from the cache.
    BranchFrame& f = sc.frames[i];
    glm::mat3 insertion = in.root.rotation;
    f.origin = in.root.origin;
    if (b.parent != kNoBranch) {
      const BranchFrame& m = sc.frames[b.parent];
      insertion = m.rotation * ins.rotation[i];
      f.origin = m.origin + in.scale * (m.rotation * ins.point[i]);
    }
    jointFrame(b, insertion, js.angle[0], js.angle[1], f.rotation, sc.axes[i]);
    const JointAxes& ax = sc.axes[i];
    const BranchPhysics bp = branchPhysics(b, in.scale, p);
    sc.constants[i] = bp;
    sc.jointTorque[i] = -bp.stiffness * ((js.angle[0] - rest[0]) * ax.first + (js.angle[1] - rest[1]) * ax.second) -
                        bp.damping * (js.rate[0] * ax.first + js.rate[1] * ax.second);
    if (feedForward) {
      sc.targetJointTorque[i] = -bp.stiffness * (q.dev[0] * ax.first + q.dev[1] * ax.second) -
                                bp.damping * (q.rate[0] * ax.first + q.rate[1] * ax.second);
      if (in.physical[i] != 0) {
        const glm::vec3 parentAccel = b.parent == kNoBranch ? glm::vec3(0.0f) : sc.targetAccel[b.parent];
        sc.targetAccel[i] = parentAccel + q.accel[0] * ax.first + q.accel[1] * ax.second;
      }
    }
  }
}

/// §5.4-5.6: net torques (joints, children's reactions, wind or feed-forward, the pull) and ω̇ per branch.
void netAccelerations(const PhysicsInput& in, std::span<const JointState> state, PhysicsScratch& sc) {
  const Skeleton& s = *in.skeleton;
  const AnimationParams& p = *in.params;
  const size_t n = s.branches.size();
  const bool feedForward = in.mode == AnimationMode::Default;
  // Net torques and world angular accelerations (§5.4-5.6).
  for (size_t i = 0; i < n; ++i) {
    if (in.physical[i] == 0) continue;
    const Branch& b = s.branches[i];
    const BranchPhysics& bp = sc.constants[i];
    glm::vec3 torque = sc.jointTorque[i];
    for (uint32_t c = b.firstChild; c < b.firstChild + b.childCount; ++c) torque -= sc.jointTorque[c];
    if (feedForward) {
      glm::vec3 wind = bp.mass * sc.targetAccel[i] - sc.targetJointTorque[i];
      for (uint32_t c = b.firstChild; c < b.firstChild + b.childCount; ++c) wind += sc.targetJointTorque[c];
      torque += wind;
    } else if (in.field != nullptr) {
      const WindForce f =
          sampleWindField(*in.field, in.centers, in.active, in.rest->ground[i], in.rest->area[i], in.time);
      torque += bp.length * glm::cross(sc.frames[i].rotation[2], f.accel);
    }
    if (in.pull.branch == i) {
      const glm::vec3 xg = pullPoint(s, sc.frames, in.scale, in.pull);
      const float limit = pullForceLimit(bp, p);
      glm::vec3 force = in.pull.force;
      if (in.pull.constantForce) {
        const float magnitude = glm::length(force);
        if (!std::isfinite(magnitude)) force = glm::vec3(0.0f);
        else if (magnitude > limit) force *= limit / magnitude;
      } else {
        glm::vec3 velocity(0.0f);  // ẋ_g from the joint rates of the chain down to the root
        for (BranchIndex j = static_cast<BranchIndex>(i); j != kNoBranch; j = s.branches[j].parent) {
          const glm::vec3 w = state[j].rate[0] * sc.axes[j].first + state[j].rate[1] * sc.axes[j].second;
          velocity += glm::cross(w, xg - sc.frames[j].origin);
        }
        const float kg = grabSpringStiffness(bp, p);
        const float cg = std::sqrt(kg * bp.mass);
        force = kg * (in.pull.target - xg) - cg * velocity;
        const float magnitude = glm::length(force);
        if (!std::isfinite(magnitude)) force = glm::vec3(0.0f);
        else if (magnitude > limit) force *= limit / magnitude;
      }
      torque += glm::cross(xg - sc.frames[i].origin, force);
    }
    sc.angularAccel[i] = torque / bp.mass;
  }
}

/// §5.7-5.9: projection on the joint axes, integration, and the joint limit.
void integrateJoints(const PhysicsInput& in, std::span<JointState> state, PhysicsScratch& sc) {
  const Skeleton& s = *in.skeleton;
  const AnimationParams& p = *in.params;
  const size_t n = s.branches.size();
  const bool feedForward = in.mode == AnimationMode::Default;
  // Projection on the joint axes (§5.7) and integration (§5.8-5.9).
  const float dt = in.dt;
  for (size_t i = 0; i < n; ++i) {
    if (in.physical[i] == 0) continue;
    const Branch& b = s.branches[i];
    const glm::vec3 parentAccel = b.parent == kNoBranch ? glm::vec3(0.0f) : sc.angularAccel[b.parent];
    const glm::vec3 rel = sc.angularAccel[i] - parentAccel;
    const float accel[2] = {glm::dot(rel, sc.axes[i].first), glm::dot(rel, sc.axes[i].second)};
    const float rest[2] = {restTheta(b), b.phi0};
    JointState& js = state[i];
    if (p.integrator == Integrator::Implicit) {
      const BranchPhysics& bp = sc.constants[i];
      const float w = 1.0f / bp.mass + (b.parent == kNoBranch ? 0.0f : 1.0f / sc.constants[b.parent].mass);
      const float k = bp.stiffness, nu = bp.damping;
      const JointMotion& q = in.procedural[i];
      for (int a = 0; a < 2; ++a) {
        // With the feed-forward the own spring and its cancelling term act on the error e = q̄ − q̃, so
        // the implicit part is taken about the procedural trajectory (q̃̇ at the step's end to first order);
        // faithful: about the rest pose.
        const float err = js.angle[a] - rest[a] - (feedForward ? q.dev[a] : 0.0f);
        const float errRate = js.rate[a] - (feedForward ? q.rate[a] : 0.0f);
        const float targetRate = feedForward ? q.rate[a] + dt * q.accel[a] : 0.0f;
        const float other = accel[a] + w * (k * err + nu * errRate);
        const float implicitPart = dt * w * nu + dt * dt * w * k;
        const float v = (js.rate[a] + dt * (other - w * k * err) + implicitPart * targetRate) / (1.0f + implicitPart);
        js.rate[a] = v;
        js.angle[a] += dt * v;
      }
    } else if (p.integrator == Integrator::Symplectic) {
      for (int a = 0; a < 2; ++a) {
        js.rate[a] += dt * accel[a];
        js.angle[a] += dt * js.rate[a];
      }
    } else {
      for (int a = 0; a < 2; ++a) {
        js.angle[a] += dt * js.rate[a];
        js.rate[a] += dt * accel[a];
      }
    }
    // Joint limit about the reference the integrator works about: an inelastic stop (the outward rate
    // relative to the reference is dropped), so it bounds the angle and takes energy out, never in.
    const JointMotion& q = in.procedural[i];
    const float limit = feedForward ? p.jointLimit : p.faithfulLimit;
    for (int a = 0; a < 2; ++a) {
      const float reference = rest[a] + (feedForward ? q.dev[a] : 0.0f);
      const float referenceRate = feedForward ? q.rate[a] : 0.0f;
      const float error = js.angle[a] - reference;
      if (error > limit) {
        js.angle[a] = reference + limit;
        js.rate[a] = std::min(js.rate[a], referenceRate);
      } else if (error < -limit) {
        js.angle[a] = reference - limit;
        js.rate[a] = std::max(js.rate[a], referenceRate);
      }
    }
  }
}

}  // namespace

void stepPhysics(const PhysicsInput& in, std::span<JointState> state, PhysicsScratch& sc) {
  const size_t n = in.skeleton->branches.size();
  sc.frames.resize(n);
  sc.axes.resize(n);
  sc.constants.resize(n);
  sc.jointTorque.resize(n);
  sc.targetJointTorque.resize(n);
  sc.targetAccel.resize(n);
  sc.angularAccel.resize(n);
  jointTorques(in, state, sc);
  netAccelerations(in, state, sc);
  integrateJoints(in, state, sc);
}

}  // namespace seedwood::core
