#include "skeleton/centerline.h"

#include <cmath>

#include "math/noise.h"

namespace seedwood::core {

glm::mat3 rotationX(float a) {
  const float c = std::cos(a), s = std::sin(a);
  return glm::mat3(1, 0, 0, 0, c, s, 0, -s, c);  // column-major
}
glm::mat3 rotationY(float a) {
  const float c = std::cos(a), s = std::sin(a);
  return glm::mat3(c, 0, -s, 0, 1, 0, s, 0, c);
}
glm::mat3 rotationZ(float a) {
  const float c = std::cos(a), s = std::sin(a);
  return glm::mat3(c, s, 0, -s, c, 0, 0, 0, 1);
}

glm::vec3 centerlinePoint(const Branch& b, float s) {
  const float k = b.curvature;
  float along, side;
  if (std::fabs(k * b.length) < 1e-4f) {
    along = s;
    side = 0.5f * k * s * s;
  } else {
    along = std::sin(k * s) / k;
    side = (1.0f - std::cos(k * s)) / k;
  }
  const float ca = std::cos(b.bendAzimuth), sa = std::sin(b.bendAzimuth);
  glm::vec3 p(side * ca, side * sa, along);
  if (b.wobble > 0.0f) {
    // Zero at the base so the joint stays where the mother puts it.
    const float u = s / b.length;
    const float w = b.wobble * u;
    p.x += w * noise1(b.noisePhase + 2.3f * u);
    p.y += w * noise1(b.noisePhase + 41.7f + 2.3f * u);
  }
  return p;
}

glm::mat3 centerlineRotation(const Branch& b, float s) {
  if (b.curvature == 0.0f) return glm::mat3(1.0f);
  return rotationZ(b.bendAzimuth) * rotationY(b.curvature * s) * rotationZ(-b.bendAzimuth);
}

}  // namespace seedwood::core
