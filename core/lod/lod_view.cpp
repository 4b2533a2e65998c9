// Frustum planes extracted from the view-projection matrix (Gribb & Hartmann 2001) and the
// pixels-per-metre factor κ of docs/model.md §2.7.
#include "lod/lod_view.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

namespace seedwood::core {
namespace {

void extractPlanes(LodView& v) {
  const glm::mat4& m = v.viewProjection;
  auto row = [&m](int r) { return glm::vec4(m[0][r], m[1][r], m[2][r], m[3][r]); };
  const glm::vec4 r0 = row(0), r1 = row(1), r2 = row(2), r3 = row(3);
  const glm::vec4 raw[6] = {r3 + r0, r3 - r0, r3 + r1, r3 - r1, r3 + r2, r3 - r2};
  for (int i = 0; i < 6; ++i) v.planes[i] = raw[i] / glm::length(glm::vec3(raw[i]));
}

}  // namespace

LodView makeLodView(const Camera& c, float widthPx, float heightPx) {
  LodView v;
  v.eye = cameraEye(c);
  v.viewProjection = cameraProjection(c, widthPx / heightPx) * cameraView(c);
  v.viewportHeightPx = heightPx;
  v.kappa = heightPx / (2.0f * std::tan(0.5f * glm::radians(c.fovY)));
  extractPlanes(v);
  return v;
}

LodView makeLodView(const glm::mat4& view, const glm::mat4& projection, float heightPx) {
  LodView v;
  v.eye = glm::vec3(glm::inverse(view)[3]);
  v.viewProjection = projection * view;
  v.viewportHeightPx = heightPx;
  v.kappa = 0.5f * heightPx * projection[1][1];
  extractPlanes(v);
  return v;
}

LodView unculledView(const Camera& c) {
  LodView v = makeLodView(c, 1.0f, 1.0f);
  v.cull = false;
  return v;
}

bool sphereVisible(const LodView& v, const glm::vec3& center, float radius) {
  bool inside = true;
  for (const glm::vec4& p : v.planes) inside &= glm::dot(glm::vec3(p), center) + p.w >= -radius;
  return inside;
}

}  // namespace seedwood::core
