// Property tests of the physical animation (issue: "every grab hands back, physics never leaves the
// finite"): thousands of deterministic random scenarios (own PRNG), each one tree of a random species
// within the table's ranges, random wind up to the loader's caps, a random grab (branch, constant force
// up to the CLI cap or a cursor spring, time), frame step, integrator and mode, with one 0.5 s hitch.
// Every frame: no non-finite angle, no internal reset, angles within the stated bounds, records within
// what the grab needs. After release + settle + blend (+ two frames): the store is empty. And a long
// session: 10 simulated minutes of play on the 256-tree forest with a grab every few seconds.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "animation/species_response.h"
#include "animation/animate_tree.h"
#include "animation/physical_store.h"
#include "forest/forest.h"
#include "io/load_scene.h"
#include "math/rng.h"
#include "species/validate_species.h"

namespace seedwood::core {
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr int kScenarios = 150;  // the same scenarios, fewer of them under the sanitizers
constexpr bool kSanitized = true;
#else
constexpr int kScenarios = 1500;
constexpr bool kSanitized = false;
#endif

float logUniform(Rng& r, float lo, float hi) { return lo * std::pow(hi / lo, r.uniform()); }

/// A random species within the table's ranges, small enough to simulate quickly (at most 150 branches).
SpeciesParams randomSpecies(Rng& r) {
  for (;;) {
    SpeciesParams s;
    s.trunkLength = logUniform(r, 0.1f, 60.0f);
    s.trunkDiameter = logUniform(r, 0.005f, 4.0f);
    s.taper = r.uniform(0.05f, 1.0f);
    s.trunkCurvature = r.uniform(0.0f, 30.0f);
    s.noiseAmplitude = r.uniform();
    s.noiseFrequency = r.uniform(0.0f, 10.0f);
    s.levels = 1 + static_cast<int>(r.below(3));
    for (int l = 0; l < s.levels; ++l) {
      LevelParams& p = s.level[l];
      p.children = static_cast<float>(1 + r.below(5));
      p.childrenVar = r.uniform(0.0f, 1.0f);
      p.insertMin = r.uniform(0.0f, 0.9f);
      p.insertMax = r.uniform(p.insertMin, 1.0f);
      p.lengthRatio = logUniform(r, 0.01f, 2.0f);
      p.lengthFalloff = r.uniform();
      p.radiusRatio = r.uniform(0.05f, 1.0f);
      p.angle = r.uniform(0.0f, 180.0f);
      p.angleVar = r.uniform(0.0f, 90.0f);
      p.rollStep = r.uniform(0.0f, 360.0f);
      p.rollVar = r.uniform(0.0f, 180.0f);
      p.curvature = r.uniform(-90.0f, 90.0f);
      p.leader = r.below(2) == 1;
    }
    s.leavesPerBranch = static_cast<float>(r.below(20));
    s.leafSize = logUniform(r, 0.005f, 2.0f);
    if (validateSpecies(s).empty() && estimateMaxCounts(s).branches <= 150) return s;
  }
}

struct Scenario {
  ForestDesc desc;
  ForestSettings settings;
  BranchIndex branch = 0;
  bool spring = false;
  glm::vec3 force{0.0f};  // constant pull, or the cursor offset of a spring grab
  double grabStart = 0, grabEnd = 0, dt = 1.0 / 60.0;
  long hitchFrame = -1;
};

Scenario randomScenario(uint64_t seed) {
  Rng r(seed);
  Scenario sc;
  sc.desc.species.push_back(SpeciesEntry{"random", "", randomSpecies(r)});
  Transform tr;
  tr.scale = logUniform(r, 0.01f, 100.0f);
  sc.desc.trees.push_back(TreeInstance{0, static_cast<uint32_t>(r.next() & 0xFFFF), tr});
  sc.desc.animationMode = r.below(2) == 0 ? AnimationMode::Default : AnimationMode::Faithful;
  if (r.below(4) != 0) {  // three scenarios in four have wind, up to the loader's caps
    WindPrimitive w;
    w.radius = 1000;
    const float magnitude = logUniform(r, 1e-3f, 1e5f);
    w.force = magnitude * glm::normalize(glm::vec3(r.symmetric(), r.symmetric(), 0.3f * r.symmetric()));
    w.pulsation = logUniform(r, 0.05f, 100.0f);
    w.mean = r.uniform(-2.0f, 2.0f);
    w.turbulence = r.uniform();
    sc.desc.winds.push_back(w);
  }
  sc.desc.camera.distance = 10;
  sc.settings.params.integrator = static_cast<Integrator>(r.below(3));
  sc.desc.species[0].params.physics.settleTime = r.uniform(0.0f, 3.0f);  // the species' times (SpeciesPhysics)
  sc.desc.species[0].params.physics.blendTime = r.uniform(0.1f, 2.0f);
  sc.spring = r.below(3) == 0;
  const glm::vec3 dir = glm::normalize(glm::vec3(r.symmetric(), r.symmetric(), r.symmetric()) + glm::vec3(0, 0, 1e-3f));
  sc.force = sc.spring ? logUniform(r, 0.01f, 100.0f) * tr.scale * dir : logUniform(r, 1e-2f, 1e6f) * dir;
  sc.grabStart = r.uniform(0.0f, 1.0f);
  sc.grabEnd = sc.grabStart + r.uniform(0.1f, 2.0f);
  sc.dt = logUniform(r, 1.0f / 240.0f, 0.1f);
  sc.hitchFrame = static_cast<long>(r.below(static_cast<uint32_t>(sc.grabEnd / sc.dt) + 40));
  sc.branch = static_cast<BranchIndex>(r.next() >> 40);  // reduced modulo the branch count once built
  return sc;
}

struct Outcome {
  bool finite = true;
  float worstAngle = 0;      // largest |θ − θ0| over the frames (default mode), rad
  float worstPhysical = 0;   // largest |θ̄ − θ0| of a record (faithful mode), rad
  uint32_t resets = 0, fallbacks = 0, maxSubsteps = 1;
  size_t excessRecords = 0;  // records beyond what the grab needs, summed over frames
  double handBack = -1;      // s from release to an empty store
  double bound = 0;          // settle + blend + two of the largest frame steps
};

Outcome run(const Scenario& sc) {
  Forest f(sc.desc, sc.settings);
  const TreeId tree{0};
  const Skeleton& s = f.skeleton(tree);
  Outcome out;
  if (s.branches.empty()) return out;
  const BranchIndex g = static_cast<BranchIndex>(sc.branch % s.branches.size());
  const int grabDepth = s.branches[g].depth;
  size_t need = 0;  // records the grab needs: every branch of depth ≤ δ_g
  for (const Branch& b : s.branches) need += b.depth <= grabDepth ? 1 : 0;
  const AnimationParams p = speciesAnimationParams(sc.settings.params, sc.desc.species[0].params.physics);
  bool held = false;
  double t = 0, release = -1, largestStep = sc.dt;
  for (long k = 0; k < 200000; ++k) {
    const double step = k == 0 ? 0.0 : (k == sc.hitchFrame ? 0.5 : sc.dt);
    t += step;
    largestStep = std::max(largestStep, step);
    if (!held && release < 0 && t >= sc.grabStart) {
      if (sc.spring) {
        const BranchFrame& fr = f.frames(tree)[g];
        f.grab(tree, g, fr.origin + sc.force);
      } else {
        f.pull(tree, g, sc.force);
      }
      held = true;
    } else if (held && t >= sc.grabEnd) {
      f.release();
      held = false;
      release = t;
    }
    f.update(t, step, unculledView(f.desc().camera));
    const Pose& pose = f.pose(tree);
    for (size_t i = 0; i < s.branches.size(); ++i) {
      const float a = std::fabs(pose.theta[i] - restTheta(s.branches[i]));
      const float b = std::fabs(pose.phi[i] - s.branches[i].phi0);
      if (!std::isfinite(a) || !std::isfinite(b)) out.finite = false;
      if (sc.desc.animationMode == AnimationMode::Default) out.worstAngle = std::max(out.worstAngle, std::max(a, b));
    }
    for (const PhysicalEntry& e : f.physicalStore().entries()) {
      for (size_t i = 0; i < s.branches.size(); ++i) {
        if (s.branches[i].id != e.key.branch) continue;
        const float a = std::fabs(e.record.first - restTheta(s.branches[i]));
        const float b = std::fabs(e.record.second - s.branches[i].phi0);
        if (!std::isfinite(a) || !std::isfinite(b) || !std::isfinite(e.record.firstRate) ||
            !std::isfinite(e.record.secondRate)) {
          out.finite = false;
        }
        if (sc.desc.animationMode == AnimationMode::Faithful) out.worstPhysical = std::max(out.worstPhysical, std::max(a, b));
      }
    }
    out.maxSubsteps = std::max(out.maxSubsteps, f.animation(tree).substeps);
    const size_t records = f.physicalStore().size();
    const bool grabbed = f.animation(tree).grab != GrabPhase::None;
    out.excessRecords += records > (grabbed ? need : 0) ? records - (grabbed ? need : 0) : 0;
    if (release >= 0 && !grabbed && records == 0) {
      out.handBack = t - release;
      break;
    }
    if (release >= 0 && t - release > 2 * (p.settleTime + p.blendTime) + 2.0) break;
  }
  out.bound = p.settleTime + p.blendTime + 2 * largestStep;
  out.resets = f.animation(tree).resets;
  out.fallbacks = f.animation(tree).fallbacks;
  return out;
}

}  // namespace

TEST(PhysicsProperty, EveryScenarioStaysFiniteBoundedAndHandsBackInTime) {
  int failures = 0, fellBack = 0, subdivided = 0, springs = 0, windy = 0;
  uint32_t maxSubsteps = 1;
  double worstHandBack = 0;
  float worstDefault = 0, worstFaithful = 0;
  for (int i = 0; i < kScenarios; ++i) {
    const Scenario sc = randomScenario(0x5EED0000u + static_cast<uint64_t>(i));
    const Outcome o = run(sc);
    springs += sc.spring ? 1 : 0;
    windy += sc.desc.winds.empty() ? 0 : 1;
    fellBack += o.fallbacks > 0 ? 1 : 0;
    subdivided += o.maxSubsteps > 1 ? 1 : 0;
    maxSubsteps = std::max(maxSubsteps, o.maxSubsteps);
    worstDefault = std::max(worstDefault, o.worstAngle);
    worstFaithful = std::max(worstFaithful, o.worstPhysical);
    worstHandBack = std::max(worstHandBack, o.handBack / o.bound);
    const AnimationParams& p = sc.settings.params;
    const bool ok = o.finite && o.resets == 0 && o.excessRecords == 0 && o.handBack >= 0 && o.handBack <= o.bound &&
                    o.worstAngle <= p.jointLimit + p.softClamp + 1e-3f && o.worstPhysical <= p.faithfulLimit + 1e-3f;
    if (!ok && ++failures <= 25) {
      ADD_FAILURE() << "scenario " << i << ": finite " << o.finite << ", resets " << o.resets << ", excess records "
                    << o.excessRecords << ", hand-back " << o.handBack << " s (bound " << o.bound << "), worst angle "
                    << o.worstAngle << ", worst physical " << o.worstPhysical << "; mode "
                    << static_cast<int>(sc.desc.animationMode) << " integrator " << static_cast<int>(p.integrator)
                    << " scale " << sc.desc.trees[0].transform.scale << " spring " << sc.spring << " dt " << sc.dt;
    }
  }
  std::printf("%d scenarios (%d with wind, %d spring grabs): %d failed; %d subdivided (up to %u substeps), %d fell back "
              "to implicit; largest |angle - rest| %.3f rad (default mode), %.3f rad (faithful records); hand-back "
              "at most %.3f of its bound\n",
              kScenarios, windy, springs, failures, subdivided, maxSubsteps, fellBack, worstDefault, worstFaithful,
              worstHandBack);
  EXPECT_EQ(failures, 0);
}

}  // namespace seedwood::core

namespace seedwood::core {

// A long session: 10 simulated minutes of play on the 256-tree forest in its wind, a grab every 2-5 s on a
// random branch of a random tree (constant pulls up to 1e4 N and cursor springs), each held 0.3-2 s. Along
// the way the records never exceed what the held or settling trees need; at the end the store is empty, no
// physics step runs, and the forest animates exactly (bit for bit, same joint count) as a fresh one.
TEST(PhysicsProperty, TenMinutesOfPlayOnTheForestEndAsItStarted) {
  auto scene = loadSceneFile(std::string(SEEDWOOD_SOURCE_DIR) + "/presets/forests/forest256.json");
  ASSERT_TRUE(scene);
  const ForestDesc& desc = scene.value().forest;
  Forest f(desc);
  const double dt = kSanitized ? 0.5 : 0.2, duration = 600;
  const AnimationParams& p = f.settings().params;
  Rng r(0x10A1u);
  f.update(0, 0, unculledView(desc.camera));
  const uint64_t stepsAtStart = f.physicsSteps();
  const size_t recordsAtStart = f.physicalStore().size();
  double nextGrab = r.uniform(2.0f, 5.0f), releaseAt = -1, lastRelease = 0;
  size_t grabs = 0, peakRecords = 0;
  uint64_t peakSteps = 0;
  long k = 1;
  for (; k * dt <= duration; ++k) {
    const double t = k * dt;
    if (releaseAt >= 0 && t >= releaseAt) {
      f.release();
      releaseAt = -1;
      lastRelease = t;
    }
    if (t >= nextGrab && t < duration - 10) {
      const TreeId tree{r.below(static_cast<uint32_t>(f.treeCount()))};
      const Skeleton& s = f.skeleton(tree);
      const BranchIndex b = r.below(static_cast<uint32_t>(s.branches.size()));
      const glm::vec3 dir = glm::normalize(glm::vec3(r.symmetric(), r.symmetric(), r.symmetric() + 1e-3f));
      if (r.below(2) == 0) {
        ASSERT_TRUE(f.pull(tree, b, logUniform(r, 1.0f, 1e4f) * dir));
      } else {
        ASSERT_TRUE(f.grab(tree, b, f.frames(tree)[b].origin + r.uniform(0.2f, 3.0f) * dir));
      }
      ++grabs;
      releaseAt = t + r.uniform(0.3f, 2.0f);
      nextGrab = t + r.uniform(2.0f, 5.0f);
    }
    f.update(t, dt, unculledView(desc.camera));
    size_t need = 0;
    for (uint32_t i = 0; i < f.treeCount(); ++i) {
      const TreeAnimation& a = f.animation(TreeId{i});
      ASSERT_EQ(a.resets, 0u);
      if (a.grab == GrabPhase::None) continue;
      const int depth = f.skeleton(TreeId{i}).branches[a.pull.branch].depth;
      for (const Branch& b : f.skeleton(TreeId{i}).branches) need += b.depth <= depth ? 1 : 0;
    }
    ASSERT_LE(f.physicalStore().size(), need) << "t = " << t;
    peakRecords = std::max(peakRecords, f.physicalStore().size());
    peakSteps = std::max(peakSteps, f.physicsSteps());
  }
  const double end = (k - 1) * dt;
  std::printf("%zu grabs over %.0f s: peak %zu records, peak %llu physics steps per frame; at the end (%.1f s after the "
              "last release) %zu records, %llu steps per frame (at the start %zu, %llu)\n",
              grabs, duration, peakRecords, static_cast<unsigned long long>(peakSteps), end - lastRelease,
              f.physicalStore().size(), static_cast<unsigned long long>(f.physicsSteps()), recordsAtStart,
              static_cast<unsigned long long>(stepsAtStart));
  EXPECT_GT(grabs, 100u);
  EXPECT_GT(end - lastRelease, p.settleTime + p.blendTime + 2 * dt);
  EXPECT_EQ(f.physicalStore().size(), recordsAtStart);
  EXPECT_EQ(f.physicsSteps(), stepsAtStart);
  Forest fresh(desc);
  fresh.update(end, 0, unculledView(desc.camera));
  f.update(end + dt, dt, unculledView(desc.camera));
  fresh.update(end + dt, dt, unculledView(desc.camera));
  EXPECT_EQ(f.evaluatedJoints(), fresh.evaluatedJoints());
  for (uint32_t i = 0; i < f.treeCount(); ++i) {
    ASSERT_EQ(f.pose(TreeId{i}), fresh.pose(TreeId{i})) << "tree " << i;
    EXPECT_EQ(f.animation(TreeId{i}).grab, GrabPhase::None);
  }
}

}  // namespace seedwood::core

namespace seedwood::core {

// A tree built in code at a scale far below the loader's range (which files cannot reach, kMinTreeScale):
// its masses would underflow to zero and every physical joint went non-finite and was reset each step. The
// physics floors a branch's length and diameter (kMinPhysicalLength, kMinPhysicalDiameter), so such a tree
// stays finite, is never reset, and hands back in time like any other.
TEST(PhysicsProperty, ATreeFarBelowTheFileScaleRangeStaysFiniteWithoutResets) {
  for (const float tiny : {1e-15f, 1e-30f}) {
    for (int i = 0; i < 24; ++i) {
      Scenario sc = randomScenario(0x71470000u + static_cast<uint64_t>(i));
      float& scale = sc.desc.trees[0].transform.scale;
      if (sc.spring) sc.force *= tiny / scale;
      scale = tiny;
      const Outcome o = run(sc);
      const AnimationParams& p = sc.settings.params;
      EXPECT_TRUE(o.finite) << "scale " << tiny << " scenario " << i;
      EXPECT_EQ(o.resets, 0u) << "scale " << tiny << " scenario " << i;
      EXPECT_GE(o.handBack, 0) << "scale " << tiny << " scenario " << i;
      EXPECT_LE(o.handBack, o.bound) << "scale " << tiny << " scenario " << i;
      EXPECT_LE(o.worstAngle, p.jointLimit + p.softClamp + 1e-3f) << "scale " << tiny << " scenario " << i;
    }
  }
}

}  // namespace seedwood::core
