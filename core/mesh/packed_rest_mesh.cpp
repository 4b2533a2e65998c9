// The GPU path's compact vertex format (docs/gpu-path.md): quantization by meshoptimizer (meshopt_quantizeUnorm,
// meshopt_quantizeHalf, meshopt_encodeFilterOct); decoding as the shader does (editor/render/shaders.cpp,
// kGlslPackedRest).
#include "mesh/packed_rest_mesh.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/packing.hpp>
#include <meshoptimizer.h>

namespace seedwood::core {
namespace {

/// Octahedral snorm16 pairs of `n` unit vectors read by `vector(k)`, written through `write(k, x, y)`.
template <class Vector, class Write>
void encodeOctahedral(size_t n, Vector vector, Write write) {
  thread_local std::vector<float> in;
  thread_local std::vector<int16_t> out;
  in.resize(4 * n);
  out.resize(4 * n);
  for (size_t k = 0; k < n; ++k) {
    const glm::vec3 v = vector(k);
    in[4 * k] = v.x, in[4 * k + 1] = v.y, in[4 * k + 2] = v.z, in[4 * k + 3] = 0.0f;
  }
  if (n > 0) meshopt_encodeFilterOct(out.data(), n, 4 * sizeof(int16_t), 16, in.data());
  for (size_t k = 0; k < n; ++k) write(k, out[4 * k], out[4 * k + 1]);
}

/// Sizes `v` to exactly n elements, releasing a larger capacity (a packed rest mesh is kept per drawn tree).
template <class V>
void fitExactly(V& v, size_t n) {
  if (v.capacity() != n) {
    V fresh;
    fresh.reserve(n);
    v.swap(fresh);
  }
  v.resize(n);
}

}  // namespace

glm::vec3 PackedRestMesh::position(const uint16_t q[3]) const {
  const glm::vec3 unit(static_cast<float>(q[0]) / 65535.0f, static_cast<float>(q[1]) / 65535.0f,
                       static_cast<float>(q[2]) / 65535.0f);
  return boxMin + unit * boxExtent;
}

glm::vec3 decodeOctahedral(const int16_t e[2]) {
  // GL's snorm: max(c / 32767, -1); then the octahedron folded back over the lower half.
  const float x = std::max(static_cast<float>(e[0]) / 32767.0f, -1.0f);
  const float y = std::max(static_cast<float>(e[1]) / 32767.0f, -1.0f);
  glm::vec3 v(x, y, 1.0f - std::abs(x) - std::abs(y));
  const float t = std::max(-v.z, 0.0f);
  v.x += v.x >= 0.0f ? -t : t;
  v.y += v.y >= 0.0f ? -t : t;
  return glm::normalize(v);
}

float decodeHalf(uint16_t h) { return glm::unpackHalf1x16(h); }

void packRestMesh(const RestMesh& rest, PackedRestMesh& out) {
  beginPackRestMesh(rest, out);
  const Mesh& m = rest.mesh;
  const MeshCounts all{m.bark.vertices.size(), m.bark.indices.size(), 4 * rest.leaves.size(), 6 * rest.leaves.size()};
  packRestMeshRange(rest, MeshCounts{}, all, out);
}

void beginPackRestMesh(const RestMesh& rest, PackedRestMesh& out) {
  const MeshPart& bark = rest.mesh.bark;
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const MeshVertex& v : bark.vertices) lo = glm::min(lo, v.position), hi = glm::max(hi, v.position);
  out.leafReach = 0.0f;
  for (const RestLeaf& l : rest.leaves) {
    lo = glm::min(lo, l.point), hi = glm::max(hi, l.point);
    out.leafReach = std::max(out.leafReach, l.length + l.halfWidth);
  }
  if (lo.x > hi.x) lo = hi = glm::vec3(0.0f);
  out.boxMin = lo;
  out.boxExtent = hi - lo;
  out.droopSin = rest.leaves.empty() ? 0.0f : rest.leaves.front().droopSin;
  out.droopCos = rest.leaves.empty() ? 1.0f : glm::length(rest.leaves.front().lean);
  const bool narrow = bark.vertices.size() <= 65536;
  fitExactly(out.bark, bark.vertices.size());
  fitExactly(out.indices16, narrow ? bark.indices.size() : 0);
  fitExactly(out.indices32, narrow ? 0 : bark.indices.size());
  fitExactly(out.leaves, rest.leaves.size());
}

void packRestMeshRange(const RestMesh& rest, const MeshCounts& from, const MeshCounts& to, PackedRestMesh& out) {
  const MeshPart& bark = rest.mesh.bark;
  // A leaf drooping straight down has no lean: any unit vector times 0.
  const float leanScale = out.droopCos > 1e-6f ? 1.0f / out.droopCos : 0.0f;
  const glm::vec3 inverse(out.boxExtent.x > 0.0f ? 1.0f / out.boxExtent.x : 0.0f,
                          out.boxExtent.y > 0.0f ? 1.0f / out.boxExtent.y : 0.0f,
                          out.boxExtent.z > 0.0f ? 1.0f / out.boxExtent.z : 0.0f);
  const auto quantize = [&](const glm::vec3& p, uint16_t q[3]) {
    const glm::vec3 u = (p - out.boxMin) * inverse;
    for (int a = 0; a < 3; ++a) q[a] = static_cast<uint16_t>(meshopt_quantizeUnorm(u[a], 16));
  };

  const size_t v0 = from.barkVertices, nv = to.barkVertices - from.barkVertices;
  for (size_t v = v0; v < v0 + nv; ++v) {
    const MeshVertex& m = bark.vertices[v];
    PackedBarkVertex& p = out.bark[v];
    quantize(m.position, p.position);
    p.bone = static_cast<uint16_t>(rest.boneOf[rest.barkBranch[v]]);
    p.uv[0] = meshopt_quantizeHalf(m.uv.x);
    p.uv[1] = meshopt_quantizeHalf(m.uv.y);
    p.color = m.color;
  }
  encodeOctahedral(
      nv, [&](size_t v) { return bark.vertices[v0 + v].normal; },
      [&](size_t v, int16_t x, int16_t y) { out.bark[v0 + v].normal[0] = x, out.bark[v0 + v].normal[1] = y; });

  const auto i0 = static_cast<std::ptrdiff_t>(from.barkIndices), i1 = static_cast<std::ptrdiff_t>(to.barkIndices);
  if (!out.indices16.empty()) {
    std::transform(bark.indices.begin() + i0, bark.indices.begin() + i1, out.indices16.begin() + i0,
                   [](uint32_t i) { return static_cast<uint16_t>(i); });
  } else if (!out.indices32.empty()) {
    std::copy(bark.indices.begin() + i0, bark.indices.begin() + i1, out.indices32.begin() + i0);
  }

  const size_t q0 = from.leafVertices / 4, n = to.leafVertices / 4 - q0;
  for (size_t q = q0; q < q0 + n; ++q) {
    const RestLeaf& l = rest.leaves[q];
    PackedLeaf& p = out.leaves[q];
    quantize(l.point, p.point);
    p.bone = static_cast<uint16_t>(rest.boneOf[l.branch]);
    p.length = meshopt_quantizeHalf(l.length);
    p.halfWidth = meshopt_quantizeHalf(l.halfWidth);
    p.color = rest.leafColor[q];
  }
  encodeOctahedral(
      n, [&](size_t q) { return rest.leaves[q0 + q].tangent; },
      [&](size_t q, int16_t x, int16_t y) { out.leaves[q0 + q].tangent[0] = x, out.leaves[q0 + q].tangent[1] = y; });
  encodeOctahedral(
      n, [&](size_t q) { return leanScale > 0.0f ? rest.leaves[q0 + q].lean * leanScale : glm::vec3(0, 0, 1); },
      [&](size_t q, int16_t x, int16_t y) { out.leaves[q0 + q].lean[0] = x, out.leaves[q0 + q].lean[1] = y; });
  encodeOctahedral(
      n, [&](size_t q) { return rest.leaves[q0 + q].across; },
      [&](size_t q, int16_t x, int16_t y) { out.leaves[q0 + q].across[0] = x, out.leaves[q0 + q].across[1] = y; });
}

}  // namespace seedwood::core
