// docs/model.md §7 E3 (physics on a single tree), the integrators' stability (§5.9) and the physical store (§5.1).
#include <cmath>
#include <cstdio>
#include <numbers>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "animation/physical_store.h"
#include "animation/animate_tree.h"
#include "forest/forest.h"
#include "test_species.h"

namespace seedwood::core {
namespace {

/// One tree at the origin; a wind disk that arrives at t = 1 s and leaves at t = 1 + gust s.
ForestDesc gustForest(AnimationMode mode, glm::vec3 force, float gust) {
  ForestDesc d;
  d.species.push_back(SpeciesEntry{"t", "", test::modelTree()});
  d.trees.push_back(TreeInstance{0, 1, Transform{}});
  WindPrimitive w;
  w.radius = 20;
  w.force = force;
  w.pulsation = std::numbers::pi_v<float>;
  w.edgeSoftness = 0.25f;
  w.trajectory.keys = {TrajectoryKey{0, {500, 0}}, TrajectoryKey{0.999f, {500, 0}}, TrajectoryKey{1, {0, 0}},
                       TrajectoryKey{1 + gust, {0, 0}}, TrajectoryKey{1.001f + gust, {-500, 0}}};
  d.winds.push_back(w);
  d.animationMode = mode;
  d.camera.distance = 10;
  return d;
}

float maxDeviation(const Forest& f, TreeId t) {
  const Skeleton& s = f.skeleton(t);
  const Pose& p = f.pose(t);
  float m = 0;
  for (size_t i = 0; i < s.branches.size(); ++i) {
    const float a = std::fabs(p.theta[i] - restTheta(s.branches[i]));
    const float b = std::fabs(p.phi[i] - s.branches[i].phi0);
    if (!std::isfinite(a) || !std::isfinite(b)) return INFINITY;
    m = std::max(m, std::max(a, b));
  }
  return m;
}

struct Decay {
  std::vector<float> windowPeaks;  // 2.5 s windows after the gust
  double belowFrom = -1;           // time after which the deviation stays below 1e-3 rad
  float peak = 0;
};

Decay runGust(AnimationMode mode, Integrator integ, double step, float beta, glm::vec3 force, double duration) {
  ForestSettings settings;
  settings.physicalDepth = kDepthCount;
  settings.params.integrator = integ;
  settings.params.physicsStep = step;
  const float gust = 4;
  ForestDesc desc = gustForest(mode, force, gust);
  desc.species[0].params.physics.dampingTime = beta;  // β is the species' (SpeciesPhysics)
  Forest f(desc, settings);
  const double dt = 1.0 / 60.0;
  Decay out;
  float window = 0;
  double windowStart = 1 + gust;
  for (int k = 0; k * dt <= duration; ++k) {
    const double t = k * dt;
    f.update(t, k == 0 ? 0.0 : dt, unculledView(f.desc().camera));
    const float d = maxDeviation(f, TreeId{0});
    out.peak = std::max(out.peak, d);
    if (!std::isfinite(d) || d > 50) {
      out.peak = INFINITY;
      return out;
    }
    if (t >= 1 + gust) {
      window = std::max(window, d);
      if (t - windowStart >= 2.5) {
        out.windowPeaks.push_back(window);
        window = 0;
        windowStart = t;
      }
      if (d >= 1e-3f) out.belowFrom = -1;
      else if (out.belowFrom < 0) out.belowFrom = t;
    }
  }
  return out;
}

}  // namespace

TEST(Physics, FullyPhysicalTreeReturnsToRestAfterAGust) {
  for (Integrator integ : {Integrator::Paper, Integrator::Symplectic, Integrator::Implicit}) {
    const Decay d = runGust(AnimationMode::Faithful, integ, 1.0 / 120.0, 0.08f, {0.5f, 0, 0}, 40.0);
    std::string peaks;
    for (float p : d.windowPeaks) peaks += std::to_string(p) + " ";
    std::printf("integrator %d: peak %.4f, window peaks %s; below 1e-3 from t = %.2f s (gust ended at 5 s)\n",
                static_cast<int>(integ), d.peak, peaks.c_str(), d.belowFrom);
    ASSERT_TRUE(std::isfinite(d.peak));
    ASSERT_GE(d.windowPeaks.size(), 8u);
    for (size_t k = 1; k < d.windowPeaks.size(); ++k) {
      if (d.windowPeaks[k - 1] > 1e-5f) {
        EXPECT_LT(d.windowPeaks[k], d.windowPeaks[k - 1]) << "window " << k;
      }
    }
    ASSERT_GT(d.belowFrom, 0.0);
    EXPECT_LT(d.belowFrom - 5.0, 30.0);
  }
}

TEST(Physics, DefaultModeTreeReturnsToRestAfterAGust) {
  const Decay d = runGust(AnimationMode::Default, Integrator::Implicit, 1.0 / 120.0, 0.08f, {0.825f, 0, 0}, 40.0);
  std::printf("default mode: peak %.4f; below 1e-3 from t = %.2f s\n", d.peak, d.belowFrom);
  ASSERT_GT(d.belowFrom, 0.0);
  EXPECT_LT(d.belowFrom - 5.0, 30.0);
}

// The paper's remark (§4.2: "divergence would eventually occur if joint damping were not applied"): explicit
// Euler without damping has no stable step. The raw integrator shows it (the deflection grows without
// bound); the runtime knows it from the step plan and runs such a tree with the implicit integrator instead,
// saying so (TreeAnimation::fallbacks), so the run stays finite and decays.
TEST(Physics, PaperEulerWithoutDampingDivergesAndTheRuntimeFallsBack) {
  ForestSettings settings;
  settings.physicalDepth = kDepthCount;
  settings.params.integrator = Integrator::Paper;
  settings.params.physicsStep = 1.0 / 60.0;
  settings.params.dampingTime = 0;  // for the step plan below
  ForestDesc desc = gustForest(AnimationMode::Faithful, {0.5f, 0, 0}, 4);
  desc.species[0].params.physics.dampingTime = 0;  // the forest's trees take β from their species
  Forest f(desc, settings);
  const Skeleton& s = f.skeleton(TreeId{0});
  const size_t n = s.branches.size();

  // The step plan: no explicit Euler step is stable without damping; symplectic and implicit have one.
  std::vector<uint8_t> physical(n, 1);
  std::vector<float> scratch(n);
  const JointSpectrum spectrum = jointSpectrum(s, physical, 1.0f, settings.params, Pull{}, scratch);
  EXPECT_EQ(stableStep(spectrum, Integrator::Paper), 0.0);
  EXPECT_GT(stableStep(spectrum, Integrator::Symplectic), 0.0);
  EXPECT_GT(stableStep(spectrum, Integrator::Implicit), stableStep(spectrum, Integrator::Symplectic));
  EXPECT_TRUE(planStep(spectrum, settings.params.physicsStep, settings.params).fellBack);

  // The raw integrator from a 0.02 rad deflection, without the joint limit: the largest deviation grows
  // without bound (with it, it would stop at the limit).
  AnimationParams raw = settings.params;
  raw.jointLimit = INFINITY;
  raw.faithfulLimit = INFINITY;
  ProceduralRest rest;
  buildProceduralRest(s, BranchFrame{}, 1.0f, settings.params, rest);
  InsertionCache insertions;
  cacheInsertions(s, insertions);
  std::vector<JointMotion> procedural(n);
  std::vector<JointState> joints(n);
  for (size_t i = 0; i < n; ++i) joints[i] = JointState{{restTheta(s.branches[i]) + 0.02f, s.branches[i].phi0}, {0, 0}};
  PhysicsInput in;
  in.skeleton = &s;
  in.rest = &rest;
  in.insertions = &insertions;
  in.params = &raw;
  in.mode = AnimationMode::Faithful;
  in.dt = static_cast<float>(settings.params.physicsStep);
  in.physical = physical;
  in.procedural = procedural;
  PhysicsScratch ps;
  float early = 0, late = 0;
  for (int k = 0; k < 240; ++k) {
    stepPhysics(in, joints, ps);
    for (size_t i = 0; i < n; ++i) {
      const float dev = std::fabs(joints[i].angle[0] - restTheta(s.branches[i]));
      (k < 60 ? early : late) = std::max(k < 60 ? early : late, std::isfinite(dev) ? dev : INFINITY);
    }
  }
  std::printf("raw explicit Euler, beta = 0: largest deviation %.3g rad in the first second, %.3g rad in the next three\n",
              early, late);
  EXPECT_GT(late, 5 * early);

  // The runtime: the same tree and gust stay finite and bounded, on the implicit integrator.
  float peak = 0;
  const double dt = 1.0 / 60.0;
  for (int k = 0; k * dt <= 20.0; ++k) {
    f.update(k * dt, k == 0 ? 0.0 : dt, unculledView(f.desc().camera));
    peak = std::max(peak, maxDeviation(f, TreeId{0}));
  }
  std::printf("runtime, beta = 0: peak %.4f rad, %u fallback frames\n", peak, f.animation(TreeId{0}).fallbacks);
  EXPECT_TRUE(std::isfinite(peak));
  EXPECT_LT(peak, 1.0f);
  EXPECT_GT(f.animation(TreeId{0}).fallbacks, 0u);
  EXPECT_EQ(f.animation(TreeId{0}).resets, 0u);
}

TEST(Physics, ImplicitIntegratorIsStableAtOneFifteenth) {
  for (float beta : {0.0f, 0.08f}) {
    const Decay d = runGust(AnimationMode::Faithful, Integrator::Implicit, 1.0 / 15.0, beta, {0.5f, 0, 0}, 20.0);
    std::printf("implicit 1/15 beta %.2f: peak %.4f\n", beta, d.peak);
    EXPECT_TRUE(std::isfinite(d.peak));
    EXPECT_LT(d.peak, 1.0f);
  }
}

TEST(PhysicalStore, CountsSavesRestoresAndEmpties) {
  PhysicalStore store;
  store.set({2, 0x101}, {1, 2, 3, 4});
  store.set({1, 0x1}, {5, 6, 7, 8});
  store.set({2, 0x1}, {9, 9, 9, 9});
  EXPECT_EQ(store.size(), 3u);
  EXPECT_EQ(store.countTree(2), 2u);
  ASSERT_NE(store.find({2, 0x101}), nullptr);
  EXPECT_EQ(store.find({2, 0x101})->secondRate, 4.0f);
  EXPECT_EQ(store.find({3, 0x1}), nullptr);
  const std::vector<PhysicalEntry> saved = store.entries();
  EXPECT_TRUE(store.erase({1, 0x1}));
  EXPECT_FALSE(store.erase({1, 0x1}));
  store.eraseTree(2);
  EXPECT_EQ(store.size(), 0u);
  store.restore(saved);
  EXPECT_EQ(store.entries(), saved);
  EXPECT_EQ(store.treeRange(2)[0].key.branch, 0x1u);  // sorted by branch id within a tree
  store.clear();
  EXPECT_EQ(store.size(), 0u);
}

}  // namespace seedwood::core

#include "io/load_scene.h"

namespace seedwood::core {

// Issue reproductions: the grove with the symplectic or the paper integrator at physical depth 2 went NaN
// within 30 s; a 1e6 N pull wound a branch 218-299 rad; a 1e-15 scale tree went NaN without a grab; a 0.5 s
// hitch. Now: finite, no internal reset, angles within the stated bounds (joint limit 1.5 rad about the
// procedural motion, itself within the 0.5 rad soft clamp of rest), and the grabs hand back.
TEST(Physics, IssueReproductionsStayFiniteAndBounded) {
  const std::string dir = std::string(SEEDWOOD_SOURCE_DIR) + "/presets/";
  auto grove = loadSceneFile(dir + "forests/grove.json");
  ASSERT_TRUE(grove);
  for (Integrator integ : {Integrator::Paper, Integrator::Symplectic, Integrator::Implicit}) {
    ForestSettings settings;
    settings.physicalDepth = 2;
    settings.params.integrator = integ;
    Forest f(grove.value().forest, settings);
    float worst = 0;
    uint32_t substeps = 1;
    for (int k = 0; k <= 600; ++k) {
      const double dt = k == 300 ? 0.5 : 0.05;  // one 0.5 s hitch
      f.update(k * 0.05 + (k >= 300 ? 0.45 : 0.0), k == 0 ? 0.0 : dt, unculledView(f.desc().camera));
      if (k == 100) f.pull(TreeId{3}, 2, {1e6f, 0, 0});
      if (k == 200) f.release();
      for (uint32_t t = 0; t < f.treeCount(); ++t) {
        worst = std::max(worst, maxDeviation(f, TreeId{t}));
        substeps = std::max(substeps, f.animation(TreeId{t}).substeps);
        ASSERT_EQ(f.animation(TreeId{t}).resets, 0u) << "tree " << t << " frame " << k;
      }
    }
    std::printf("grove, integrator %d, physical depth 2, 1e6 N pull, 0.5 s hitch: largest deviation %.3f rad, up to %u "
                "substeps\n", static_cast<int>(integ), worst, substeps);
    EXPECT_TRUE(std::isfinite(worst));
    EXPECT_LE(worst, f.settings().params.jointLimit + f.settings().params.softClamp + 1e-3f);
  }
  for (float scale : {1e-15f, 1e-6f, 100.0f}) {
    ForestDesc d = gustForest(AnimationMode::Default, {0.825f, 0, 0}, 4);
    d.trees[0].transform.scale = scale;
    Forest f(d);
    float worst = 0;
    for (int k = 0; k <= 240; ++k) {
      f.update(k / 30.0, k == 0 ? 0.0 : 1 / 30.0, unculledView(f.desc().camera));
      if (k == 30) f.pull(TreeId{0}, 3, {0, 0, 1e6f});
      if (k == 90) f.release();
      worst = std::max(worst, maxDeviation(f, TreeId{0}));
    }
    std::printf("scale %g: largest deviation %.3g rad\n", scale, worst);
    EXPECT_TRUE(std::isfinite(worst)) << scale;
    // At 1e-15 (far below the loader's range) a branch's mass underflows to 0 in float: its state cannot be
    // integrated and restarts from the procedural motion each step (counted), never leaving core non-finite.
    if (scale >= 1e-6f) {
      EXPECT_EQ(f.animation(TreeId{0}).resets, 0u) << scale;
    }
    EXPECT_EQ(f.physicalStore().size(), 0u) << scale;
  }
}

}  // namespace seedwood::core
