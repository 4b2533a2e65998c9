// The runtime forest: per-tree skeleton cache (the paper regenerates from seeds; we regenerate only
// when the desc changes), the hybrid animation of MODEL.md §4-6 per tree, grabbing (§6.5) and meshing.
#include "forest/forest.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "skeleton/centerline.h"
#include "skeleton/generate_skeleton.h"

namespace seedwood::core {
namespace {

/// forwardKinematics with the mothers' centreline points and rotations at the insertion offsets taken
/// from a cache (they do not depend on the pose): the same operations in the same order, so the frames are
/// bit-identical, without evaluating the centreline noise every frame.
void posedFrames(const Skeleton& s, const Pose& pose, const BranchFrame& root, float scale,
                 std::span<const glm::vec3> insertPoint, std::span<const glm::mat3> insertRotation,
                 std::vector<BranchFrame>& out) {
  const size_t n = s.branches.size();
  out.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const Branch& b = s.branches[i];
    const glm::mat3 joint = jointRotation(b, pose.theta[i], pose.phi[i]);
    if (b.parent == kNoBranch) {
      out[i].origin = root.origin;
      out[i].rotation = root.rotation * joint;
      continue;
    }
    const BranchFrame& mf = out[b.parent];
    out[i].origin = mf.origin + scale * (mf.rotation * insertPoint[i]);
    out[i].rotation = mf.rotation * insertRotation[i] * joint;
  }
}

}  // namespace

Forest::Forest(const ForestDesc& desc, const ForestSettings& settings) : settings_(settings) { setDesc(desc); }

void Forest::setDesc(const ForestDesc& desc) {
  const size_t old = trees_.size();
  desc_ = desc;
  trees_.resize(desc_.trees.size());
  for (size_t i = 0; i < trees_.size(); ++i) {
    const TreeInstance& inst = desc_.trees[i];
    const SpeciesParams species = inst.species < desc_.species.size() ? desc_.species[inst.species].params
                                                                      : SpeciesParams{};
    TreeRuntime& tree = trees_[i];
    if (i < old && tree.instance == inst && tree.species == species) continue;
    tree.instance = inst;
    tree.species = species;
    rebuildTree(i);
  }
  for (size_t i = trees_.size(); i < old; ++i) store_.eraseTree(static_cast<uint32_t>(i));
  if (grabbed_ && grabbed_->value >= trees_.size()) grabbed_.reset();
}

void Forest::rebuildTree(size_t i) {
  TreeRuntime& tree = trees_[i];
  if (tree.instance.species < desc_.species.size()) {
    generateSkeleton(tree.species, tree.instance.seed, tree.skeleton);
  } else {
    tree.skeleton.clear();  // an invalid species index gives an empty tree
  }
  tree.root = instanceFrame(tree.instance.transform);
  tree.scale = tree.instance.transform.scale;
  buildProceduralRest(tree.skeleton, tree.root, tree.scale, settings_.params, tree.rest);
  restMassCoeff_ = settings_.params.massCoeff;
  restLeafDrag_ = settings_.params.leafDrag;
  const size_t n = tree.skeleton.branches.size();
  tree.insertPoint.assign(n, glm::vec3(0.0f));
  tree.insertRotation.assign(n, glm::mat3(1.0f));
  for (size_t b = 0; b < n; ++b) {
    const Branch& br = tree.skeleton.branches[b];
    if (br.parent == kNoBranch) continue;
    tree.insertPoint[b] = centerlinePoint(tree.skeleton.branches[br.parent], br.offset);
    tree.insertRotation[b] = centerlineRotation(tree.skeleton.branches[br.parent], br.offset);
  }
  restPose(tree.skeleton, tree.pose);
  updateFrames(tree);
  tree.framesAtRest = true;
  tree.animation = TreeAnimation{};
  store_.eraseTree(static_cast<uint32_t>(i));
  if (grabbed_ && grabbed_->value == i) grabbed_.reset();
}

void Forest::updateFrames(TreeRuntime& tree) {
  posedFrames(tree.skeleton, tree.pose, tree.root, tree.scale, tree.insertPoint, tree.insertRotation, tree.frames);
  // Bounds from the branch bases only, grown by the longest branch: every tip lies within its length
  // of its base, and this costs no centreline evaluation per frame.
  glm::vec3 lo(tree.root.origin), hi(tree.root.origin);
  float reach = 0;
  for (size_t i = 0; i < tree.frames.size(); ++i) {
    lo = glm::min(lo, tree.frames[i].origin);
    hi = glm::max(hi, tree.frames[i].origin);
    const Branch& b = tree.skeleton.branches[i];
    reach = std::max(reach, tree.scale * (b.length + 0.5f * b.baseDiameter));
  }
  tree.bounds.center = 0.5f * (lo + hi);
  float radius = 0;
  for (const BranchFrame& f : tree.frames) radius = std::max(radius, glm::length(f.origin - tree.bounds.center));
  tree.bounds.radius = radius + reach;
}

void Forest::update(double time, double dt, const Camera& camera) {
  if (settings_.params.massCoeff != restMassCoeff_ || settings_.params.leafDrag != restLeafDrag_) {
    // The procedural gains depend on m and the frontal area: rebuild them for the new constants.
    for (TreeRuntime& tree : trees_) {
      buildProceduralRest(tree.skeleton, tree.root, tree.scale, settings_.params, tree.rest);
    }
    restMassCoeff_ = settings_.params.massCoeff;
    restLeafDrag_ = settings_.params.leafDrag;
  }
  const WindField field{desc_.winds, &desc_.globalWind, desc_.animationMode};
  centers_.resize(desc_.winds.size());
  windCenters(field, time, centers_);
  const glm::vec3 eye = cameraEye(camera);
  evaluatedJoints_ = 0;
  physicsSteps_ = 0;
  for (size_t i = 0; i < trees_.size(); ++i) {
    TreeRuntime& tree = trees_[i];
    TreeAnimationInput in;
    in.skeleton = &tree.skeleton;
    in.rest = &tree.rest;
    in.root = tree.root;
    in.scale = tree.scale;
    in.treeIndex = static_cast<uint32_t>(i);
    in.params = &settings_.params;
    in.field = &field;
    in.centers = centers_;
    in.time = time;
    in.dt = static_cast<float>(dt);
    in.eyeDistance = glm::length(eye - tree.root.origin);
    in.basePhysicalDepth = settings_.physicalDepth;
    in.snapLodOnStart = settings_.snapLodOnStart;
    in.animationLod = settings_.animationLod;
    const TreeAnimationResult r = animateTree(in, tree.animation, store_, scratch_, tree.pose);
    evaluatedJoints_ += r.evaluatedJoints;
    physicsSteps_ += r.physicsSteps;
    if (r.atRest && tree.framesAtRest) continue;  // still tree: its frames are already the rest frames
    updateFrames(tree);
    tree.framesAtRest = r.atRest;
  }
  if (grabbed_ && trees_[grabbed_->value].animation.grab != GrabPhase::Held) grabbed_.reset();
  lastTime_ = time;
}

BranchMode Forest::branchMode(TreeId t, BranchIndex b) const {
  const TreeRuntime& tree = trees_[t.value];
  return depthMode(tree.animation, tree.skeleton.branches[b].depth);
}

float Forest::branchBlend(TreeId t, BranchIndex b) const {
  const TreeRuntime& tree = trees_[t.value];
  return depthBlend(tree.animation, tree.skeleton.branches[b].depth);
}

bool Forest::grab(TreeId t, BranchIndex b, glm::vec3 target) {
  if (t.value >= trees_.size() || b >= trees_[t.value].skeleton.branches.size()) return false;
  if (grabbed_ && *grabbed_ != t) release();
  TreeRuntime& tree = trees_[t.value];
  const Branch& br = tree.skeleton.branches[b];
  const BranchFrame& f = tree.frames[b];
  // Grab point: the point of the (straightened) axis nearest the target.
  const float along = glm::dot(target - f.origin, f.rotation[2]) / std::max(tree.scale, 1e-6f);
  Pull pull;
  pull.branch = b;
  pull.along = std::clamp(along, 0.0f, br.length);
  pull.target = target;
  tree.animation.pull = pull;
  tree.animation.grab = GrabPhase::Held;
  grabbed_ = t;
  return true;
}

bool Forest::pull(TreeId t, BranchIndex b, glm::vec3 force) {
  if (t.value >= trees_.size() || b >= trees_[t.value].skeleton.branches.size()) return false;
  if (grabbed_ && *grabbed_ != t) release();
  TreeRuntime& tree = trees_[t.value];
  Pull pull;
  pull.branch = b;
  pull.along = tree.skeleton.branches[b].length;
  pull.constantForce = true;
  pull.force = force;
  tree.animation.pull = pull;
  tree.animation.grab = GrabPhase::Held;
  grabbed_ = t;
  return true;
}

void Forest::moveGrab(glm::vec3 target) {
  if (!grabbed_) return;
  Pull& p = trees_[grabbed_->value].animation.pull;
  if (p.constantForce) {
    p.force = target;
  } else {
    p.target = target;
  }
}

void Forest::release() {
  if (!grabbed_) return;
  TreeAnimation& a = trees_[grabbed_->value].animation;
  a.grab = GrabPhase::Settling;
  a.releaseTime = lastTime_;
  grabbed_.reset();
}

ForestState Forest::saveState() const {
  ForestState s;
  s.trees.reserve(trees_.size());
  s.poses.reserve(trees_.size());
  for (const TreeRuntime& t : trees_) {
    s.trees.push_back(t.animation);
    s.poses.push_back(t.pose);
  }
  s.records = store_.entries();
  s.lastTime = lastTime_;
  return s;
}

void Forest::restoreState(const ForestState& state) {
  for (size_t i = 0; i < trees_.size() && i < state.trees.size(); ++i) {
    trees_[i].animation = state.trees[i];
    if (i < state.poses.size() && state.poses[i].theta.size() == trees_[i].skeleton.branches.size()) {
      trees_[i].pose = state.poses[i];
    } else {
      trees_[i].animation.poseAtRest = false;  // the next update rewrites the pose
    }
    updateFrames(trees_[i]);
    trees_[i].framesAtRest = false;
  }
  store_.restore(state.records);
  lastTime_ = state.lastTime;
  grabbed_.reset();
  for (size_t i = 0; i < trees_.size(); ++i) {
    if (trees_[i].animation.grab == GrabPhase::Held) grabbed_ = TreeId{static_cast<uint32_t>(i)};
  }
}

void Forest::appendMesh(const MeshDetail& detail, Mesh& out) const {
  for (const TreeRuntime& t : trees_) buildMesh(t.skeleton, t.frames, t.scale, detail, out);
}

}  // namespace seedwood::core
