#include <bit>
#include <cmath>
#include <cstring>
#include <set>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "animation/procedural_response.h"
#include "lod/tree_bounds.h"
#include "mesh/build_mesh.h"
#include "skeleton/centerline.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/generate_leaves.h"
#include "skeleton/generate_skeleton.h"
#include "test_species.h"

namespace seedwood::core {
namespace {

float motherDiameterAt(const Branch& m, float h) {
  return m.baseDiameter + (m.tipDiameter - m.baseDiameter) * (h / m.length);
}

}  // namespace

TEST(Skeleton, SameSeedGivesBitIdenticalSkeleton) {
  const SpeciesParams sp = test::naturalSpecies();
  EXPECT_EQ(hashSkeleton(generateSkeleton(sp, 7)), hashSkeleton(generateSkeleton(sp, 7)));
  Skeleton reused = generateSkeleton(sp, 99);
  generateSkeleton(sp, 7, reused);  // reusing a buffer must not leak state
  EXPECT_EQ(hashSkeleton(reused), hashSkeleton(generateSkeleton(sp, 7)));
}

TEST(Skeleton, LeavesRegeneratedFromTheBranchesAreTheGeneratorsBitForBit) {
  // A memory-bounded forest drops a tree's Leaf array and regenerates it from the branches alone.
  size_t compared = 0;
  for (const SpeciesParams& sp : {test::regularSpecies(), test::naturalSpecies(), test::modelTree()}) {
    for (uint32_t seed : {1u, 7u, 123456u}) {
      const Skeleton s = generateSkeleton(sp, seed);
      std::vector<Leaf> leaves{Leaf{}};  // cleared first
      generateLeaves(sp, seed, s, leaves);
      ASSERT_EQ(leaves.size(), s.leaves.size());
      // (memcmp of a species without leaves would pass null pointers: undefined behaviour)
      if (!leaves.empty()) {
        ASSERT_EQ(0, std::memcmp(leaves.data(), s.leaves.data(), leaves.size() * sizeof(Leaf))) << seed;
      }
      compared += leaves.size();
    }
  }
  EXPECT_GT(compared, 1000u);
}

TEST(Skeleton, BranchLeafGenerator_GivesEachLeafOfTheArrayAlone) {
  // A far tree's leaf-cache head is built from a few leaves per branch, each generated alone (its branch's stream
  // skipped to it): they must be the array's, bit for bit, at every index of every branch.
  size_t compared = 0;
  for (const SpeciesParams& sp : {test::regularSpecies(), test::naturalSpecies(), test::modelTree()}) {
    for (uint32_t seed : {1u, 7u, 123456u}) {
      const Skeleton s = generateSkeleton(sp, seed);
      for (BranchIndex b = 0; b < s.branches.size(); ++b) {
        const BranchLeafGenerator leaves(sp, seed, s, b);
        for (uint32_t j = 0; j < s.branches[b].leafCount; ++j) {
          const Leaf alone = leaves(j);
          ASSERT_EQ(0, std::memcmp(&alone, &s.leaves[s.branches[b].firstLeaf + j], sizeof(Leaf)))
              << "seed " << seed << " branch " << b << " leaf " << j;
          ++compared;
        }
      }
    }
  }
  EXPECT_GT(compared, 1000u);
}

TEST(Skeleton, WithoutLeafArray_GivesTheBranchesFirstLeafAndLeafAreasOfTheWholeSkeleton) {
  // A bounded forest builds its trees without the Leaf array: the branches (leaf counts and first leaves as the
  // array numbers them) and the array's first leaf must be the whole skeleton's, the array regenerated from them
  // its array, its full leaf cache that of the array, and the rest constants and reach read from the leaves'
  // areas alone the same bits.
  size_t branchesWithLeaves = 0;
  for (const SpeciesParams& sp : {test::regularSpecies(), test::naturalSpecies(), test::modelTree()}) {
    for (uint32_t seed : {1u, 7u, 123456u}) {
      const Skeleton whole = generateSkeleton(sp, seed);
      Skeleton lean;
      generateWithoutLeafArray(sp, seed, lean);
      ASSERT_EQ(lean.branches.size(), whole.branches.size());
      ASSERT_EQ(lean.leaves.size(), whole.leaves.empty() ? 0u : 1u);
      if (!whole.leaves.empty()) {
        ASSERT_EQ(0, std::memcmp(&lean.leaves[0], &whole.leaves[0], sizeof(Leaf)));
      }
      EXPECT_EQ(skeletonLeafCount(lean), whole.leaves.size());

      // The full leaf cache made from leaves generated alone is the array's.
      LeafCache arrayCache, generated;
      cacheLeaves(whole, arrayCache);
      cacheLeaves(lean, sp, seed, generated);
      ASSERT_EQ(generated.leaves.size(), arrayCache.leaves.size());
      EXPECT_EQ(generated.head, arrayCache.head);
      EXPECT_EQ(generated.tail, arrayCache.tail);
      if (!arrayCache.leaves.empty()) {  // a leafless species has none (memcmp takes no null pointer)
        EXPECT_EQ(0, std::memcmp(generated.leaves.data(), arrayCache.leaves.data(),
                                 arrayCache.leaves.size() * sizeof(LeafLocal)));
      }

      std::vector<Leaf> regenerated;
      generateLeaves(sp, seed, lean, regenerated);
      lean.leaves = regenerated;
      EXPECT_EQ(hashSkeleton(lean), hashSkeleton(whole));  // every field of every branch and leaf

      std::vector<float> area;
      const float reach = leafAreas(sp, seed, whole, area);
      EXPECT_EQ(std::bit_cast<uint32_t>(reach), std::bit_cast<uint32_t>(maxLeafReach(whole)));
      ASSERT_EQ(area.size(), whole.branches.size());
      BranchFrame root;
      root.origin = glm::vec3(3.0f, -2.0f, 0.0f);
      const AnimationParams params;
      ProceduralRest fromArray, fromAreas;
      buildProceduralRest(whole, root, 1.3f, params, fromArray);
      buildProceduralRest(whole, root, 1.3f, params, area, fromAreas);
      ASSERT_EQ(fromArray.area.size(), fromAreas.area.size());
      EXPECT_EQ(0, std::memcmp(fromArray.area.data(), fromAreas.area.data(), fromArray.area.size() * sizeof(float)));
      for (size_t i = 0; i < whole.branches.size(); ++i) {
        if (whole.branches[i].leafCount == 0) {
          EXPECT_EQ(area[i], 0.0f);
          continue;
        }
        EXPECT_GT(area[i], 0.0f);
        ++branchesWithLeaves;
      }
    }
  }
  EXPECT_GT(branchesWithLeaves, 100u);
}

TEST(Skeleton, DifferentSeedsGiveDifferentIndividuals) {
  const SpeciesParams sp = test::naturalSpecies();
  std::set<uint64_t> hashes;
  std::set<size_t> counts;
  for (uint32_t seed = 1; seed <= 20; ++seed) {
    const Skeleton s = generateSkeleton(sp, seed);
    hashes.insert(hashSkeleton(s));
    counts.insert(s.branches.size());
  }
  EXPECT_EQ(hashes.size(), 20u);
  EXPECT_GT(counts.size(), 3u) << "children variation should change branch counts between seeds";
}

TEST(Skeleton, CountsFollowTheParameters) {
  const SpeciesParams sp = test::regularSpecies();
  const Skeleton s = generateSkeleton(sp, 1);
  const size_t expected = 1 + 3 + 3 * 4 + 3 * 4 * 2;
  EXPECT_EQ(s.branches.size(), expected);
  EXPECT_EQ(s.leaves.size(), 3u * 4u * 2u * 5u);
  for (const Branch& b : s.branches) {
    const uint32_t want = b.depth == 0 ? 3 : b.depth == 1 ? 4 : b.depth == 2 ? 2 : 0;
    EXPECT_EQ(b.childCount, want);
    EXPECT_EQ(b.leafCount, b.depth == 3 ? 5u : 0u);
  }
}

TEST(Skeleton, FlatLayoutParentsFirstChildrenAdjacentIdsUnique) {
  const Skeleton s = generateSkeleton(test::naturalSpecies(), 3);
  std::set<uint64_t> ids;
  for (size_t i = 0; i < s.branches.size(); ++i) {
    const Branch& b = s.branches[i];
    ids.insert(b.id);
    if (i == 0) {
      EXPECT_EQ(b.parent, kNoBranch);
      continue;
    }
    ASSERT_LT(b.parent, i);
    const Branch& m = s.branches[b.parent];
    EXPECT_GE(i, m.firstChild);
    EXPECT_LT(i, m.firstChild + m.childCount);
    EXPECT_EQ(b.depth, m.depth + 1);
    EXPECT_EQ(b.id >> 8, m.id) << "the id is the path of child indices";
  }
  EXPECT_EQ(ids.size(), s.branches.size());
}

TEST(Skeleton, ChildrenAttachWithinTheMotherAndObeyTheDiameterAngleRule) {
  for (uint32_t seed = 1; seed <= 10; ++seed) {
    const Skeleton s = generateSkeleton(test::naturalSpecies(), seed);
    for (size_t i = 1; i < s.branches.size(); ++i) {
      const Branch& b = s.branches[i];
      const Branch& m = s.branches[b.parent];
      EXPECT_GE(b.offset, 0.0f);
      EXPECT_LE(b.offset, m.length * (1.0f + 1e-6f));
      const float dm = motherDiameterAt(m, b.offset);
      EXPECT_LE(b.baseDiameter, dm * (1.0f + 1e-6f)) << "a child is never thicker than its mother where it starts";
      EXPECT_LE(b.phi0, maxBranchAngle(b.baseDiameter / dm) + 1e-6f);
      EXPECT_GE(b.phi0, 0.0f);
    }
  }
}

TEST(Skeleton, MurrayAngleMatchesTheTableOfModelMd) {
  const std::pair<float, float> table[] = {{0.05f, 88.0f}, {0.2f, 81.2f}, {0.5f, 63.2f},
                                           {0.794f, 37.4f}, {0.95f, 15.4f}};
  for (auto [rho, deg] : table) EXPECT_NEAR(glm::degrees(maxBranchAngle(rho)), deg, 0.15f) << "rho " << rho;
  EXPECT_NEAR(maxBranchAngle(1.0f), 0.0f, 1e-3f);
}

TEST(Skeleton, LeaderJointOnlyNearTheMothersAxis) {
  const Skeleton s = generateSkeleton(test::naturalSpecies(), 5);
  int leaders = 0;
  for (const Branch& b : s.branches) {
    const bool nearAxis = std::fabs(std::sin(b.phi0)) < 0.25f;
    EXPECT_EQ(b.joint == JointKind::Leader, nearAxis);
    leaders += b.joint == JointKind::Leader;
  }
  EXPECT_GT(leaders, 1) << "trunk plus the level-2 leaders";
}

TEST(Skeleton, AddingALevelNeverReshufflesBranchesAlreadyThere) {
  SpeciesParams two = test::naturalSpecies();
  two.levels = 2;
  SpeciesParams three = two;
  three.levels = 3;
  const Skeleton a = generateSkeleton(two, 11), b = generateSkeleton(three, 11);
  ASSERT_GT(b.branches.size(), a.branches.size());
  for (size_t i = 0; i < a.branches.size(); ++i) {
    const Branch &x = a.branches[i], &y = b.branches[i];
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.offset, y.offset);
    EXPECT_EQ(x.theta0, y.theta0);
    EXPECT_EQ(x.phi0, y.phi0);
    EXPECT_EQ(x.length, y.length);
    EXPECT_EQ(x.baseDiameter, y.baseDiameter);
  }
}

TEST(ForwardKinematics, StraightMotherMatchesThePapersFigure1) {
  SpeciesParams sp = test::regularSpecies();
  const Skeleton s = generateSkeleton(sp, 2);
  Pose pose;
  restPose(s, pose);
  std::vector<BranchFrame> frames;
  forwardKinematics(s, pose, BranchFrame{}, 1.0f, frames);
  for (size_t i = 1; i < s.branches.size(); ++i) {
    const Branch& b = s.branches[i];
    const BranchFrame& p = frames[b.parent];
    const glm::vec3 o = p.origin + b.offset * p.rotation[2];
    const glm::mat3 r = p.rotation * rotationZ(b.theta0) * rotationY(b.phi0);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(frames[i].origin[k], o[k], 1e-4f);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(frames[i].rotation[c][k], r[c][k], 1e-5f);
    }
  }
}

TEST(ForwardKinematics, ChildrenSitOnTheirMothersCurvedCentreline) {
  const Skeleton s = generateSkeleton(test::naturalSpecies(), 4);
  Pose pose;
  restPose(s, pose);
  std::vector<BranchFrame> frames;
  forwardKinematics(s, pose, BranchFrame{glm::vec3(3, -2, 0), rotationZ(0.7f)}, 1.0f, frames);
  for (size_t i = 1; i < s.branches.size(); ++i) {
    const Branch& b = s.branches[i];
    const BranchFrame& p = frames[b.parent];
    const glm::vec3 on = p.origin + p.rotation * centerlinePoint(s.branches[b.parent], b.offset);
    EXPECT_LT(glm::length(on - frames[i].origin), 1e-4f);
    // Frames stay orthonormal.
    const glm::mat3 rtr = glm::transpose(frames[i].rotation) * frames[i].rotation;
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(rtr[c][k], c == k ? 1.0f : 0.0f, 1e-4f);
  }
}

TEST(ForwardKinematics, WeepingBranchesEndUpPointingDown) {
  SpeciesParams sp = test::regularSpecies();
  sp.level[1].curvature = -60;  // strong droop
  const Skeleton s = generateSkeleton(sp, 1);
  Pose pose;
  restPose(s, pose);
  std::vector<BranchFrame> frames;
  forwardKinematics(s, pose, BranchFrame{}, 1.0f, frames);
  for (size_t i = 0; i < s.branches.size(); ++i) {
    const Branch& b = s.branches[i];
    if (b.depth != 2) continue;
    const glm::vec3 tipAxis = frames[i].rotation * centerlineRotation(b, b.length)[2];
    EXPECT_LT(tipAxis.z, frames[i].rotation[2].z) << "droop bends the tip towards the ground";
    EXPECT_GE(tipAxis.z, -1.0f - 1e-5f);
  }
}

}  // namespace seedwood::core

namespace seedwood::core {

TEST(ForwardKinematics, CachedInsertionsGiveBitIdenticalFrames) {
  const Skeleton s = generateSkeleton(test::naturalSpecies(), 9);
  Pose pose;
  restPose(s, pose);
  // Every seventh joint stays at rest (the cached rest joints), the others move; one rest angle is −0.
  for (size_t i = 0; i < pose.theta.size(); ++i) pose.theta[i] += 0.01f * static_cast<float>(i % 7);
  if (pose.phi.size() > 7 && pose.phi[7] == 0.0f) pose.phi[7] = -0.0f;
  InsertionCache cache;
  cacheInsertions(s, cache);
  std::vector<BranchFrame> plain, cached;
  const BranchFrame root{glm::vec3(1, 2, 0), rotationZ(0.3f)};
  forwardKinematics(s, pose, root, 1.3f, plain);
  forwardKinematics(s, pose, root, 1.3f, cache, cached);
  ASSERT_EQ(plain.size(), cached.size());
  EXPECT_EQ(std::memcmp(plain.data(), cached.data(), plain.size() * sizeof(BranchFrame)), 0);
}

}  // namespace seedwood::core
