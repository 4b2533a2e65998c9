// Generalized cylinders (Bloomenthal 1985 style sweeps) along each branch's centreline arc, with a
// tapered radius and a tip cap; leaves as single quads oriented by phyllotaxis and droop.
// Throughput (docs/performance.md): ring tables once per radial count, the centreline's per-branch terms
// hoisted, every branch and leaf run sized once and written through a pointer. Bark arithmetic is
// unchanged operation for operation from the straightforward form. Leaves split into a pose-independent
// part in the branch frame (LeafLocal, cacheable per skeleton) rotated into the world each frame, which
// rounds differently from rotating the frame first (a few ulps), but cached and uncached agree bit for bit.
#include "mesh/build_mesh.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "lod/leaf_thinning.h"
#include "math/noise.h"
#include "skeleton/centerline.h"
#include "skeleton/generate_leaves.h"

namespace seedwood::core {
namespace {

/// A leaf cache or a cache builder holding every rank of every branch.
constexpr uint32_t kAllRanks = 0xFFFFFFFFu;

constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;
constexpr int kMaxRadial = 32;

/// cos, sin and u of the ring angles for every radial count, computed once with the expressions the
/// per-branch loop used, so the values (and the mesh bits) are the same.
struct RingTables {
  float cosA[kMaxRadial + 1][kMaxRadial + 1];
  float sinA[kMaxRadial + 1][kMaxRadial + 1];
  float uA[kMaxRadial + 1][kMaxRadial + 1];
  RingTables() {
    for (int radial = 1; radial <= kMaxRadial; ++radial) {
      for (int k = 0; k <= radial; ++k) {
        const float a = kTwoPi * static_cast<float>(k) / static_cast<float>(radial);
        cosA[radial][k] = std::cos(a);
        sinA[radial][k] = std::sin(a);
        uA[radial][k] = static_cast<float>(k) / static_cast<float>(radial);
      }
    }
  }
};

const RingTables& ringTables() {
  static const RingTables tables;
  return tables;
}

/// centerlinePoint and centerlineRotation of one branch with the per-branch terms hoisted (the bend
/// azimuth's sine and cosine and rotations, the noise offsets) and the arc's sine and cosine shared by
/// point and rotation: the same operations on the same values as skeleton/centerline.cpp, so the same
/// values (at s = 0 a zero may differ in sign, the wobble's noise being skipped there).
struct Centerline {
  const Branch& b;
  float ca, sa;
  glm::mat3 bendIn, bendOut;  // Rz(az), Rz(−az)
  bool nearlyStraight;
  float phaseX, phaseY;

  explicit Centerline(const Branch& branch)
      : b(branch),
        ca(std::cos(branch.bendAzimuth)),
        sa(std::sin(branch.bendAzimuth)),
        bendIn(1.0f),
        bendOut(1.0f),
        nearlyStraight(std::fabs(branch.curvature * branch.length) < 1e-4f),
        phaseX(branch.noisePhase),
        phaseY(branch.noisePhase + 41.7f) {
    if (b.curvature != 0.0f) {
      // rotationZ(±az) from the cosine and sine above (cos is even and sin odd, also in libm), so each
      // branch costs one sine and cosine instead of three.
      bendIn = glm::mat3(ca, sa, 0, -sa, ca, 0, 0, 0, 1);
      bendOut = glm::mat3(ca, -sa, 0, sa, ca, 0, 0, 0, 1);
    }
  }

  /// Point at arc length s, and the cosine and sine of the arc's angle k s there.
  void arc(float s, glm::vec3& point, float& cks, float& sks) const {
    const float k = b.curvature;
    const float ks = k * s;
    cks = 1.0f, sks = 0.0f;
    if (k != 0.0f) {
      cks = std::cos(ks);
      sks = std::sin(ks);
    }
    float along, side;
    if (nearlyStraight) {
      along = s;
      side = 0.5f * k * s * s;
    } else {
      along = sks / k;
      side = (1.0f - cks) / k;
    }
    point = glm::vec3(side * ca, side * sa, along);
    if (b.wobble > 0.0f && s > 0.0f) {  // the wobble is zero at the base: skip its noise there
      const float u = s / b.length;
      const float w = b.wobble * u;
      point.x += w * noise1(phaseX + 2.3f * u);
      point.y += w * noise1(phaseY + 2.3f * u);
    }
  }

  /// Point and rotation at arc length s.
  void at(float s, glm::vec3& point, glm::mat3& rotation) const {
    float cks, sks;
    arc(s, point, cks, sks);
    if (b.curvature == 0.0f) {
      rotation = glm::mat3(1.0f);
    } else {
      rotation = bendIn * glm::mat3(cks, 0, -sks, 0, 1, 0, sks, 0, cks) * bendOut;
    }
  }
};

/// A branch's centreline in the world, for its sweep: ring centres and axes. The arc's frame at s is
/// the branch frame turned by k s about the bend plane's normal n = Rz(az) y, which fixes n and turns
/// the bend direction d = Rz(az) x and the axis z within their plane. With those three in world space
/// (once per branch), a ring's axes are a few scaled sums instead of three 3x3 matrix products.
struct Sweep {
  const Centerline& line;
  const BranchFrame& f;
  float scale;
  glm::vec3 d, n;  // world bend direction and bend-plane normal

  Sweep(const Centerline& centerline, const BranchFrame& frame, float s)
      : line(centerline),
        f(frame),
        scale(s),
        d(line.ca * frame.rotation[0] + line.sa * frame.rotation[1]),
        n(line.ca * frame.rotation[1] - line.sa * frame.rotation[0]) {}

  /// Centre, ring axes (the arc frame's x and y) and tangent at arc length s.
  void at(float s, glm::vec3& center, glm::vec3& e0, glm::vec3& e1, glm::vec3& tangent) const {
    glm::vec3 point;
    float cks, sks;
    line.arc(s, point, cks, sks);
    center = f.origin + scale * (f.rotation * point);
    if (line.b.curvature == 0.0f) {
      e0 = f.rotation[0], e1 = f.rotation[1], tangent = f.rotation[2];
      return;
    }
    const glm::vec3& z = f.rotation[2];
    const glm::vec3 ds = cks * d - sks * z;  // where the bend direction has turned to
    e0 = line.ca * ds - line.sa * n;         // x = ca d - sa n, turned
    e1 = line.sa * ds + line.ca * n;         // y = sa d + ca n, turned
    tangent = cks * z + sks * d;
  }
};

// One ring of a sweep. Each vertex is assembled whole and stored as one struct, which the compiler
// writes with a few wide stores; written field by field (vectorized across k) it took nine scalar
// stores per vertex, and the store port, not the arithmetic, limited the mesher.
void writeRing(MeshVertex* __restrict ring, const float* __restrict cosA, const float* __restrict sinA,
               const float* __restrict uA, int count, glm::vec3 center, glm::vec3 e0, glm::vec3 e1, float r,
               float vCoord, uint32_t color) {
  for (int k = 0; k < count; ++k) {
    const float nx = e0.x * cosA[k] + e1.x * sinA[k];
    const float ny = e0.y * cosA[k] + e1.y * sinA[k];
    const float nz = e0.z * cosA[k] + e1.z * sinA[k];
    ring[k] = MeshVertex{glm::vec3(center.x + r * nx, center.y + r * ny, center.z + r * nz), glm::vec3(nx, ny, nz),
                         glm::vec2(uA[k], vCoord), color};
  }
}

/// Vertices and indices writeBranch writes for these segment counts.
size_t branchVertexCount(int radial, int rings) { return static_cast<size_t>(rings + 1) * static_cast<size_t>(radial + 1) + 1; }
size_t branchIndexCount(int radial, int rings) { return static_cast<size_t>(6 * rings + 3) * static_cast<size_t>(radial); }

// Writes one branch at `v` / `idx` (room for branchVertexCount / branchIndexCount), first vertex
// numbered `base`.
void writeBranch(const Branch& b, const BranchFrame& f, float scale, int radial, int rings, uint32_t color,
                 uint32_t base, MeshVertex* __restrict v, uint32_t* __restrict idx) {
  const float meanD = 0.5f * (b.baseDiameter + b.tipDiameter);
  const float vScale = 1.0f / (std::numbers::pi_v<float> * std::max(meanD, 1e-4f));
  const RingTables& tables = ringTables();
  const float* cosA = tables.cosA[radial];
  const float* sinA = tables.sinA[radial];
  const float* uA = tables.uA[radial];
  const Centerline line(b);
  const Sweep sweep(line, f, scale);
  const auto stride = static_cast<uint32_t>(radial + 1);
  const size_t vertexCount = branchVertexCount(radial, rings);
  glm::vec3 center(0.0f), e0(0.0f), e1(0.0f), tangent(0.0f);
  float s = 0;
  for (int j = 0; j <= rings; ++j) {
    s = b.length * static_cast<float>(j) / static_cast<float>(rings);
    sweep.at(s, center, e0, e1, tangent);
    const float r = 0.5f * scale * (b.baseDiameter + (b.tipDiameter - b.baseDiameter) * (s / b.length));
    const float vCoord = s * vScale;
    MeshVertex* ring = v + static_cast<size_t>(j) * stride;
    writeRing(ring, cosA, sinA, uA, radial + 1, center, e0, e1, r, vCoord, color);
  }
  for (int j = 0; j < rings; ++j) {
    const uint32_t row = base + static_cast<uint32_t>(j) * stride;
    for (int k = 0; k < radial; ++k) {
      const uint32_t a = row + static_cast<uint32_t>(k);
      const uint32_t c = a + stride;
      uint32_t* q = idx + 6 * k;
      q[0] = a, q[1] = a + 1, q[2] = c + 1, q[3] = a, q[4] = c + 1, q[5] = c;
    }
    idx += 6 * radial;
  }
  // Tip cap: a fan to one point so twigs do not look hollow. The last ring is almost always at exactly
  // s = length already, and then its centre and tangent are the tip's (the noise is not free).
  if (s != b.length) sweep.at(b.length, center, e0, e1, tangent);
  const glm::vec3 tip = center + (0.5f * scale * b.tipDiameter) * tangent;
  const auto tipIndex = static_cast<uint32_t>(base + vertexCount - 1);
  v[vertexCount - 1] = MeshVertex{tip, tangent, glm::vec2(0.5f, b.length * vScale), color};
  const uint32_t last = base + static_cast<uint32_t>(rings) * stride;
  for (int k = 0; k < radial; ++k) {
    uint32_t* q = idx + 3 * k;
    q[0] = last + static_cast<uint32_t>(k), q[1] = last + static_cast<uint32_t>(k) + 1, q[2] = tipIndex;
  }
}

/// The pose-independent terms of `leaf` on the branch whose centreline is `line`; `droop` is (cos, sin)
/// of the tree's leaf droop. Everything here is in the branch frame, so the per-frame rotation can be
/// applied afterwards: R (cos(droop) d + 1e-6 r) = cos(droop) (R d) + 1e-6 (R r).
LeafLocal leafLocal(const Centerline& line, const Leaf& leaf, size_t index, glm::vec2 droop) {
  glm::vec3 point;
  glm::mat3 bend;
  line.at(leaf.along, point, bend);
  const glm::vec3 t = bend[2];
  const glm::vec3 radial = bend[0] * std::cos(leaf.azimuth) + bend[1] * std::sin(leaf.azimuth);
  const glm::vec3 dir = std::cos(leaf.pitch) * t + std::sin(leaf.pitch) * radial;
  // The tiny radial term keeps the side defined when the droop turns the leaf onto the tangent.
  return LeafLocal{point, t, droop.x * dir + 1e-6f * radial, bend[0], leaf.size, 0.5f * leaf.width, leaf.color,
                   leafKey(index)};
}

// Writes one leaf quad at `v` (4 vertices) and `idx` (6 indices), first vertex numbered `base`.
// `droopSin` is sin of the tree's leaf droop: how far the leaf direction is pulled towards world -z.
void writeLeaf(const LeafLocal& local, const BranchFrame& f, float scale, float droopSin, float grow, uint32_t base,
               MeshVertex* __restrict v, uint32_t* __restrict idx) {
  const glm::mat3& r = f.rotation;
  const glm::vec3 p = f.origin + scale * (r * local.point);
  const glm::vec3 t = r * local.tangent;
  glm::vec3 u = r * local.lean;  // the leaf direction, not yet unit
  u.z -= droopSin;
  // side = normalize(cross(dir, t)) with dir = u / |u|: cross(u, t) has the same direction, so both
  // square roots can run side by side instead of one after the other (a latency chain per leaf).
  const glm::vec3 c = glm::cross(u, t);
  const float uu = glm::dot(u, u), cc = glm::dot(c, c);
  const glm::vec3 dir = u * (1.0f / std::sqrt(uu));
  // |cross(dir, t)| > 1e-4, squared; else the leaf points along the branch and the frame gives the side.
  const glm::vec3 side = cc > 1e-8f * uu ? c * (1.0f / std::sqrt(cc)) : r * local.across;
  // Unit already: side is a unit vector perpendicular to the unit dir (or, in the fallback, within 1e-4 of it).
  glm::vec3 normal = glm::cross(side, dir);
  if (normal.z < 0.0f) normal = -normal;
  const float len = scale * local.length * grow;
  const glm::vec3 half = (scale * local.halfWidth * grow) * side;
  const glm::vec3 tip = p + len * dir;
  v[0] = MeshVertex{p - half, normal, glm::vec2(0, 0), local.color};
  v[1] = MeshVertex{p + half, normal, glm::vec2(1, 0), local.color};
  v[2] = MeshVertex{tip + half, normal, glm::vec2(1, 1), local.color};
  v[3] = MeshVertex{tip - half, normal, glm::vec2(0, 1), local.color};
  idx[0] = base, idx[1] = base + 1, idx[2] = base + 2, idx[3] = base, idx[4] = base + 2, idx[5] = base + 3;
}

/// The LeafLocal of the leaves of one branch by thinning rank (LeafOrder): read from a cache, or computed
/// on the spot with the function cacheLeaves uses (so both give the same bits).
class BranchLeaves {
 public:
  /// `cache` fits `s` or is null; `source` may name the generator of `s` (LeafSource).
  BranchLeaves(const Skeleton& s, size_t branch, const LeafCache* cache, const LeafSource& source, glm::vec2 droop)
      : s_(s), branch_(branch), first_(s.branches[branch].firstLeaf), cache_(cache), droop_(droop) {
    cachedRanks_ = cache == nullptr ? 0 : cache->headOnly() ? LeafCache::kHeadRanks : kAllRanks;
    const Branch& b = s.branches[branch];
    if (b.leafCount > cachedRanks_) {  // the centreline's per-branch terms and the order, when needed
      line_.emplace(b);
      order_.emplace(b.leafCount, branch);
      if (source.species != nullptr && first_ + b.leafCount > s.leaves.size()) {
        generator_.emplace(*source.species, source.seed, s, static_cast<BranchIndex>(branch));
      }
    }
  }
  /// The leaf of rank m.
  [[nodiscard]] LeafLocal operator[](uint32_t m) const {
    if (m < cachedRanks_) return cache_->at(branch_, m);
    const uint32_t local = order_->leaf(m);
    const size_t j = first_ + local;
    if (generator_) return leafLocal(*line_, (*generator_)(local), j, droop_);
    // A skeleton without its Leaf array and no generator given: a rank the cache does not hold is an empty leaf,
    // never a read past the array.
    if (j >= s_.leaves.size()) return LeafLocal{{}, {0, 0, 1}, {1, 0, 0}, {1, 0, 0}, 0, 0, 0, 1};
    return leafLocal(*line_, s_.leaves[j], j, droop_);
  }

 private:
  const Skeleton& s_;
  size_t branch_;
  uint32_t first_;
  const LeafCache* cache_;
  uint32_t cachedRanks_ = 0;  // ranks below this are read from the cache
  glm::vec2 droop_;
  std::optional<Centerline> line_;
  std::optional<LeafOrder> order_;
  std::optional<BranchLeafGenerator> generator_;  // the branch's leaves generated alone (Leaf array dropped)
};

/// Where the next branch or leaf of one part goes: pointers into the pre-sized buffers and the index of
/// the vertex at `v`.
struct Cursor {
  MeshVertex* v;
  uint32_t* idx;
  uint32_t base;
};

Cursor cursorAt(MeshPart& part, size_t vertex, size_t index) {
  return Cursor{part.vertices.data() + vertex, part.indices.data() + index, static_cast<uint32_t>(vertex)};
}

void putBranch(const Branch& b, const BranchFrame& f, float scale, int radial, int rings, uint32_t color, Cursor& c) {
  writeBranch(b, f, scale, radial, rings, color, c.base, c.v, c.idx);
  const size_t nv = branchVertexCount(radial, rings);
  c.v += nv, c.idx += branchIndexCount(radial, rings), c.base += static_cast<uint32_t>(nv);
}

/// The detail form's segment counts of a branch.
void detailSegments(const Branch& b, int maxRadial, int rings, float trunkD, int& radialOut, int& ringsOut) {
  // Thin branches need fewer sides: scale the count with the diameter relative to the trunk.
  const float rel = std::sqrt(b.baseDiameter / trunkD);
  radialOut = std::clamp(static_cast<int>(std::ceil(static_cast<float>(maxRadial) * rel)), 3, maxRadial);
  const bool straight = b.curvature == 0.0f && b.wobble == 0.0f;
  ringsOut = straight ? 1 : rings;
}

void resizeFor(Mesh& out, const MeshCounts& at, const MeshCounts& add) {
  out.bark.resizeForWrite(at.barkVertices + add.barkVertices, at.barkIndices + add.barkIndices);
  out.leaves.resizeForWrite(at.leafVertices + add.leafVertices, at.leafIndices + add.leafIndices);
}

MeshCounts countsOf(const Mesh& m) {
  return MeshCounts{m.bark.vertices.size(), m.bark.indices.size(), m.leaves.vertices.size(), m.leaves.indices.size()};
}

size_t headLeaves(const Skeleton& s) {
  size_t n = 0;
  for (const Branch& b : s.branches) n += std::min(b.leafCount, LeafCache::kHeadRanks);
  return n;
}

bool cacheFits(const LeafCache& cache, const Skeleton& s) {
  if (cache.headOnly()) {
    const size_t n = s.branches.size();
    return cache.head.size() == n && n > 0 &&
           cache.leaves.size() == cache.head[n - 1] + std::min(s.branches[n - 1].leafCount, LeafCache::kHeadRanks);
  }
  // In constant time, as for a head: the last branch's tail ends where the cache does (the tails are prefix sums
  // of the branches' counts). Called per branch by the rest-mesh writer: a sum over the branches was quadratic.
  const size_t n = s.branches.size();
  if (n == 0 || cache.head.size() != n || cache.tail.size() != n) return false;
  const uint32_t last = s.branches[n - 1].leafCount;
  return cache.leaves.size() == cache.tail[n - 1] + (last - std::min(last, LeafCache::kHeadRanks));
}

/// Calls visit(i, ahead) for every branch i, or for those of `drawn` when given, in order; `ahead` is the
/// branch visited kAhead calls later (or the last one), for prefetching.
template <class Visit>
void forBranches(const Skeleton& s, const std::span<const BranchIndex>* drawn, Visit&& visit) {
  constexpr size_t kAhead = 8;
  if (drawn == nullptr) {
    const size_t n = s.branches.size();
    for (size_t i = 0; i < n; ++i) visit(i, std::min(i + kAhead, n - 1));
    return;
  }
  const size_t n = drawn->size();
  for (size_t k = 0; k < n; ++k) visit((*drawn)[k], (*drawn)[std::min(k + kAhead, n - 1)]);
}

MeshCounts lodCounts(const Skeleton& s, std::span<const BranchLod> lod, const std::span<const BranchIndex>* drawn) {
  MeshCounts c;
  forBranches(s, drawn, [&](size_t i, size_t) {
    const BranchLod& l = lod[i];
    if (l.scale > 0.0f) {
      const int radial = std::clamp<int>(l.radial, 3, kMaxRadial), rings = std::clamp<int>(l.rings, 1, 16);
      c.barkVertices += branchVertexCount(radial, rings);
      c.barkIndices += branchIndexCount(radial, rings);
    }
    const size_t kept = lodLeavesDrawn(s, lod, i);
    c.leafVertices += 4 * kept;
    c.leafIndices += 6 * kept;
  });
  return c;
}

}  // namespace

MeshCounts meshCounts(const Skeleton& s, std::span<const BranchLod> lod) { return lodCounts(s, lod, nullptr); }

MeshCounts meshCounts(const Skeleton& s, std::span<const BranchLod> lod, std::span<const BranchIndex> drawn) {
  return lodCounts(s, lod, &drawn);
}

MeshCounts meshCounts(const Skeleton& s, const MeshDetail& detail) {
  const int maxRadial = std::clamp(detail.radialSegments, 3, 32);
  const int rings = std::clamp(detail.lengthSegments, 1, 16);
  const float trunkD = s.branches.empty() ? 1.0f : s.branches[0].baseDiameter;
  MeshCounts c;
  for (const Branch& b : s.branches) {
    int radial = 3, r = 1;
    detailSegments(b, maxRadial, rings, trunkD, radial, r);
    c.barkVertices += branchVertexCount(radial, r);
    c.barkIndices += branchIndexCount(radial, r);
  }
  const float density = std::clamp(detail.leafDensity, 1e-3f, 1.0f);
  // Over the leaves the branches carry (a skeleton whose Leaf array was dropped holds its first leaf only).
  size_t kept = 0;
  const size_t leaves = skeletonLeafCount(s);
  for (size_t j = 0; j < leaves; ++j) kept += leafKey(j) < density ? 1 : 0;
  c.leafVertices = 4 * kept;
  c.leafIndices = 6 * kept;
  return c;
}

namespace {

void writeLodMesh(const Skeleton& s, std::span<const BranchFrame> frames, float scale, std::span<const BranchLod> lod,
                  const std::span<const BranchIndex>* drawn, const LeafSource& source, const MeshCounts& at, Mesh& out,
                  bool withLeaves = true) {
  const LeafCache* cache = source.cache != nullptr && cacheFits(*source.cache, s) ? source.cache : nullptr;  // this skeleton's
  const glm::vec2 droop(std::cos(s.leafDroop), std::sin(s.leafDroop));
  Cursor bark = cursorAt(out.bark, at.barkVertices, at.barkIndices);
  Cursor leaves = cursorAt(out.leaves, at.leafVertices, at.leafIndices);
  // The whole crown fades with the trunk, so a tree about to be dropped does not lose its foliage at once.
  const float crownFade = lod.empty() ? 0.0f : lod[0].scale;
  forBranches(s, drawn, [&](size_t i, size_t ahead) {
    const BranchLod& l = lod[i];
    const Branch& b = s.branches[i];
    // A far tree's drawn branches are scattered, each read waiting on memory: fetch what a branch ahead
    // will read (its Branch, frame, LOD and first cached leaf; the head index is in a small array read in
    // order, so no dependent miss).
    __builtin_prefetch(&s.branches[ahead]);
    __builtin_prefetch(&frames[ahead]);
    __builtin_prefetch(&lod[ahead]);
    if (cache != nullptr) __builtin_prefetch(cache->leaves.data() + cache->head[ahead]);
    if (l.scale > 0.0f) {
      const BranchFrame f{l.base, frames[i].rotation};
      putBranch(b, f, scale * l.scale, std::clamp<int>(l.radial, 3, kMaxRadial), std::clamp<int>(l.rings, 1, 16),
                s.barkColor, bark);
    }
    // Foliage outlives its twig: the leaves stay where the branch is (not where its fading bark shrinks
    // to), thinned by the branch's density, so a far crown keeps its area after its twigs are dropped.
    const uint32_t kept = withLeaves ? lodLeavesDrawn(s, lod, i) : 0;
    if (kept == 0) return;
    const float offset = LeafOrder::offsetOf(b.leafCount, i);  // keys only: BranchLeaves maps ranks to leaves
    const float t = leafThreshold(l.leafDensity);
    const float grow = crownFade * leafGrow(l.leafDensity);
    const BranchLeaves local(s, i, cache, source, droop);
    for (uint32_t m = 0; m < kept; ++m) {
      const float w = std::max(leafWeight(t, LeafOrder::keyOf(offset, b.leafCount, m)), 0.0f);
      writeLeaf(local[m], frames[i], scale, droop.y, grow * w, leaves.base, leaves.v, leaves.idx);
      leaves.v += 4, leaves.idx += 6, leaves.base += 4;
    }
  });
}

void writeDetailMesh(const Skeleton& s, std::span<const BranchFrame> frames, float scale, const MeshDetail& detail,
                     const LeafCache* cache, const MeshCounts& at, Mesh& out) {
  if (cache != nullptr && !cacheFits(*cache, s)) cache = nullptr;  // not this skeleton's
  const int maxRadial = std::clamp(detail.radialSegments, 3, 32);
  const int rings = std::clamp(detail.lengthSegments, 1, 16);
  const float trunkD = s.branches.empty() ? 1.0f : s.branches[0].baseDiameter;
  Cursor bark = cursorAt(out.bark, at.barkVertices, at.barkIndices);
  for (size_t i = 0; i < s.branches.size(); ++i) {
    int radial = 3, r = 1;
    detailSegments(s.branches[i], maxRadial, rings, trunkD, radial, r);
    putBranch(s.branches[i], frames[i], scale, radial, r, s.barkColor, bark);
  }
  const float density = std::clamp(detail.leafDensity, 1e-3f, 1.0f);
  const float grow = 1.0f / std::sqrt(density);  // keep the total leaf area
  const glm::vec2 droop(std::cos(s.leafDroop), std::sin(s.leafDroop));
  Cursor leaves = cursorAt(out.leaves, at.leafVertices, at.leafIndices);
  for (size_t i = 0; i < s.branches.size(); ++i) {
    // Low-discrepancy thinning by leaf index: the kept set only grows as density rises, so leaves never swap.
    const Branch& b = s.branches[i];
    if (b.leafCount == 0) continue;
    const BranchLeaves local(s, i, cache, LeafSource{}, droop);
    for (uint32_t m = 0; m < b.leafCount; ++m) {
      const LeafLocal leaf = local[m];
      if (leaf.detailKey >= density) continue;
      writeLeaf(leaf, frames[i], scale, droop.y, grow, leaves.base, leaves.v, leaves.idx);
      leaves.v += 4, leaves.idx += 6, leaves.base += 4;
    }
  }
}

}  // namespace

namespace {

/// The first `ranks` thinning ranks of every branch (all of them when `ranks` is at least every branch's leaf
/// count): the head (ranks below kHeadRanks) branch after branch, then the tail (the others) unless `ranks`
/// stops within the head. cacheLeaves and cacheLeafHeads are this with no limit and with kHeadRanks.
/// `leavesOf(i)` gives branch i's leaves by their index j in the branch, as Skeleton::leaves[firstLeaf + j] holds
/// them.
template <class LeavesOf>
void cacheLeafRanks(const Skeleton& s, uint32_t ranks, LeavesOf&& leavesOf, LeafCache& out) {
  constexpr uint32_t kHead = LeafCache::kHeadRanks;
  const bool withTail = ranks > kHead;
  const size_t n = s.branches.size();
  out.head.resize(n);
  if (withTail) {
    out.tail.resize(n);
  } else {
    out.tail.clear();
  }
  uint32_t at = 0;
  for (size_t i = 0; i < n; ++i) {
    out.head[i] = at;
    at += std::min(s.branches[i].leafCount, kHead);
  }
  for (size_t i = 0; withTail && i < n; ++i) {
    out.tail[i] = at;
    at += std::min(s.branches[i].leafCount, ranks) - std::min(s.branches[i].leafCount, kHead);
  }
  out.leaves.resize(at);
  const glm::vec2 droop(std::cos(s.leafDroop), std::sin(s.leafDroop));
  for (size_t i = 0; i < n; ++i) {
    const Branch& b = s.branches[i];
    if (b.leafCount == 0) continue;
    const Centerline line(b);
    const LeafOrder order(b.leafCount, i);
    const auto leaf = leavesOf(i);
    for (uint32_t m = 0; m < std::min(b.leafCount, ranks); ++m) {
      const uint32_t local = order.leaf(m);
      out.leaves[out.slot(i, m)] = leafLocal(line, leaf(local), b.firstLeaf + local, droop);
    }
  }
}

/// Branch i's leaves read from the skeleton's Leaf array.
auto arrayLeaves(const Skeleton& s) {
  return [&s](size_t i) {
    return [&s, first = s.branches[i].firstLeaf](uint32_t j) -> const Leaf& { return s.leaves[first + j]; };
  };
}

/// Branch i's leaves each regenerated alone from the species and seed that generated `s`.
auto generatedLeaves(const Skeleton& s, const SpeciesParams& species, uint32_t seed) {
  return [&s, &species, seed](size_t i) { return BranchLeafGenerator(species, seed, s, static_cast<BranchIndex>(i)); };
}

}  // namespace

void cacheLeafHeads(const Skeleton& s, LeafCache& out) { cacheLeafRanks(s, LeafCache::kHeadRanks, arrayLeaves(s), out); }

void cacheLeafHeads(const Skeleton& s, const SpeciesParams& species, uint32_t seed, LeafCache& out) {
  cacheLeafRanks(s, LeafCache::kHeadRanks, generatedLeaves(s, species, seed), out);
}

void cacheLeaves(const Skeleton& s, LeafCache& out) { cacheLeafRanks(s, kAllRanks, arrayLeaves(s), out); }

void cacheLeaves(const Skeleton& s, const SpeciesParams& species, uint32_t seed, LeafCache& out) {
  cacheLeafRanks(s, kAllRanks, generatedLeaves(s, species, seed), out);
}

size_t skeletonLeafCount(const Skeleton& s) {
  size_t n = 0;
  for (const Branch& b : s.branches) n += b.leafCount;
  return n;
}

size_t leafCacheBytes(const Skeleton& s, bool headOnly) {
  const size_t n = s.branches.size();
  return headOnly ? headLeaves(s) * sizeof(LeafLocal) + n * sizeof(uint32_t)
                  : skeletonLeafCount(s) * sizeof(LeafLocal) + 2 * n * sizeof(uint32_t);
}

void branchLeafLocals(const Skeleton& s, size_t branch, const LeafSource& source, std::span<LeafLocal> out) {
  const glm::vec2 droop(std::cos(s.leafDroop), std::sin(s.leafDroop));
  const LeafCache* cache = source.cache != nullptr && cacheFits(*source.cache, s) ? source.cache : nullptr;
  const BranchLeaves local(s, branch, cache, source, droop);
  for (size_t m = 0; m < out.size(); ++m) out[m] = local[static_cast<uint32_t>(m)];
}

void writeMesh(const Skeleton& s, std::span<const BranchFrame> frames, float scale, std::span<const BranchLod> lod,
               const MeshCounts& at, Mesh& out) {
  writeLodMesh(s, frames, scale, lod, nullptr, LeafSource{}, at, out);
}

void writeMesh(const Skeleton& s, std::span<const BranchFrame> frames, float scale, std::span<const BranchLod> lod,
               std::span<const BranchIndex> drawn, const LeafCache& leaves, const MeshCounts& at, Mesh& out) {
  writeLodMesh(s, frames, scale, lod, &drawn, LeafSource{&leaves}, at, out);
}

void writeMesh(const Skeleton& s, std::span<const BranchFrame> frames, float scale, std::span<const BranchLod> lod,
               std::span<const BranchIndex> drawn, const LeafSource& leaves, const MeshCounts& at, Mesh& out) {
  writeLodMesh(s, frames, scale, lod, &drawn, leaves, at, out);
}

void writeBark(const Skeleton& s, std::span<const BranchFrame> frames, float scale, std::span<const BranchLod> lod,
               std::span<const BranchIndex> drawn, const MeshCounts& at, Mesh& out) {
  writeLodMesh(s, frames, scale, lod, &drawn, LeafSource{}, at, out, false);
}

void writeLeafQuad(const LeafLocal& local, const BranchFrame& f, float scale, float droopSin, float grow,
                   uint32_t base, MeshVertex* v, uint32_t* idx) {
  writeLeaf(local, f, scale, droopSin, grow, base, v, idx);
}

void writeMesh(const Skeleton& s, std::span<const BranchFrame> frames, float scale, const MeshDetail& detail,
               const MeshCounts& at, Mesh& out) {
  writeDetailMesh(s, frames, scale, detail, nullptr, at, out);
}

void writeMesh(const Skeleton& s, std::span<const BranchFrame> frames, float scale, std::span<const BranchLod> lod,
               const LeafCache& leaves, const MeshCounts& at, Mesh& out) {
  writeLodMesh(s, frames, scale, lod, nullptr, LeafSource{&leaves}, at, out);
}

void writeMesh(const Skeleton& s, std::span<const BranchFrame> frames, float scale, const MeshDetail& detail,
               const LeafCache& leaves, const MeshCounts& at, Mesh& out) {
  writeDetailMesh(s, frames, scale, detail, &leaves, at, out);
}

void buildMesh(const Skeleton& s, std::span<const BranchFrame> frames, float scale, std::span<const BranchLod> lod,
               Mesh& out) {
  const MeshCounts at = countsOf(out);
  resizeFor(out, at, meshCounts(s, lod));
  writeLodMesh(s, frames, scale, lod, nullptr, LeafSource{}, at, out);
}

void buildMesh(const Skeleton& s, std::span<const BranchFrame> frames, float scale, const MeshDetail& detail,
               Mesh& out) {
  const MeshCounts at = countsOf(out);
  resizeFor(out, at, meshCounts(s, detail));
  writeDetailMesh(s, frames, scale, detail, nullptr, at, out);
}

void buildMesh(const Skeleton& s, std::span<const BranchFrame> frames, float scale, std::span<const BranchLod> lod,
               const LeafCache& leaves, Mesh& out) {
  const MeshCounts at = countsOf(out);
  resizeFor(out, at, meshCounts(s, lod));
  writeLodMesh(s, frames, scale, lod, nullptr, LeafSource{&leaves}, at, out);
}

void buildMesh(const Skeleton& s, std::span<const BranchFrame> frames, float scale, const MeshDetail& detail,
               const LeafCache& leaves, Mesh& out) {
  const MeshCounts at = countsOf(out);
  resizeFor(out, at, meshCounts(s, detail));
  writeDetailMesh(s, frames, scale, detail, &leaves, at, out);
}

}  // namespace seedwood::core
