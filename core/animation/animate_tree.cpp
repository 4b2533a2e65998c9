// Hybrid animation after Di Giacomo et al. 2001 §4.3, as docs/model.md §6 reconstructs it:
// - partition by depth, n_phys ≤ n_anim, physical set ancestor-closed (§6.1);
// - procedural neighbours' velocities from the analytic derivative of eq. (1)-(2) (§6.2);
// - procedural→physical instantaneous with matching angle and velocity (§6.3);
// - physical→procedural smoothstep blend over T_B, reversible, records freed at u = 1 (§6.4);
// - grab: n_phys ≥ δ_g + 1, release = settle, then blend, then free (§6.5);
// - physics on a fixed step Δt_phys with a per-tree clock (§5.9).
#include "animation/animate_tree.h"

#include <algorithm>
#include <cmath>

namespace seedwood::core {
namespace {

constexpr uint32_t kMaxStepsPerFrame = 600;  // a long stall resynchronises the clock instead of catching up

int depthCountOf(const Skeleton& s) { return std::min(static_cast<int>(s.levels) + 1, kDepthCount); }

ProceduralInput proceduralInput(const TreeAnimationInput& in, const TreeAnimation& st, std::span<const glm::vec2> centers,
                                std::span<const uint32_t> active, double t) {
  ProceduralInput p;
  p.field = in.field;
  p.centers = centers;
  p.active = active;
  p.time = t;
  p.levelAlpha = st.lod.alpha;
  p.levelRate = st.lod.rate;
  const bool faithful = in.field != nullptr && in.field->mode == AnimationMode::Faithful;
  p.softClamp = in.field != nullptr && !faithful ? in.params->softClamp : 0.0f;
  p.hardClamp = faithful ? in.params->faithfulLimit : 0.0f;
  return p;
}

}  // namespace

BranchMode depthMode(const TreeAnimation& st, int depth) {
  if (depth < 0 || depth >= kDepthCount) return BranchMode::Fixed;
  if (st.recorded[depth] != 0) {
    return st.blend[depth] <= 0.0f && depth < st.physicalDepth ? BranchMode::Physical : BranchMode::Blending;
  }
  return st.lod.alpha[depth] > 0.0f ? BranchMode::Procedural : BranchMode::Fixed;
}

float depthBlend(const TreeAnimation& st, int depth) {
  if (depth < 0 || depth >= kDepthCount) return 0.0f;
  return st.recorded[depth] != 0 ? blendAlpha(st.blend[depth]) : st.lod.alpha[depth];
}

void reserveScratch(AnimationScratch& scratch, size_t branches, size_t winds) {
  scratch.active.reserve(winds);
  scratch.stepCenters.reserve(winds);
  for (auto* v : {&scratch.motion, &scratch.stepMotion}) v->reserve(branches);
  scratch.state.reserve(branches);
  scratch.physical.reserve(branches);
  scratch.childStiffness.reserve(branches);
  PhysicsScratch& p = scratch.physics;
  p.frames.reserve(branches);
  p.axes.reserve(branches);
  p.constants.reserve(branches);
  for (auto* v : {&p.jointTorque, &p.targetJointTorque, &p.targetAccel, &p.angularAccel}) v->reserve(branches);
}

namespace {

/// Which primitives reach the crown, into `active`, and how much in all (§4.4).
float gatherActiveWinds(const TreeAnimationInput& in, std::vector<uint32_t>& active) {
  active.clear();
  float coverage = 0;
  if (in.field == nullptr) return coverage;
  for (uint32_t k = 0; k < in.field->primitives.size(); ++k) {
    const float c = windCoverage(in.field->primitives[k], in.centers[k], in.rest->root, in.rest->crownRadius);
    if (c > 0.0f || !in.animationLod) active.push_back(k);  // without LOD every primitive is sampled
    coverage += c;
  }
  if (in.field->global != nullptr && in.field->global->enabled) coverage += 1.0f;
  return coverage;
}

bool grabActive(const TreeAnimation& st) { return st.grab == GrabPhase::Held || st.grab == GrabPhase::Settling; }

/// n_phys: the base setting, raised to the grabbed depth while held or settling (§6.5).
int choosePhysicalDepth(const TreeAnimationInput& in, const TreeAnimation& st, int depths) {
  const Skeleton& s = *in.skeleton;
  int physicalDepth = std::clamp(in.basePhysicalDepth, 0, depths);
  if (grabActive(st) && st.pull.branch < s.branches.size()) {
    physicalDepth = std::max(physicalDepth, std::min(depths, s.branches[st.pull.branch].depth + 1));
  }
  return physicalDepth;
}

/// Animation LOD (§4.4-4.5); physical depths are always mobile.
void advanceAnimationLod(const TreeAnimationInput& in, float coverage, int physicalDepth, int depths,
                         TreeAnimation& st) {
  const int lodTarget = in.animationLod ? animationDepthTarget(coverage, in.eyeDistance, depths, *in.params) : depths;
  if (!st.started && in.snapLodOnStart) {
    snapAnimationLod(st.lod, std::max(lodTarget, physicalDepth));
  } else {
    updateAnimationLod(st.lod, lodTarget, physicalDepth, in.dt, *in.params);
  }
  st.started = true;
}

bool anyRecorded(const TreeAnimation& st) {
  return std::any_of(st.recorded.begin(), st.recorded.end(), [](uint8_t r) { return r != 0; });
}

/// A tree with no record, no physical depth and nothing moving (or no wind reaching it) holds its rest pose.
bool isStill(const TreeAnimationInput& in, const TreeAnimation& st, int physicalDepth, float coverage) {
  const bool anyMobile = std::any_of(st.lod.alpha.begin(), st.lod.alpha.end(), [](float a) { return a > 0.0f; });
  return !anyRecorded(st) && physicalDepth == 0 && (!anyMobile || (coverage <= 0.0f && in.animationLod));
}

/// The still tree's frame: the rest pose, written only when the last pose was not it (it costs nothing).
TreeAnimationResult writeRestPose(const Skeleton& s, TreeAnimation& st, Pose& out) {
  if (!st.poseAtRest || out.theta.size() != s.branches.size()) {
    restPose(s, out);
    st.restFrom = 0;
  }
  st.poseAtRest = true;
  st.grab = st.grab == GrabPhase::Releasing ? GrabPhase::None : st.grab;
  TreeAnimationResult result;
  result.atRest = true;
  return result;
}

/// Branches are stored by depth, so the mobile depths (moving, or holding records) are a prefix of them: its
/// end. The joints after it are fixed: their pose is the rest pose.
size_t mobilePrefix(const Skeleton& s, const TreeAnimation& st, int physicalDepth) {
  int mobileDepths = 0;
  for (int d = 0; d < kDepthCount; ++d) {
    if (st.lod.alpha[d] > 0.0f || st.recorded[d] != 0 || d < physicalDepth) mobileDepths = d + 1;
  }
  return static_cast<size_t>(
      std::partition_point(s.branches.begin(), s.branches.end(), [&](const Branch& b) { return b.depth < mobileDepths; }) -
      s.branches.begin());
}

/// Procedural→physical: instantaneous, same angle and velocity (§6.3). A fresh tree clock starts now.
void enterPhysics(const TreeAnimationInput& in, int physicalDepth, std::span<const JointMotion> motion,
                  TreeAnimation& st, PhysicalStore& store) {
  const Skeleton& s = *in.skeleton;
  if (!anyRecorded(st) && physicalDepth > 0) st.physicsTime = in.time;
  for (int d = 0; d < physicalDepth; ++d) {
    if (st.recorded[d] != 0) continue;
    for (size_t i = 0; i < s.branches.size(); ++i) {
      const Branch& b = s.branches[i];
      if (b.depth != d) continue;
      const JointMotion& m = motion[i];
      store.set(PhysicalKey{in.treeIndex, b.id},
                PhysicalRecord{restTheta(b) + m.dev[0], b.phi0 + m.dev[1], m.rate[0], m.rate[1]});
    }
    st.recorded[d] = 1;
    st.blend[d] = 0.0f;
  }
}

/// The tree's records gathered into dense arrays (sc.state, sc.physical). Returns whether there is any.
bool gatherRecords(const TreeAnimationInput& in, const TreeAnimation& st, const PhysicalStore& store,
                   AnimationScratch& sc) {
  const Skeleton& s = *in.skeleton;
  const size_t n = s.branches.size();
  sc.state.resize(n);
  sc.physical.assign(n, 0);
  bool physics = false;
  for (size_t i = 0; i < n; ++i) {
    const Branch& b = s.branches[i];
    if (b.depth >= kDepthCount || st.recorded[b.depth] == 0) continue;
    const PhysicalRecord* r = store.find(PhysicalKey{in.treeIndex, b.id});
    if (r == nullptr) continue;
    sc.state[i] = JointState{{r->first, r->second}, {r->firstRate, r->secondRate}};
    sc.physical[i] = 1;
    physics = true;
  }
  return physics;
}

/// Runs the fixed physics steps due by now on the gathered records (§5.9), with substeps or the implicit
/// integrator where the chosen one is not stable at Δt_phys (docs/model.md §5.9), and writes them back.
/// Adds the steps and the procedural joints it evaluated to `result`.
void stepRecords(const TreeAnimationInput& in, TreeAnimation& st, PhysicalStore& store, AnimationScratch& sc,
                 TreeAnimationResult& result) {
  const Skeleton& s = *in.skeleton;
  const AnimationParams& p = *in.params;
  const size_t n = s.branches.size();
  const double h = p.physicsStep;
  const Pull pull = st.grab == GrabPhase::Held ? st.pull : Pull{};
  sc.childStiffness.resize(n);
  const StepPlan plan = planStep(jointSpectrum(s, sc.physical, in.scale, p, pull, sc.childStiffness), h, p);
  AnimationParams stepParams = p;
  stepParams.integrator = plan.integrator;
  st.substeps = plan.substeps;
  st.fallbacks += plan.fellBack ? 1 : 0;
  const double sub = h / plan.substeps;
  PhysicsInput pin;
  pin.skeleton = &s;
  pin.rest = in.rest;
  pin.insertions = in.insertions;
  pin.root = in.root;
  pin.scale = in.scale;
  pin.params = &stepParams;
  pin.mode = in.field != nullptr ? in.field->mode : AnimationMode::Default;
  pin.field = in.field;
  pin.active = sc.active;
  pin.dt = static_cast<float>(sub);
  pin.physical = sc.physical;
  pin.pull = pull;
  sc.stepMotion.resize(n);
  if (in.field != nullptr) sc.stepCenters.resize(in.field->primitives.size());
  while (st.physicsTime + h <= in.time + 1e-9) {
    if (result.physicsSteps == kMaxStepsPerFrame) {
      st.physicsTime = in.time;
      break;
    }
    for (uint32_t k = 0; k < plan.substeps; ++k) {
      const double t = st.physicsTime + k * sub;
      if (in.field != nullptr) windCenters(*in.field, t, sc.stepCenters);
      result.evaluatedJoints +=
          evaluateProcedural(s, *in.rest, proceduralInput(in, st, sc.stepCenters, sc.active, t), sc.stepMotion);
      pin.time = t;
      pin.centers = sc.stepCenters;
      pin.procedural = sc.stepMotion;
      stepPhysics(pin, sc.state, sc.physics);
    }
    ++result.physicsSteps;
    st.physicsTime += h;
  }
  for (size_t i = 0; i < n; ++i) {
    if (sc.physical[i] == 0) continue;
    JointState& js = sc.state[i];
    // Nothing non-finite leaves core: a joint whose state is not finite (which the step plan and the joint
    // limit should make impossible) restarts from the procedural motion, and the tree counts it.
    const bool finite = std::isfinite(js.angle[0]) && std::isfinite(js.angle[1]) && std::isfinite(js.rate[0]) &&
                        std::isfinite(js.rate[1]);
    if (!finite) {
      const Branch& b = s.branches[i];
      const JointMotion& m = sc.motion[i];
      js = JointState{{restTheta(b) + m.dev[0], b.phi0 + m.dev[1]}, {m.rate[0], m.rate[1]}};
      ++st.resets;
    }
    store.set(PhysicalKey{in.treeIndex, s.branches[i].id}, PhysicalRecord{js.angle[0], js.angle[1], js.rate[0], js.rate[1]});
  }
}

/// Release policy (§6.5), first half: a released tree settles, then is Releasing (blends back).
/// The settle time is a deadline in both modes, so the hand-back after a release takes at most
/// settleTime + blendTime (+ two frames), whatever the wind: in wind of any strength the default
/// criterion may never pass (the tracking error of a stiff twig, or of a trunk whose decay time is longer
/// than the settle time), and the blend then carries the motion back within the §6.4 bound. The paper
/// gives no criterion for the end of physics after a grab (§4.3 says only that the blend lasts "typically
/// one and half a second"): faithful mode settles for the settle time exactly.
void settleGrab(const TreeAnimationInput& in, const AnimationScratch& sc, TreeAnimation& st) {
  if (st.grab != GrabPhase::Settling) return;
  const Skeleton& s = *in.skeleton;
  const AnimationParams& p = *in.params;
  bool settled = in.time - st.releaseTime >= p.settleTime;
  if (!settled && in.field != nullptr && in.field->mode == AnimationMode::Default) {
    float angle = 0, rate = 0;
    for (size_t i = 0; i < s.branches.size(); ++i) {
      if (sc.physical[i] == 0) continue;
      const Branch& b = s.branches[i];
      const float rest[2] = {restTheta(b), b.phi0};
      for (int a = 0; a < 2; ++a) {
        angle = std::max(angle, std::fabs(sc.state[i].angle[a] - rest[a] - sc.motion[i].dev[a]));
        rate = std::max(rate, std::fabs(sc.state[i].rate[a] - sc.motion[i].rate[a]));
      }
    }
    settled = angle < p.settleAngle && rate < p.settleRate;
  }
  if (settled) st.grab = GrabPhase::Releasing;
}

/// Blend parameters of this frame (§6.4): towards procedural above n_phys, back to physical below it.
/// Returns the n_phys now in force (the grab's while it is held or settling, else the base one).
int advanceBlend(const TreeAnimationInput& in, int physicalDepth, int depths, TreeAnimation& st) {
  const int nowPhysical = grabActive(st) ? physicalDepth : std::clamp(in.basePhysicalDepth, 0, depths);
  st.physicalDepth = nowPhysical;
  const float du = in.params->blendTime > 0.0f ? in.dt / in.params->blendTime : 1.0f;
  for (int d = 0; d < kDepthCount; ++d) {
    if (st.recorded[d] == 0) continue;
    const float dir = d < nowPhysical ? -1.0f : 1.0f;
    st.blend[d] = std::clamp(st.blend[d] + dir * du, 0.0f, 1.0f);
  }
  return nowPhysical;
}

/// Displayed pose: procedural, or blended with the physical state, over the mobile prefix; the fixed joints
/// after it get their rest angles, written only where the last pose did not hold them.
void writeDisplayedPose(const Skeleton& s, const AnimationScratch& sc, size_t mobileEnd, TreeAnimation& st,
                        Pose& out) {
  const size_t n = s.branches.size();
  if (out.theta.size() != n || out.phi.size() != n) st.restFrom = TreeAnimation::kUnknownRestFrom;
  out.theta.resize(n);
  out.phi.resize(n);
  const size_t restFrom = std::min<size_t>(st.restFrom, n);
  for (size_t i = mobileEnd; i < restFrom; ++i) {
    const Branch& b = s.branches[i];
    out.theta[i] = restTheta(b);  // as restPose writes them: the forward kinematics' cached rest joints
    out.phi[i] = b.phi0;
  }
  st.restFrom = static_cast<uint32_t>(mobileEnd);
  for (size_t i = 0; i < mobileEnd; ++i) {
    const Branch& b = s.branches[i];
    const float procFirst = restTheta(b) + sc.motion[i].dev[0];
    const float procSecond = b.phi0 + sc.motion[i].dev[1];
    if (sc.physical[i] != 0) {
      const float a = blendAlpha(st.blend[b.depth]);
      out.theta[i] = (1.0f - a) * sc.state[i].angle[0] + a * procFirst;
      out.phi[i] = (1.0f - a) * sc.state[i].angle[1] + a * procSecond;
    } else {
      out.theta[i] = procFirst;
      out.phi[i] = procSecond;
    }
  }
}

/// Frees the records of depths that reached u = 1 (this frame was already fully procedural), deepest
/// first so the physical set stays ancestor-closed (§6.4); a Releasing grab is handed back once the depths
/// it added are freed (those below the base n_phys stay physical).
void freeFinishedRecords(const TreeAnimationInput& in, int nowPhysical, TreeAnimation& st, PhysicalStore& store) {
  const Skeleton& s = *in.skeleton;
  for (int d = kDepthCount - 1; d >= 0; --d) {
    if (st.recorded[d] == 0 || st.blend[d] < 1.0f) continue;
    if (d + 1 < kDepthCount && st.recorded[d + 1] != 0) continue;
    for (size_t i = 0; i < s.branches.size(); ++i) {
      if (s.branches[i].depth == d) store.erase(PhysicalKey{in.treeIndex, s.branches[i].id});
    }
    st.recorded[d] = 0;
    st.blend[d] = 0.0f;
  }
  if (st.grab != GrabPhase::Releasing) return;
  bool any = false;
  for (int d = nowPhysical; d < kDepthCount; ++d) any = any || st.recorded[d] != 0;
  if (!any) {
    st.grab = GrabPhase::None;
    st.pull = Pull{};
  }
}

}  // namespace

TreeAnimationResult animateTree(const TreeAnimationInput& in, TreeAnimation& st, PhysicalStore& store,
                                AnimationScratch& sc, Pose& out) {
  const Skeleton& s = *in.skeleton;
  const int depths = depthCountOf(s);
  const float coverage = gatherActiveWinds(in, sc.active);                    // §4.4
  const int physicalDepth = choosePhysicalDepth(in, st, depths);              // §6.5
  st.physicalDepth = physicalDepth;
  advanceAnimationLod(in, coverage, physicalDepth, depths, st);               // §4.4-4.5
  if (isStill(in, st, physicalDepth, coverage)) return writeRestPose(s, st, out);
  st.poseAtRest = false;
  const size_t mobileEnd = mobilePrefix(s, st, physicalDepth);

  // Procedural motion at the frame time (display, and the start of new physical records).
  TreeAnimationResult result;
  sc.motion.resize(s.branches.size());
  result.evaluatedJoints += evaluateProcedural(s, *in.rest, proceduralInput(in, st, in.centers, sc.active, in.time),
                                               std::span(sc.motion).first(mobileEnd));
  enterPhysics(in, physicalDepth, sc.motion, st, store);                      // §6.3
  if (gatherRecords(in, st, store, sc)) stepRecords(in, st, store, sc, result);  // §5.9
  settleGrab(in, sc, st);                                                     // §6.5
  const int nowPhysical = advanceBlend(in, physicalDepth, depths, st);        // §6.4
  writeDisplayedPose(s, sc, mobileEnd, st, out);
  freeFinishedRecords(in, nowPhysical, st, store);                            // §6.4
  return result;
}

}  // namespace seedwood::core
