// Skeleton generation: the paper's recursive seed model (Di Giacomo et al. 2001 §3, docs/model.md §2)
// with Seedwood's designer parameters (docs/model.md §2.3), the fixed diameter/angle rule (§2.4,
// Murray's law) and Perlin perturbation on a continuous branch coordinate (§2.5).
//
// Determinism: every branch draws from its own stream, derived from the tree seed and the
// branch's stable id, so changing one branch's children never reshuffles its siblings.
#include "skeleton/generate_skeleton.h"
#include "skeleton/generate_leaves.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/mat3x3.hpp>
#include <glm/trigonometric.hpp>

#include "math/color.h"
#include "math/hash.h"
#include "math/noise.h"
#include "math/rng.h"
#include "skeleton/centerline.h"
#include "skeleton/forward_kinematics.h"

namespace seedwood::core {
namespace {

constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;
constexpr float kPi = std::numbers::pi_v<float>;
constexpr uint64_t kTreeSalt = 0x5EED'3007'0000'0001ull;
constexpr uint64_t kLeafSalt = 0x1EAF'1EAF'1EAF'1EAFull;
constexpr uint32_t kMaxChildrenPerBranch = 250;  // ids hold 8 bits per level
constexpr uint32_t kMaxLeavesPerBranch = 400;

/// Per-tree constants shared by every branch.
struct TreeContext {
  const SpeciesParams& sp;
  uint64_t seed;
  float noiseOffset;  // s_tree of docs/model.md §2.5
  /// Perlin perturbation n(f·u + s_tree + c) in [-1, 1] for parameter constant c.
  [[nodiscard]] float noise(float u, float c) const {
    return noise1(sp.noiseFrequency * u + noiseOffset + c);
  }
};

float lerp(float a, float b, float t) { return a + (b - a) * t; }

/// Bounds the curvature so that gravitropism stops at the vertical instead of curling past it.
float limitBend(float curvature, float length, const glm::mat3& restWorld, float& azimuth, Rng& rng) {
  const glm::vec3 up = glm::transpose(restWorld) * glm::vec3(0.0f, 0.0f, 1.0f);
  const float horizontal = std::sqrt(up.x * up.x + up.y * up.y);
  azimuth = horizontal > 1e-3f ? std::atan2(up.y, up.x) : rng.uniform(0.0f, kTwoPi);
  const float fromUp = std::acos(std::clamp(up.z, -1.0f, 1.0f));
  const float room = curvature > 0.0f ? fromUp : kPi - fromUp;
  const float maxK = room / length;
  return std::clamp(curvature, -maxK, maxK);
}

/// How many leaves a leaf-bearing branch carries (the species' count, perturbed by noise along the tree).
uint32_t leafCountOf(const TreeContext& tc, const Branch& b) {
  const SpeciesParams& sp = tc.sp;
  const float perturbed = sp.leavesPerBranch * (1.0f + sp.noiseAmplitude * tc.noise(b.noisePhase, 71.3f));
  return std::min(kMaxLeavesPerBranch, static_cast<uint32_t>(std::max(0.0f, std::round(perturbed))));
}

/// The stream of a branch's leaves: leaf j draws kLeafDraws numbers from it, after those of leaves 0..j-1.
Rng leafStream(uint64_t treeSeed, const Branch& b) { return Rng(deriveSeed(treeSeed ^ kLeafSalt, b.id)); }
constexpr uint64_t kLeafDraws = 6;

/// A leaf's length from its draw number kSizeDraw (makeLeaf draws the others around it).
constexpr uint64_t kSizeDraw = 3;
float leafSizeDraw(const SpeciesParams& sp, Rng& rng) { return sp.leafSize * (1.0f + 0.2f * rng.symmetric()); }

/// Leaf j of `count` on branch b, `rng` at its first draw (it draws exactly kLeafDraws).
Leaf makeLeaf(const SpeciesParams& sp, const Branch& b, BranchIndex index, uint32_t j, uint32_t count, Rng& rng) {
  const float golden = glm::radians(137.5f);
  Leaf leaf;
  leaf.branch = index;
  const float t = (static_cast<float>(j) + 0.5f + 0.6f * (rng.uniform() - 0.5f)) / static_cast<float>(count);
  leaf.along = b.length * (0.2f + 0.8f * t);
  leaf.azimuth = static_cast<float>(j) * golden + 0.4f * rng.symmetric();
  leaf.pitch = glm::radians(50.0f + 25.0f * rng.symmetric());
  leaf.size = leafSizeDraw(sp, rng);
  leaf.width = leaf.size * sp.leafAspect;
  const float tone = 1.0f + sp.leafColorVar * rng.symmetric();
  const float hue = 1.0f + 0.5f * sp.leafColorVar * rng.symmetric();
  leaf.color = packColor(sp.leafColor.r * tone * hue, sp.leafColor.g * tone, sp.leafColor.b * tone / hue, sp.leafShape);
  return leaf;
}

/// Appends branch b's b.leafCount leaves (counted by leafCountOf) and sets its first leaf.
void addLeaves(const TreeContext& tc, Branch& b, BranchIndex index, std::vector<Leaf>& leaves) {
  Rng rng = leafStream(tc.seed, b);
  b.firstLeaf = static_cast<uint32_t>(leaves.size());
  for (uint32_t j = 0; j < b.leafCount; ++j) leaves.push_back(makeLeaf(tc.sp, b, index, j, b.leafCount, rng));
}

/// Whether branch b bears leaves (the tips of the crown, not the trunk).
bool bearsLeaves(const Branch& b) { return b.childCount == 0 && b.depth >= 1; }

}  // namespace

float maxBranchAngle(float rho) {
  rho = std::clamp(rho, 1e-4f, 1.0f);
  const float d2 = std::cbrt(std::max(0.0f, 1.0f - rho * rho * rho));
  const float c = (1.0f + rho * rho * rho * rho - d2 * d2 * d2 * d2) / (2.0f * rho * rho);
  return std::acos(std::clamp(c, -1.0f, 1.0f));
}

namespace {

/// generateSkeleton, with its Leaf array or (`leafArray` false) with the first leaf only.
void generate(const SpeciesParams& sp, uint32_t seed, Skeleton& out, bool leafArray) {
  out.clear();
  out.levels = static_cast<uint8_t>(std::clamp(sp.levels, 0, kMaxLevels));
  out.barkColor = packColor(sp.barkColor.r, sp.barkColor.g, sp.barkColor.b, 1.0f);
  out.leafDroop = glm::radians(sp.leafDroop);
  const uint64_t treeSeed = deriveSeed(kTreeSalt, seed);
  const TreeContext tc{sp, treeSeed, static_cast<float>(treeSeed >> 40) * (1.0f / 65536.0f)};
  const float amp = sp.noiseAmplitude;

  // Rest rotations in the tree frame, needed only to aim gravitropism; scratch reused per thread.
  thread_local std::vector<glm::mat3> restWorld;
  thread_local std::vector<float> noiseCoord;  // u_i of docs/model.md §2.5
  restWorld.clear();
  noiseCoord.clear();

  {
    Rng rng(deriveSeed(treeSeed, 1));
    Branch trunk;
    trunk.id = 1;
    trunk.joint = JointKind::Leader;
    trunk.theta0 = rng.uniform(0.0f, kTwoPi);
    trunk.phi0 = 0.0f;
    trunk.length = sp.trunkLength * (1.0f + 0.5f * amp * tc.noise(0.0f, 5.1f));
    trunk.baseDiameter = sp.trunkDiameter;
    trunk.tipDiameter = sp.trunkDiameter * sp.taper;
    trunk.curvature = glm::radians(sp.trunkCurvature) * rng.uniform(0.3f, 1.0f);
    trunk.bendAzimuth = rng.uniform(0.0f, kTwoPi);
    trunk.wobble = sp.wobble * trunk.length;
    trunk.noisePhase = rng.uniform(0.0f, 256.0f);
    out.branches.push_back(trunk);
    restWorld.push_back(rotationZ(trunk.theta0));
    noiseCoord.push_back(0.0f);
  }

  // Breadth-first: parents before children, the children of a branch adjacent.
  for (size_t i = 0; i < out.branches.size(); ++i) {
    const Branch mother = out.branches[i];
    if (mother.depth >= out.levels) continue;
    const LevelParams& lp = sp.level[mother.depth];
    const float u = noiseCoord[i];
    Rng rng(deriveSeed(treeSeed, mother.id ^ 0xC41D'0000'0000'0000ull));

    const float wanted = lp.children + lp.childrenVar * rng.symmetric() + amp * lp.children * tc.noise(u, 3.7f);
    const uint32_t count = std::min(kMaxChildrenPerBranch, static_cast<uint32_t>(std::max(0.0f, std::round(wanted))));
    const uint32_t sideCount = (lp.leader && count > 0) ? count - 1 : count;
    const float rollStart = rng.uniform(0.0f, kTwoPi);

    out.branches[i].firstChild = static_cast<BranchIndex>(out.branches.size());
    out.branches[i].childCount = count;
    for (uint32_t k = 0; k < count; ++k) {
      const bool leader = lp.leader && k + 1 == count;
      Branch c;
      c.id = (mother.id << 8) | (k + 1);
      c.parent = static_cast<BranchIndex>(i);
      c.depth = static_cast<uint8_t>(mother.depth + 1);
      Rng cr(deriveSeed(treeSeed, c.id));

      const float t = leader ? 1.0f
          : std::clamp((static_cast<float>(k) + 0.5f + 0.8f * (cr.uniform() - 0.5f)) / static_cast<float>(sideCount), 0.0f, 1.0f);
      const float along = leader ? 1.0f : lerp(lp.insertMin, lp.insertMax, t);
      c.offset = along * mother.length;
      const float uc = u + static_cast<float>(k) + along;

      const float falloff = leader ? 1.0f : 1.0f - lp.lengthFalloff * t;
      c.length = std::max(0.01f, mother.length * lp.lengthRatio * falloff * (1.0f + amp * tc.noise(uc, 11.3f)));

      // Fixed rule: a child is never thicker than its mother where it starts.
      const float motherHere = lerp(mother.baseDiameter, mother.tipDiameter, along);
      const float ratio = leader ? std::max(lp.radiusRatio, 0.85f) : lp.radiusRatio;
      c.baseDiameter = std::clamp(ratio * motherHere * (1.0f + 0.3f * amp * tc.noise(uc, 23.9f)), 0.0005f, motherHere);
      c.tipDiameter = c.baseDiameter * sp.taper;

      // Fixed rule: the angle to the mother is at most Murray's angle for the diameter ratio.
      const float wantAngle = leader ? glm::radians(0.3f * lp.angleVar * std::fabs(cr.symmetric()))
                                     : glm::radians(lp.angle + lp.angleVar * cr.symmetric()) + 0.5f * amp * tc.noise(uc, 37.1f);
      c.phi0 = std::clamp(wantAngle, 0.0f, maxBranchAngle(c.baseDiameter / motherHere));
      c.theta0 = std::fmod(rollStart + static_cast<float>(k) * glm::radians(lp.rollStep) +
                           glm::radians(lp.rollVar) * cr.symmetric() + kTwoPi, kTwoPi);
      c.joint = std::fabs(std::sin(c.phi0)) < 0.25f ? JointKind::Leader : JointKind::Paper;

      const glm::mat3 rest = restWorld[i] * centerlineRotation(mother, c.offset) * rotationZ(c.theta0) * rotationY(c.phi0);
      const float wantCurvature = glm::radians(lp.curvature) * (1.0f + amp * tc.noise(uc, 51.7f));
      c.curvature = limitBend(wantCurvature, c.length, rest, c.bendAzimuth, cr);
      c.wobble = sp.wobble * c.length;
      c.noisePhase = cr.uniform(0.0f, 256.0f);

      out.branches.push_back(c);
      restWorld.push_back(rest);
      noiseCoord.push_back(uc);
    }
  }

  // The leaves: counted first, so that the array is allocated once at its size (growing it as it fills copied
  // it over and over, and touched twice the pages), then written branch after branch.
  size_t leafCount = 0;
  for (Branch& b : out.branches) {
    b.leafCount = bearsLeaves(b) ? leafCountOf(tc, b) : 0;
    leafCount += b.leafCount;
  }
  if (!leafArray) {
    // The branches' first leaves as the array would number them, and the array's first leaf.
    uint32_t first = 0;
    for (size_t i = 0; i < out.branches.size(); ++i) {
      Branch& b = out.branches[i];
      b.firstLeaf = first;
      if (first == 0 && b.leafCount > 0) {
        Rng rng = leafStream(tc.seed, b);
        out.leaves.push_back(makeLeaf(sp, b, static_cast<BranchIndex>(i), 0, b.leafCount, rng));
      }
      first += b.leafCount;
    }
    return;
  }
  out.leaves.reserve(leafCount);
  for (size_t i = 0; i < out.branches.size(); ++i) {
    addLeaves(tc, out.branches[i], static_cast<BranchIndex>(i), out.leaves);
  }
}

}  // namespace

void generateSkeleton(const SpeciesParams& sp, uint32_t seed, Skeleton& out) { generate(sp, seed, out, true); }

void generateWithoutLeafArray(const SpeciesParams& species, uint32_t seed, Skeleton& out) {
  generate(species, seed, out, false);
}

float leafAreas(const SpeciesParams& species, uint32_t seed, const Skeleton& s, std::vector<float>& area) {
  // Each leaf's length alone, its stream skipped over the other draws: what makeLeaf gives it, bit for bit.
  const uint64_t treeSeed = deriveSeed(kTreeSalt, seed);
  area.assign(s.branches.size(), 0.0f);
  float reach = 0;
  for (size_t i = 0; i < s.branches.size(); ++i) {
    const Branch& b = s.branches[i];
    Rng rng = leafStream(treeSeed, b);
    float sum = 0;
    for (uint32_t j = 0; j < b.leafCount; ++j) {
      rng.discard(kSizeDraw);
      const float size = leafSizeDraw(species, rng);
      const float width = size * species.leafAspect;
      rng.discard(kLeafDraws - kSizeDraw - 1);
      sum += leafArea(size, width);
      reach = std::max(reach, size + width);
    }
    area[i] = sum;
  }
  return reach;
}

void generateLeaves(const SpeciesParams& sp, uint32_t seed, const Skeleton& s, std::vector<Leaf>& out) {
  // The last loop of generateSkeleton on copies of the branches (addLeaves reads a branch's id, length and leaf
  // count, and writes its first leaf, which the skeleton already holds).
  out.clear();
  const uint64_t treeSeed = deriveSeed(kTreeSalt, seed);
  const TreeContext tc{sp, treeSeed, static_cast<float>(treeSeed >> 40) * (1.0f / 65536.0f)};
  size_t count = 0;
  for (const Branch& b : s.branches) count += b.leafCount;
  out.reserve(count);
  for (size_t i = 0; i < s.branches.size(); ++i) {
    Branch b = s.branches[i];
    addLeaves(tc, b, static_cast<BranchIndex>(i), out);
  }
}

BranchLeafGenerator::BranchLeafGenerator(const SpeciesParams& species, uint32_t seed, const Skeleton& s,
                                         BranchIndex branch)
    : species_(species), branch_(s.branches[branch]), index_(branch),
      stream_(leafStream(deriveSeed(kTreeSalt, seed), s.branches[branch])) {}

Leaf BranchLeafGenerator::operator()(uint32_t j) const {
  Rng rng = stream_;
  rng.discard(kLeafDraws * j);  // SplitMix64 skips ahead in one step: leaf j without drawing leaves 0..j-1
  return makeLeaf(species_, branch_, index_, j, branch_.leafCount, rng);
}

Skeleton generateSkeleton(const SpeciesParams& species, uint32_t seed) {
  Skeleton s;
  generateSkeleton(species, seed, s);
  return s;
}

uint64_t hashSkeleton(const Skeleton& s) {
  Hasher h;
  h.value(s.barkColor);
  h.value(s.levels);
  h.value(s.leafDroop);
  for (const Branch& b : s.branches) {
    h.value(b.id); h.value(b.parent); h.value(b.firstChild); h.value(b.childCount);
    h.value(b.firstLeaf); h.value(b.leafCount); h.value(b.depth); h.value(b.joint);
    h.value(b.offset); h.value(b.theta0); h.value(b.phi0); h.value(b.length);
    h.value(b.baseDiameter); h.value(b.tipDiameter); h.value(b.curvature);
    h.value(b.bendAzimuth); h.value(b.wobble); h.value(b.noisePhase);
  }
  for (const Leaf& l : s.leaves) {
    h.value(l.branch); h.value(l.along); h.value(l.azimuth); h.value(l.pitch);
    h.value(l.size); h.value(l.width); h.value(l.color);
  }
  return h.digest();
}

}  // namespace seedwood::core
