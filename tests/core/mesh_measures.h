#pragma once
// Measures of a mesh for core tests.
#include <cstddef>
#include <cstring>

#include <glm/geometric.hpp>

#include "mesh/mesh.h"

namespace seedwood::core::test {

/// Total area of the triangles of `part`, m².
inline double surfaceArea(const MeshPart& part) {
  double a = 0;
  for (size_t i = 0; i + 2 < part.indices.size(); i += 3) {
    const glm::vec3 p0 = part.vertices[part.indices[i]].position;
    a += 0.5 * glm::length(glm::cross(part.vertices[part.indices[i + 1]].position - p0,
                                      part.vertices[part.indices[i + 2]].position - p0));
  }
  return a;
}

/// Whether two meshes hold the same bytes: vertices (every field, bit for bit) and indices.
inline bool sameMeshBytes(const Mesh& a, const Mesh& b) {
  // memcmp is not given the null data() of an empty buffer (undefined, even for 0 bytes).
  auto sameBytes = [](const void* a, const void* b, size_t n) { return n == 0 || std::memcmp(a, b, n) == 0; };
  auto same = [&](const MeshPart& p, const MeshPart& q) {
    return p.vertices.size() == q.vertices.size() && p.indices.size() == q.indices.size() &&
           sameBytes(p.vertices.data(), q.vertices.data(), p.vertices.size() * sizeof(MeshVertex)) &&
           sameBytes(p.indices.data(), q.indices.data(), p.indices.size() * sizeof(uint32_t));
  };
  return same(a.bark, b.bark) && same(a.leaves, b.leaves);
}

}  // namespace seedwood::core::test
