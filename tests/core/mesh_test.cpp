#include "mesh/build_mesh.h"

#include <cmath>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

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

}  // namespace seedwood::core
