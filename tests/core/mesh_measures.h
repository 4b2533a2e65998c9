#pragma once
// Measures of a mesh for core tests.
#include <cstddef>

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

}  // namespace seedwood::core::test
