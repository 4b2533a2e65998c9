// The GPU path in core (docs/gpu-path.md): rest mesh + branch palette, posed on the CPU exactly as the vertex
// shader does, against the CPU mesher for the same pose and LOD.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>
#include <meshoptimizer.h>

#include "view/camera.h"
#include "io/species_io.h"
#include "lod/leaf_thinning.h"
#include "lod/lod_view.h"
#include "lod/select_lod.h"
#include "mesh/branch_palette.h"
#include "mesh/build_mesh.h"
#include "mesh/packed_rest_mesh.h"
#include "mesh/pose_rest_mesh.h"
#include "mesh/rest_mesh.h"
#include "skeleton/generate_skeleton.h"
#include "test_frames.h"
#include "test_species.h"

namespace seedwood::core {
namespace {

constexpr float kWidth = 1280, kHeight = 720;

/// A pose with the first `moving` branches away from rest (θ and φ moved by a few degrees each).
Pose swayedPose(const Skeleton& s, size_t moving, float amount) {
  Pose pose;
  restPose(s, pose);
  for (size_t i = 0; i < std::min(moving, s.branches.size()); ++i) {
    pose.theta[i] += amount * static_cast<float>(static_cast<int>(i % 7) - 3);
    pose.phi[i] += 0.7f * amount * static_cast<float>(static_cast<int>(i % 5) - 2);
  }
  return pose;
}

struct Compared {
  float position = 0, normal = 0;
  // The packed format only:
  float uv = 0;          ///< largest |uv difference| / max(|uv|, 1) (else uv must be equal)
  float size = 0;        ///< m, the packed rest box's diagonal
  float leafLength = 0;  ///< the largest position difference of a leaf corner over its bound (≤ 1 passes)
  float bark = 0;        ///< the largest position difference of a bark vertex
};

/// Largest position and normal differences; uv, colour and indices must match exactly.
Compared compare(const Mesh& a, const Mesh& b) {
  Compared c;
  for (const auto part : {&Mesh::bark, &Mesh::leaves}) {
    const MeshPart& x = a.*part;
    const MeshPart& y = b.*part;
    EXPECT_EQ(x.vertices.size(), y.vertices.size());
    EXPECT_TRUE(std::equal(x.indices.begin(), x.indices.end(), y.indices.begin(), y.indices.end()));
    for (size_t v = 0; v < std::min(x.vertices.size(), y.vertices.size()); ++v) {
      c.position = std::max(c.position, glm::length(x.vertices[v].position - y.vertices[v].position));
      c.normal = std::max(c.normal, glm::length(x.vertices[v].normal - y.vertices[v].normal));
      EXPECT_EQ(x.vertices[v].uv, y.vertices[v].uv);
      EXPECT_EQ(x.vertices[v].color, y.vertices[v].color);
    }
  }
  return c;
}

struct Case {
  Skeleton skeleton;
  LeafCache cache;
  BranchFrame root;
  float scale = 1.3f;
  std::vector<BranchLod> lod;
  std::vector<BranchIndex> drawn;
};

/// A skeleton placed with yaw, offset and scale, its LOD chosen from `distance` in its first pose.
Case makeCase(const SpeciesParams& sp, uint32_t seed, float distance, size_t moving) {
  Case c;
  c.skeleton = generateSkeleton(sp, seed);
  cacheLeaves(c.skeleton, c.cache);
  c.root.origin = glm::vec3(31.0f, -12.0f, 0.5f);
  c.root.rotation = glm::mat3(glm::vec3(0.8f, 0.6f, 0), glm::vec3(-0.6f, 0.8f, 0), glm::vec3(0, 0, 1));
  std::vector<BranchFrame> frames;
  forwardKinematics(c.skeleton, swayedPose(c.skeleton, moving, 0.02f), c.root, c.scale, frames);
  Camera cam;
  cam.target = c.root.origin + glm::vec3(0, 0, 4);
  cam.distance = distance;
  cam.farPlane = 10000;
  selectLod(c.skeleton, frames, c.scale, makeLodView(cam, kWidth, kHeight), 1.0f, LodSettings{}, {}, c.lod, c.drawn);
  return c;
}

// The compact format (core/mesh/packed_rest_mesh.h, docs/gpu-path.md "Quantized vertices"): posed from its
// quantized vertices, decoded as the shader decodes them, the tree equals the CPU mesh of the same pose within
// the quantization: bark positions within kPositionBound of the tree's size (unorm16 in the rest box: at most
// 7.6e-6 of the box's diagonal, and float rounding); leaf corners within that plus kLeafBound of the quad's
// length (its half-float length and width, 2^-11 relative, and octahedral directions); normals within 1e-3
// (octahedral 16-bit is 1e-4 for a unit vector; a leaf's side is a cross product that can amplify it); uv
// within 2^-11 relative (half floats); colours and triangles exactly.
constexpr float kPositionBound = 1e-5f, kLeafBound = 1e-3f;

/// Largest position, normal and relative uv differences of the posed packed rest mesh `a` against the CPU mesh
/// `b`; colour and indices must match exactly.
Compared compareQuantized(const Mesh& a, const Mesh& b, float size) {
  Compared c;
  for (const auto part : {&Mesh::bark, &Mesh::leaves}) {
    const MeshPart& x = a.*part;
    const MeshPart& y = b.*part;
    EXPECT_EQ(x.vertices.size(), y.vertices.size());
    EXPECT_TRUE(std::equal(x.indices.begin(), x.indices.end(), y.indices.begin(), y.indices.end()));
    for (size_t v = 0; v < std::min(x.vertices.size(), y.vertices.size()); ++v) {
      const float d = glm::length(x.vertices[v].position - y.vertices[v].position);
      c.position = std::max(c.position, d);
      if (part == &Mesh::bark) {
        c.bark = std::max(c.bark, d);
      } else {
        const size_t q = v & ~size_t{3};  // the quad's base-left corner; its tip-left is q + 3
        const float length = glm::length(y.vertices[q + 3].position - y.vertices[q].position);
        c.leafLength = std::max(c.leafLength, d / (kPositionBound * size + kLeafBound * length));
      }
      c.normal = std::max(c.normal, glm::length(x.vertices[v].normal - y.vertices[v].normal));
      const glm::vec2 du = glm::abs(x.vertices[v].uv - y.vertices[v].uv) / glm::max(glm::abs(y.vertices[v].uv), 1.0f);
      c.uv = std::max({c.uv, du.x, du.y});
      EXPECT_EQ(x.vertices[v].color, y.vertices[v].color);
    }
  }
  return c;
}

/// The CPU mesher's output and the rest mesh posed by its palette, for a second pose of `c`; with `packed`,
/// the rest mesh packed (packRestMesh) and posed from its quantized vertices (compareQuantized).
Compared poseBoth(const Case& c, size_t moving, uint32_t bones, Mesh* cpuOut = nullptr, bool packed = false) {
  RestMesh rest;
  buildRestMesh(c.skeleton, c.scale, c.lod, c.drawn, c.cache, bones, rest);
  std::vector<BranchFrame> frames;
  forwardKinematics(c.skeleton, swayedPose(c.skeleton, moving, 0.05f), c.root, c.scale, frames);
  std::vector<PaletteEntry> palette(rest.boneCount);
  writeBranchPalette(c.skeleton, rest, frames, palette);
  Mesh gpu;
  PackedRestMesh compact;
  if (packed) {
    packRestMesh(rest, compact);
    poseRestMesh(compact, palette, gpu);
  } else {
    poseRestMesh(rest, palette, gpu);
  }
  std::vector<BranchLod> lod;
  rebaseLod(c.skeleton, frames, rest.lod, lod);
  Mesh cpu;
  buildMesh(c.skeleton, frames, c.scale, lod, c.cache, cpu);
  EXPECT_GT(cpu.triangleCount(), 0u);
  EXPECT_EQ(gpu.triangleCount(), cpu.triangleCount());
  if (packed) {
    Compared r = compareQuantized(gpu, cpu, glm::length(compact.boxExtent));
    r.size = glm::length(compact.boxExtent);
    if (cpuOut != nullptr) *cpuOut = std::move(cpu);
    return r;
  }
  if (cpuOut != nullptr) *cpuOut = std::move(cpu);
  const Compared r = compare(gpu, cpu);
  return r;
}

TEST(GpuPath, PosedRestMeshEqualsTheCpuMeshWithEveryBranchABone) {
  for (const float distance : {15.0f, 60.0f, 200.0f}) {
    const Case c = makeCase(test::naturalSpecies(), 7, distance, 1000000);
    size_t fading = 0;
    for (const BranchLod& l : c.lod) fading += l.scale > 0.0f && l.scale < 1.0f ? 1 : 0;
    const Compared d = poseBoth(c, 1000000, static_cast<uint32_t>(c.skeleton.branches.size()));
    EXPECT_LT(d.position, 1e-4f) << "distance " << distance << ", " << fading << " fading branches";
    EXPECT_LT(d.normal, 1e-4f) << distance;
  }
}

TEST(GpuPath, FixedSubtreesMoveWithTheirAnimatedAncestor) {
  // Only the first depths move (animation LOD): the deeper branches share their ancestor's entry.
  const Case c = makeCase(test::naturalSpecies(), 3, 40.0f, 0);
  const Skeleton& s = c.skeleton;
  uint32_t moving = 0;
  while (moving < s.branches.size() && s.branches[moving].depth < 2) ++moving;
  ASSERT_LT(moving, s.branches.size());
  ASSERT_GT(moving, 1u);
  const Compared d = poseBoth(c, moving, boneCountFor(s, moving));
  EXPECT_LT(d.position, 1e-4f);
  EXPECT_LT(d.normal, 1e-4f);
  // Not a test that cannot fail: with too few bones the moving branches are drawn rigidly at their rest place.
  const Compared wrong = poseBoth(c, moving, 1);
  EXPECT_GT(wrong.position, 1e-2f);
}

TEST(GpuPath, OakPresetAtFullDetailAndUnderLod) {
  const auto oak = loadSpeciesFile(std::string(SEEDWOOD_PRESETS_DIR) + "/species/oak.json");
  ASSERT_TRUE(oak.ok());
  for (const float distance : {20.0f, 120.0f}) {
    const Case c = makeCase(oak.value(), 11, distance, 1000000);
    const Compared d = poseBoth(c, 1000000, static_cast<uint32_t>(c.skeleton.branches.size()));
    EXPECT_LT(d.position, 1e-4f) << distance;
    EXPECT_LT(d.normal, 1e-4f) << distance;
  }
}

TEST(GpuPath, RestMeshCarriesBranchesAndBonesConsistently) {
  const Case c = makeCase(test::naturalSpecies(), 5, 60.0f, 0);
  RestMesh rest;
  const uint32_t bones = 4;
  buildRestMesh(c.skeleton, c.scale, c.lod, c.drawn, c.cache, bones, rest);
  ASSERT_EQ(rest.barkBranch.size(), rest.mesh.bark.vertices.size());
  ASSERT_EQ(rest.leaves.size() * 4, rest.mesh.leaves.vertices.size());
  for (size_t i = 0; i < c.skeleton.branches.size(); ++i) {
    const uint32_t bone = rest.boneOf[i];
    ASSERT_LT(bone, bones);
    // The bone is the branch itself or its nearest ancestor among the bones.
    BranchIndex a = static_cast<BranchIndex>(i);
    while (a >= bones) a = c.skeleton.branches[a].parent;
    EXPECT_EQ(bone, a) << i;
  }
  // Every bark vertex of a branch lies near that branch's rest axis segment (within its reach).
  for (size_t v = 0; v < rest.barkBranch.size(); ++v) {
    const Branch& b = c.skeleton.branches[rest.barkBranch[v]];
    const BranchFrame& f = rest.restFrames[rest.barkBranch[v]];
    const float reach = c.scale * (b.length + b.baseDiameter + b.wobble + 0.01f);
    ASSERT_LT(glm::length(rest.mesh.bark.vertices[v].position - f.origin), reach) << v;
  }
  // Rebuilding into the same buffers gives the same rest mesh (capacities reused, nothing stale).
  RestMesh again = rest;
  buildRestMesh(c.skeleton, c.scale, c.lod, c.drawn, c.cache, bones, again);
  EXPECT_EQ(again.barkBranch, rest.barkBranch);
  EXPECT_EQ(0, std::memcmp(again.leaves.data(), rest.leaves.data(), rest.leaves.size() * sizeof(RestLeaf)));
}


bool sameRestMesh(const RestMesh& a, const RestMesh& b) {
  const auto same = [](const auto& x, const auto& y) {
    using T = typename std::decay_t<decltype(x)>::value_type;
    return x.size() == y.size() && (x.empty() || std::memcmp(x.data(), y.data(), x.size() * sizeof(T)) == 0);
  };
  return same(a.mesh.bark.vertices, b.mesh.bark.vertices) && same(a.mesh.bark.indices, b.mesh.bark.indices) &&
         same(a.mesh.leaves.vertices, b.mesh.leaves.vertices) && same(a.mesh.leaves.indices, b.mesh.leaves.indices) &&
         same(a.barkBranch, b.barkBranch) && same(a.leaves, b.leaves) && same(a.boneOf, b.boneOf) &&
         a.lod == b.lod && same(a.restShift, b.restShift) && a.boneCount == b.boneCount &&
         a.triangleCount() == b.triangleCount();
}

// A large tree's rest mesh is written in ranges of its drawn branches (GpuForest runs them on every thread): any
// cut, written in any order, gives the bytes of one build; and the rest mesh's quads are the CPU mesher's
// (writeMesh of the rest frames), though its leaf locals are computed once for quad and RestLeaf.
TEST(GpuPath, RestMeshWrittenInRangesInAnyOrderIsTheSameBytes) {
  for (const float distance : {15.0f, 60.0f}) {
    const Case c = makeCase(test::naturalSpecies(), 9, distance, 0);
    RestMesh whole;
    buildRestMesh(c.skeleton, c.scale, c.lod, c.drawn, LeafCache{}, 4, whole);
    ASSERT_GT(whole.leaves.size(), 0u);
    Mesh cpu;
    const MeshCounts n = meshCounts(c.skeleton, whole.lod, c.drawn);
    cpu.bark.resizeForWrite(n.barkVertices, n.barkIndices);
    cpu.leaves.resizeForWrite(n.leafVertices, n.leafIndices);
    writeMesh(c.skeleton, whole.restFrames, c.scale, whole.lod, c.drawn, LeafCache{}, MeshCounts{}, cpu);
    ASSERT_EQ(cpu.leaves.vertices.size(), whole.mesh.leaves.vertices.size());
    EXPECT_EQ(0, std::memcmp(cpu.leaves.vertices.data(), whole.mesh.leaves.vertices.data(),
                             cpu.leaves.vertices.size() * sizeof(MeshVertex)));
    EXPECT_EQ(0, std::memcmp(cpu.bark.vertices.data(), whole.mesh.bark.vertices.data(),
                             cpu.bark.vertices.size() * sizeof(MeshVertex)));
    for (const size_t vertices : {size_t{1}, size_t{300}, size_t{5000}}) {
      RestMesh cut;
      const MeshCounts counts = beginRestMesh(c.skeleton, c.scale, c.lod, c.drawn, 4, cut);
      EXPECT_EQ(counts, n);
      std::vector<RestMeshRange> ranges;
      splitRestMesh(c.skeleton, cut, c.drawn, vertices, ranges);
      ASSERT_FALSE(ranges.empty());
      if (vertices == 1) {
        EXPECT_EQ(ranges.size(), c.drawn.size());
      }
      uint32_t next = 0;
      for (const RestMeshRange& r : ranges) {
        EXPECT_EQ(r.first, next);
        next += r.count;
      }
      EXPECT_EQ(next, c.drawn.size());
      for (size_t r = ranges.size(); r-- > 0;) writeRestMesh(c.skeleton, c.drawn, ranges[r], LeafSource{}, cut);
      EXPECT_TRUE(sameRestMesh(whole, cut)) << distance << " m, ranges of " << vertices;
    }
  }
}

// A rest mesh rebuilt much smaller gives its memory back (GpuForest keeps one per drawn tree): no buffer holds more
// than 1.5 times what it needs; and releaseRestVertices keeps what the palette needs.
TEST(GpuPath, RestMeshRebuiltSmallerReleasesCapacityAndReleasedVerticesKeepThePalette) {
  const Case nearCase = makeCase(test::naturalSpecies(), 9, 12.0f, 0);
  const Case farCase = makeCase(test::naturalSpecies(), 9, 150.0f, 0);
  RestMesh rest;
  buildRestMesh(nearCase.skeleton, nearCase.scale, nearCase.lod, nearCase.drawn, LeafCache{}, 4, rest);
  const size_t nearBytes = rest.capacityBytes();
  buildRestMesh(farCase.skeleton, farCase.scale, farCase.lod, farCase.drawn, LeafCache{}, 4, rest);
  ASSERT_LT(rest.mesh.bark.vertices.size() * 2, nearBytes / sizeof(MeshVertex));
  EXPECT_LT(rest.capacityBytes() * 2, nearBytes);
  const auto tight = [](const auto& v) { return v.capacity() <= v.size() + v.size() / 2 + 16; };
  EXPECT_TRUE(tight(rest.mesh.bark.vertices) && tight(rest.mesh.bark.indices) && tight(rest.mesh.leaves.vertices) &&
              tight(rest.mesh.leaves.indices) && tight(rest.barkBranch) && tight(rest.leaves));
  RestMesh fresh;
  buildRestMesh(farCase.skeleton, farCase.scale, farCase.lod, farCase.drawn, LeafCache{}, 4, fresh);
  EXPECT_TRUE(sameRestMesh(rest, fresh));

  const size_t triangles = rest.triangleCount();
  ASSERT_GT(triangles, 0u);
  releaseRestVertices(rest);
  EXPECT_EQ(rest.mesh.bark.vertices.capacity() + rest.mesh.leaves.vertices.capacity() + rest.leaves.capacity() +
                rest.barkBranch.capacity(),
            0u);
  EXPECT_EQ(rest.triangleCount(), triangles);
  std::vector<BranchFrame> frames;
  forwardKinematics(farCase.skeleton, swayedPose(farCase.skeleton, 4, 0.05f), farCase.root, farCase.scale, frames);
  std::vector<PaletteEntry> a(fresh.boneCount), b(rest.boneCount);
  writeBranchPalette(farCase.skeleton, fresh, frames, a);
  writeBranchPalette(farCase.skeleton, rest, frames, b);
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(PaletteEntry)));
}

/// A buffer kept for one build after another (RestMeshBuffers::keepCapacity: GpuForest's build buffer) grows with
/// headroom: a near tree rebuilt a little larger as the camera walks up to it writes into the pages it has, where an
/// exact fit reallocated (and faulted in) the whole buffer at every step.
TEST(GpuPath, AKeptBuildBufferGrowsWithHeadroom) {
  const Case farther = makeCase(test::naturalSpecies(), 9, 24.0f, 0);
  const Case nearer = makeCase(test::naturalSpecies(), 9, 20.0f, 0);
  const RestMeshBuffers kept{true, true};
  RestMesh rest;
  const MeshCounts first = beginRestMesh(farther.skeleton, farther.scale, farther.lod, farther.drawn, 4, rest, kept);
  const MeshVertex* bark = rest.mesh.bark.vertices.data();
  const RestLeaf* leaves = rest.leaves.data();
  const MeshCounts second = beginRestMesh(nearer.skeleton, nearer.scale, nearer.lod, nearer.drawn, 4, rest, kept);
  ASSERT_GT(second.barkVertices, first.barkVertices) << "the nearer selection is larger";
  ASSERT_GT(second.leafVertices, first.leafVertices);
  ASSERT_LE(second.barkVertices, first.barkVertices + first.barkVertices / 2) << "within the headroom";
  ASSERT_LE(second.leafVertices, first.leafVertices + first.leafVertices / 2);
  EXPECT_EQ(rest.mesh.bark.vertices.data(), bark) << "grown in place";
  EXPECT_EQ(rest.leaves.data(), leaves);
  EXPECT_EQ(rest.mesh.bark.vertices.size(), second.barkVertices);
}

TEST(GpuPath, PackedRestMeshEqualsTheCpuMeshWithinItsQuantization) {
  const auto oak = loadSpeciesFile(std::string(SEEDWOOD_PRESETS_DIR) + "/species/oak.json");
  ASSERT_TRUE(oak.ok());
  float worst = 0, worstLeaf = 0;
  for (const SpeciesParams& sp : {test::naturalSpecies(), oak.value()}) {
    for (const float distance : {15.0f, 60.0f, 200.0f}) {
      const Case c = makeCase(sp, 7, distance, 1000000);
      const Compared d = poseBoth(c, 1000000, static_cast<uint32_t>(c.skeleton.branches.size()), nullptr, true);
      ASSERT_GT(d.size, 1.0f);
      worst = std::max(worst, d.bark / d.size);
      worstLeaf = std::max(worstLeaf, d.leafLength);
      EXPECT_LT(d.bark, kPositionBound * d.size) << "distance " << distance << ", tree " << d.size << " m";
      EXPECT_LT(d.leafLength, 1.0f) << "a leaf corner beyond its bound, distance " << distance;
      EXPECT_LT(d.normal, 1e-3f) << distance;
      EXPECT_LE(d.uv, 1.0f / 2048.0f) << distance;
      // Not a test that cannot fail: the quantization is there (positions are not the float ones).
      EXPECT_GT(d.position, 1e-6f * d.size) << distance;
    }
  }
  RecordProperty("largestBarkErrorOverTreeSize", std::to_string(worst));
  RecordProperty("largestLeafErrorOverBound", std::to_string(worstLeaf));
  std::printf("bark error / tree size <= %g, leaf corner error / its bound <= %g\n", worst, worstLeaf);
  // Fixed subtrees (few bones) through the packed format too.
  const Case c = makeCase(test::naturalSpecies(), 3, 40.0f, 0);
  uint32_t moving = 0;
  while (moving < c.skeleton.branches.size() && c.skeleton.branches[moving].depth < 2) ++moving;
  const Compared d = poseBoth(c, moving, boneCountFor(c.skeleton, moving), nullptr, true);
  EXPECT_LT(d.bark, kPositionBound * d.size);
  EXPECT_LT(d.leafLength, 1.0f);
}

TEST(GpuPath, PackedVerticesAre20And28BytesWith16BitIndices) {
  const Case c = makeCase(test::naturalSpecies(), 5, 30.0f, 0);
  RestMesh rest;
  buildRestMesh(c.skeleton, c.scale, c.lod, c.drawn, c.cache, 4, rest);
  PackedRestMesh packed;
  packRestMesh(rest, packed);
  ASSERT_EQ(packed.bark.size(), rest.mesh.bark.vertices.size());
  ASSERT_EQ(packed.leaves.size(), rest.leaves.size());
  ASSERT_GT(packed.leaves.size(), 0u);
  EXPECT_TRUE(packed.indices32.empty());
  EXPECT_EQ(packed.indices16.size(), rest.mesh.bark.indices.size());
  EXPECT_EQ(packed.uploadBytes(), packed.bark.size() * 20 + packed.indices16.size() * 2 + packed.leaves.size() * 28);
  for (size_t v = 0; v < packed.bark.size(); ++v) ASSERT_EQ(packed.bark[v].bone, rest.boneOf[rest.barkBranch[v]]) << v;
  for (size_t q = 0; q < packed.leaves.size(); ++q) ASSERT_EQ(packed.leaves[q].bone, rest.boneOf[rest.leaves[q].branch]) << q;
  // Every point inside the box, and the box's corners reached.
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const PackedBarkVertex& v : packed.bark) {
    const glm::vec3 p = packed.position(v.position);
    lo = glm::min(lo, p), hi = glm::max(hi, p);
  }
  EXPECT_LT(glm::length(lo - packed.boxMin), 1e-6f * glm::length(packed.boxExtent) + 1e-6f);
  EXPECT_LE(hi.z, packed.boxMin.z + packed.boxExtent.z + 1e-5f);
  // Packing again into the same buffers gives the same bytes.
  PackedRestMesh again = packed;
  packRestMesh(rest, again);
  EXPECT_EQ(0, std::memcmp(again.bark.data(), packed.bark.data(), packed.bark.size() * sizeof(PackedBarkVertex)));
  EXPECT_EQ(0, std::memcmp(again.leaves.data(), packed.leaves.data(), packed.leaves.size() * sizeof(PackedLeaf)));
  EXPECT_EQ(again.indices16, packed.indices16);

  // At most 65,536 palette entries (16-bit bones), however many branches move.
  Skeleton huge;
  huge.branches.resize(70000);
  EXPECT_EQ(boneCountFor(huge, 70000), kMaxBones);
  EXPECT_EQ(boneCountFor(huge, 1000), 1000u);

  // A tree with more than 65,536 bark vertices keeps 32-bit indices.
  RestMesh big;
  big.mesh.bark.vertices.assign(70000, MeshVertex{glm::vec3(1, 2, 3), glm::vec3(0, 0, 1), glm::vec2(0.5f, 2.0f), 0xff336699u});
  big.mesh.bark.vertices.back().position = glm::vec3(-1, 5, 9);
  big.mesh.bark.indices = {0, 1, 69999};
  big.barkBranch.assign(70000, 0);
  big.boneOf = {0};
  big.boneCount = 1;
  packRestMesh(big, packed);
  EXPECT_TRUE(packed.indices16.empty());
  EXPECT_EQ(packed.indices32, (std::vector<uint32_t>{0, 1, 69999}));
  EXPECT_EQ(packed.position(packed.bark.back().position), glm::vec3(-1, 5, 9));
  EXPECT_EQ(decodeHalf(packed.bark[0].uv[1]), 2.0f);
}

TEST(GpuPath, OctahedralDecodingMatchesMeshoptimizerAndRoundTrips) {
  // Unit vectors over the sphere (a Fibonacci lattice), both poles and the axes: the shader's decoding
  // (decodeOctahedral) against meshoptimizer's own decoder, and against the vector encoded.
  std::vector<glm::vec3> dirs = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int k = 0; k < 2000; ++k) {
    const float z = 1.0f - 2.0f * (static_cast<float>(k) + 0.5f) / 2000.0f;
    const float r = std::sqrt(1.0f - z * z), a = 2.39996323f * static_cast<float>(k);
    dirs.emplace_back(r * std::cos(a), r * std::sin(a), z);
  }
  std::vector<float> in;
  for (const glm::vec3& d : dirs) in.insert(in.end(), {d.x, d.y, d.z, 0.0f});
  std::vector<int16_t> encoded(in.size());
  meshopt_encodeFilterOct(encoded.data(), dirs.size(), 8, 16, in.data());
  std::vector<int16_t> decoded = encoded;
  meshopt_decodeFilterOct(decoded.data(), dirs.size(), 8);
  float worst = 0, worstVsLibrary = 0;
  for (size_t k = 0; k < dirs.size(); ++k) {
    const glm::vec3 ours = decodeOctahedral(&encoded[4 * k]);
    const glm::vec3 library = glm::vec3(decoded[4 * k], decoded[4 * k + 1], decoded[4 * k + 2]) / 32767.0f;
    worst = std::max(worst, glm::length(ours - dirs[k]));
    worstVsLibrary = std::max(worstVsLibrary, glm::length(ours - library));
    EXPECT_NEAR(glm::length(ours), 1.0f, 1e-6f);
  }
  EXPECT_LT(worst, 1e-4f) << "octahedral 16-bit: within 1e-4 of the vector encoded";
  EXPECT_LT(worstVsLibrary, 1e-4f) << "the library rounds its decoded vector to 16 bits";
  RecordProperty("largestOctahedralError", std::to_string(worst));
}

}  // namespace
}  // namespace seedwood::core
