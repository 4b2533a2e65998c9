#include "mesh/build_mesh.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "lod/leaf_thinning.h"
#include "skeleton/generate_skeleton.h"
#include "test_species.h"

namespace seedwood::core {
namespace {

Mesh meshOf(const SpeciesParams& sp, uint32_t seed, const MeshDetail& detail) {
  const Skeleton s = generateSkeleton(sp, seed);
  Pose pose;
  restPose(s, pose);
  std::vector<BranchFrame> frames;
  forwardKinematics(s, pose, BranchFrame{}, 1.0f, frames);
  Mesh m;
  buildMesh(s, frames, 1.0f, detail, m);
  return m;
}

void expectSane(const MeshPart& part) {
  for (const MeshVertex& v : part.vertices) {
    for (int k = 0; k < 3; ++k) {
      ASSERT_TRUE(std::isfinite(v.position[k]));
      ASSERT_TRUE(std::isfinite(v.normal[k]));
    }
    ASSERT_NEAR(glm::length(v.normal), 1.0f, 1e-3f);
    ASSERT_TRUE(std::isfinite(v.uv.x) && std::isfinite(v.uv.y));
  }
  ASSERT_EQ(part.indices.size() % 3, 0u);
  for (uint32_t i : part.indices) ASSERT_LT(i, part.vertices.size());
}

}  // namespace

TEST(Mesh, NoNanUnitNormalsIndicesInRange) {
  for (uint32_t seed = 1; seed <= 5; ++seed) {
    const Mesh m = meshOf(test::naturalSpecies(), seed, MeshDetail{});
    expectSane(m.bark);
    expectSane(m.leaves);
    EXPECT_GT(m.bark.indices.size(), 0u);
    EXPECT_GT(m.leaves.indices.size(), 0u);
  }
}

TEST(Mesh, LeafQuadsOnePerLeafAndDensityThinsKeepingArea) {
  const SpeciesParams sp = test::regularSpecies();
  const Skeleton s = generateSkeleton(sp, 1);
  const Mesh full = meshOf(sp, 1, MeshDetail{});
  EXPECT_EQ(full.leaves.vertices.size(), 4 * s.leaves.size());
  MeshDetail half;
  half.leafDensity = 0.5f;
  const Mesh thin = meshOf(sp, 1, half);
  const size_t kept = thin.leaves.vertices.size() / 4;
  EXPECT_NEAR(static_cast<double>(kept), 0.5 * static_cast<double>(s.leaves.size()), 0.05 * static_cast<double>(s.leaves.size()));
  auto area = [](const MeshPart& p) {
    double a = 0;
    for (size_t i = 0; i < p.indices.size(); i += 3) {
      const glm::vec3 e1 = p.vertices[p.indices[i + 1]].position - p.vertices[p.indices[i]].position;
      const glm::vec3 e2 = p.vertices[p.indices[i + 2]].position - p.vertices[p.indices[i]].position;
      a += 0.5 * glm::length(glm::cross(e1, e2));
    }
    return a;
  };
  EXPECT_NEAR(area(thin.leaves) / area(full.leaves), 1.0, 0.1);
}

TEST(Mesh, DetailDrivesTriangleCount) {
  const SpeciesParams sp = test::naturalSpecies();
  MeshDetail lo, hi;
  lo.radialSegments = 4;
  lo.lengthSegments = 1;
  hi.radialSegments = 16;
  hi.lengthSegments = 8;
  EXPECT_LT(meshOf(sp, 1, lo).bark.indices.size() * 4, meshOf(sp, 1, hi).bark.indices.size());
}

TEST(Mesh, AppendsSoAForestSharesOneMesh) {
  const SpeciesParams sp = test::regularSpecies();
  const Mesh one = meshOf(sp, 1, MeshDetail{});
  const Skeleton s = generateSkeleton(sp, 1);
  Pose pose;
  restPose(s, pose);
  std::vector<BranchFrame> frames;
  forwardKinematics(s, pose, BranchFrame{}, 1.0f, frames);
  Mesh two;
  buildMesh(s, frames, 1.0f, MeshDetail{}, two);
  buildMesh(s, frames, 1.0f, MeshDetail{}, two);
  EXPECT_EQ(two.vertexCount(), 2 * one.vertexCount());
  expectSane(two.bark);
  expectSane(two.leaves);
}

TEST(Mesh, LodOverloadAtFullSizeMatchesTheDetailOverloadBitForBit) {
  const Skeleton s = generateSkeleton(test::naturalSpecies(), 4);
  Pose pose;
  restPose(s, pose);
  std::vector<BranchFrame> frames;
  forwardKinematics(s, pose, BranchFrame{}, 1.0f, frames);
  const MeshDetail detail;
  Mesh want;
  buildMesh(s, frames, 1.0f, detail, want);
  // The per-branch segment counts the detail overload derives, written out as a LOD.
  std::vector<BranchLod> lod(s.branches.size());
  for (size_t i = 0; i < s.branches.size(); ++i) {
    const Branch& b = s.branches[i];
    const float rel = std::sqrt(b.baseDiameter / s.branches[0].baseDiameter);
    lod[i].base = frames[i].origin;
    lod[i].radial = static_cast<uint8_t>(std::clamp(static_cast<int>(std::ceil(8.0f * rel)), 3, 8));
    lod[i].rings = (b.curvature == 0.0f && b.wobble == 0.0f) ? 1 : 4;
  }
  Mesh got;
  buildMesh(s, frames, 1.0f, lod, got);
  ASSERT_EQ(got.bark.vertices.size(), want.bark.vertices.size());
  ASSERT_EQ(got.leaves.vertices.size(), want.leaves.vertices.size());
  EXPECT_EQ(got.bark.indices, want.bark.indices);
  EXPECT_EQ(got.leaves.indices, want.leaves.indices);
  auto bits = [](const MeshPart& p) {
    return std::vector<uint8_t>(reinterpret_cast<const uint8_t*>(p.vertices.data()),
                                reinterpret_cast<const uint8_t*>(p.vertices.data() + p.vertices.size()));
  };
  EXPECT_EQ(bits(got.bark), bits(want.bark));
  // The LOD form walks each branch's leaves in its thinning order: the same quads, bit for bit, in
  // another order.
  auto quads = [](const MeshPart& p) {
    std::vector<std::array<uint8_t, 4 * sizeof(MeshVertex)>> q(p.vertices.size() / 4);
    for (size_t i = 0; i < q.size(); ++i) std::memcpy(q[i].data(), p.vertices.data() + 4 * i, q[i].size());
    std::sort(q.begin(), q.end());
    return q;
  };
  EXPECT_EQ(quads(got.leaves), quads(want.leaves));
}

TEST(Mesh, LodLeafThinningKeepsAreaAndOnlyAddsLeavesAsDensityRises) {
  const Skeleton s = generateSkeleton(test::naturalSpecies(), 1);
  Pose pose;
  restPose(s, pose);
  std::vector<BranchFrame> frames;
  forwardKinematics(s, pose, BranchFrame{}, 1.0f, frames);
  std::vector<BranchLod> lod(s.branches.size());
  for (size_t i = 0; i < s.branches.size(); ++i) lod[i].base = frames[i].origin;
  auto leafArea = [&](float density, size_t& quads) {
    for (BranchLod& l : lod) l.leafDensity = density;
    Mesh m;
    buildMesh(s, frames, 1.0f, lod, m);
    quads = m.leaves.vertices.size() / 4;
    double a = 0;
    for (size_t i = 0; i < m.leaves.indices.size(); i += 3) {
      const MeshPart& p = m.leaves;
      a += 0.5 * glm::length(glm::cross(p.vertices[p.indices[i + 1]].position - p.vertices[p.indices[i]].position,
                                        p.vertices[p.indices[i + 2]].position - p.vertices[p.indices[i]].position));
    }
    return a;
  };
  size_t fullQuads = 0, quads = 0, lastQuads = 0;
  const double full = leafArea(1.0f, fullQuads);
  EXPECT_EQ(fullQuads, s.leaves.size());
  for (float d = 0.05f; d <= 1.0f; d += 0.05f) {
    EXPECT_NEAR(leafArea(d, quads) / full, 1.0, 0.15) << d;
    EXPECT_GE(quads, lastQuads);
    lastQuads = quads;
  }
  // Continuity: a tiny change of density changes the area by a tiny amount.
  EXPECT_NEAR(leafArea(0.3f, quads), leafArea(0.301f, quads), 0.01 * full);
}

TEST(Mesh, LeafKeyIsTheFmodOfTheGoldenSequenceBitForBit) {
  for (size_t j = 0; j < 200000; j += 7) {
    const float want = std::fmod(static_cast<float>(j) * 0.618034f, 1.0f);
    ASSERT_EQ(leafKey(j), want) << j;
  }
}

}  // namespace seedwood::core
