#include "mesh/build_mesh.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "lod/leaf_thinning.h"
#include "skeleton/centerline.h"
#include "skeleton/generate_skeleton.h"
#include "mesh_measures.h"
#include "test_frames.h"
#include "test_species.h"

namespace seedwood::core {
namespace {

using test::restFrames;

/// World frames of `s` posed away from rest (θ, or φ, of branch i moved by step · (i % period)),
/// placed by `root` at `scale`: the geometric checks should not see only the rest pose.
std::vector<BranchFrame> posedFrames(const Skeleton& s, bool theta, float step, int period, const BranchFrame& root,
                                     float scale) {
  Pose pose;
  restPose(s, pose);
  std::vector<float>& angles = theta ? pose.theta : pose.phi;
  for (size_t i = 0; i < angles.size(); ++i) angles[i] += step * static_cast<float>(i % static_cast<size_t>(period));
  std::vector<BranchFrame> frames;
  forwardKinematics(s, pose, root, scale, frames);
  return frames;
}

Mesh meshOf(const SpeciesParams& sp, uint32_t seed, const MeshDetail& detail) {
  const Skeleton s = generateSkeleton(sp, seed);
  const std::vector<BranchFrame> frames = restFrames(s);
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
  const std::vector<BranchFrame> frames = restFrames(s);
  Mesh two;
  buildMesh(s, frames, 1.0f, MeshDetail{}, two);
  buildMesh(s, frames, 1.0f, MeshDetail{}, two);
  EXPECT_EQ(two.vertexCount(), 2 * one.vertexCount());
  expectSane(two.bark);
  expectSane(two.leaves);
}

TEST(Mesh, LodOverloadAtFullSizeMatchesTheDetailOverloadBitForBit) {
  const Skeleton s = generateSkeleton(test::naturalSpecies(), 4);
  const std::vector<BranchFrame> frames = restFrames(s);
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
  const std::vector<BranchFrame> frames = restFrames(s);
  std::vector<BranchLod> lod(s.branches.size());
  for (size_t i = 0; i < s.branches.size(); ++i) lod[i].base = frames[i].origin;
  auto leafArea = [&](float density, size_t& quads) {
    for (BranchLod& l : lod) l.leafDensity = density;
    Mesh m;
    buildMesh(s, frames, 1.0f, lod, m);
    quads = m.leaves.vertices.size() / 4;
    return test::surfaceArea(m.leaves);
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

namespace {

std::vector<uint8_t> vertexBits(const MeshPart& p) {
  return std::vector<uint8_t>(reinterpret_cast<const uint8_t*>(p.vertices.data()),
                              reinterpret_cast<const uint8_t*>(p.vertices.data() + p.vertices.size()));
}

void expectSameBits(const Mesh& a, const Mesh& b) {
  EXPECT_EQ(a.bark.indices, b.bark.indices);
  EXPECT_EQ(a.leaves.indices, b.leaves.indices);
  EXPECT_EQ(vertexBits(a.bark), vertexBits(b.bark));
  EXPECT_EQ(vertexBits(a.leaves), vertexBits(b.leaves));
}

}  // namespace

TEST(Mesh, CachedLeavesGiveBitIdenticalMeshesInBothForms) {
  const Skeleton s = generateSkeleton(test::naturalSpecies(), 9);
  const std::vector<BranchFrame> frames =
      posedFrames(s, true, 0.01f, 7, BranchFrame{glm::vec3(1, 2, 0), rotationZ(0.3f)}, 1.3f);
  LeafCache cache;
  cacheLeaves(s, cache);
  ASSERT_EQ(cache.leaves.size(), s.leaves.size());
  MeshDetail detail;
  detail.leafDensity = 0.7f;
  Mesh plain, cached;
  buildMesh(s, frames, 1.3f, detail, plain);
  buildMesh(s, frames, 1.3f, detail, cache, cached);
  expectSameBits(plain, cached);
  std::vector<BranchLod> lod(s.branches.size());
  for (size_t i = 0; i < lod.size(); ++i) {
    lod[i].base = frames[i].origin;
    lod[i].radial = static_cast<uint8_t>(3 + i % 6);
    lod[i].rings = static_cast<uint8_t>(1 + i % 5);
    lod[i].leafDensity = 0.3f + 0.1f * static_cast<float>(i % 8);
  }
  plain.clear(), cached.clear();
  buildMesh(s, frames, 1.3f, lod, plain);
  buildMesh(s, frames, 1.3f, lod, cache, cached);
  expectSameBits(plain, cached);
}

// The leaf quads against the straightforward formula (the centreline frame rotated to the world first,
// then the leaf's directions in it): the same geometry up to float rounding.
TEST(Mesh, LeafQuadsMatchTheStraightforwardFormula) {
  const Skeleton s = generateSkeleton(test::naturalSpecies(), 3);
  const float scale = 1.2f;
  const std::vector<BranchFrame> frames =
      posedFrames(s, false, 0.02f, 5, BranchFrame{glm::vec3(3, -1, 0), rotationZ(1.1f)}, scale);
  Mesh m;
  buildMesh(s, frames, scale, MeshDetail{}, m);
  ASSERT_EQ(m.leaves.vertices.size(), 4 * s.leaves.size());
  // Each branch's leaves come out in its thinning order (LeafOrder): quad q is leaf slot[q].
  std::vector<size_t> slot;
  for (size_t i = 0; i < s.branches.size(); ++i) {
    const LeafOrder order(s.branches[i].leafCount, i);
    for (uint32_t m = 0; m < s.branches[i].leafCount; ++m) slot.push_back(s.branches[i].firstLeaf + order.leaf(m));
  }
  ASSERT_EQ(slot.size(), s.leaves.size());
  std::vector<size_t> sorted = slot;
  std::sort(sorted.begin(), sorted.end());
  for (size_t j = 0; j < sorted.size(); ++j) ASSERT_EQ(sorted[j], j) << "every leaf has exactly one rank";
  float worstPosition = 0, worstNormal = 0;
  for (size_t q = 0; q < slot.size(); ++q) {
    const Leaf& leaf = s.leaves[slot[q]];
    const Branch& b = s.branches[leaf.branch];
    const BranchFrame& f = frames[leaf.branch];
    const glm::vec3 p = f.origin + scale * (f.rotation * centerlinePoint(b, leaf.along));
    const glm::mat3 frame = f.rotation * centerlineRotation(b, leaf.along);
    const glm::vec3 t = frame[2];
    const glm::vec3 radial = frame[0] * std::cos(leaf.azimuth) + frame[1] * std::sin(leaf.azimuth);
    glm::vec3 dir = std::cos(leaf.pitch) * t + std::sin(leaf.pitch) * radial;
    dir = glm::normalize(std::cos(s.leafDroop) * dir + std::sin(s.leafDroop) * glm::vec3(0, 0, -1) + 1e-6f * radial);
    glm::vec3 side = glm::cross(dir, t);
    side = glm::length(side) > 1e-4f ? glm::normalize(side) : frame[0];
    glm::vec3 normal = glm::normalize(glm::cross(side, dir));
    if (normal.z < 0.0f) normal = -normal;
    const glm::vec3 half = (0.5f * scale * leaf.width) * side;
    const glm::vec3 tip = p + (scale * leaf.size) * dir;
    const glm::vec3 want[4] = {p - half, p + half, tip + half, tip - half};
    for (int k = 0; k < 4; ++k) {
      const MeshVertex& v = m.leaves.vertices[4 * q + static_cast<size_t>(k)];
      worstPosition = std::max(worstPosition, glm::length(v.position - want[k]));
      worstNormal = std::max(worstNormal, glm::length(v.normal - normal));
      ASSERT_NEAR(glm::length(v.normal), 1.0f, 1e-6f);
    }
  }
  EXPECT_LT(worstPosition, 1e-5f);
  EXPECT_LT(worstNormal, 1e-5f);
}

// Bark rings against the straightforward formula (the centreline's point and rotation, rotated to the
// world): the sweep's bend-plane form gives the same rings up to float rounding.
TEST(Mesh, BarkRingsMatchTheStraightforwardFormula) {
  const Skeleton s = generateSkeleton(test::naturalSpecies(), 5);
  const float scale = 0.9f;
  const std::vector<BranchFrame> frames =
      posedFrames(s, true, 0.03f, 4, BranchFrame{glm::vec3(-2, 4, 0), rotationZ(-0.7f)}, scale);
  Mesh m;
  buildMesh(s, frames, scale, MeshDetail{}, m);
  float worstPosition = 0, worstNormal = 0;
  size_t v = 0;
  for (size_t i = 0; i < s.branches.size(); ++i) {
    const Branch& b = s.branches[i];
    const BranchFrame& f = frames[i];
    const float rel = std::sqrt(b.baseDiameter / s.branches[0].baseDiameter);
    const int radial = std::clamp(static_cast<int>(std::ceil(8.0f * rel)), 3, 8);
    const int rings = (b.curvature == 0.0f && b.wobble == 0.0f) ? 1 : 4;
    for (int j = 0; j <= rings; ++j) {
      const float sj = b.length * static_cast<float>(j) / static_cast<float>(rings);
      const glm::vec3 c = f.origin + scale * (f.rotation * centerlinePoint(b, sj));
      const glm::mat3 frame = f.rotation * centerlineRotation(b, sj);
      const float r = 0.5f * scale * (b.baseDiameter + (b.tipDiameter - b.baseDiameter) * (sj / b.length));
      for (int k = 0; k <= radial; ++k, ++v) {
        const float a = 2.0f * std::numbers::pi_v<float> * static_cast<float>(k) / static_cast<float>(radial);
        const glm::vec3 n = frame[0] * std::cos(a) + frame[1] * std::sin(a);
        worstPosition = std::max(worstPosition, glm::length(m.bark.vertices[v].position - (c + r * n)));
        worstNormal = std::max(worstNormal, glm::length(m.bark.vertices[v].normal - n));
      }
    }
    ++v;  // the tip
  }
  ASSERT_EQ(v, m.bark.vertices.size());
  EXPECT_LT(worstPosition, 1e-5f);
  EXPECT_LT(worstNormal, 1e-5f);
}

}  // namespace seedwood::core
