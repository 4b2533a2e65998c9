#include "bench/walk.h"

#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace seedwood::bench {
namespace {

core::Camera walkerCamera(glm::vec3 walker, glm::vec3 heading) {
  core::Camera c;
  c.target = walker;
  c.yaw = glm::degrees(std::atan2(-heading.x, heading.y));  // yaw 0 looks along +y
  c.pitch = 8.0f;
  c.distance = 10.0f;
  c.fovY = 60.0f;
  c.farPlane = 250.0f;
  return c;
}

/// The direction from `from` to `to` (+y when they coincide).
glm::vec3 headingOf(glm::vec3 from, glm::vec3 to) {
  const glm::vec3 d = to - from;
  return glm::dot(d, d) > 0.0f ? glm::normalize(d) : glm::vec3(0.0f, 1.0f, 0.0f);
}

}  // namespace

core::Camera Walk::camera(int k) const {
  const float u = frames > 1 ? static_cast<float>(k) / static_cast<float>(frames - 1) : 0.0f;
  return walkerCamera(from + u * (to - from), headingOf(from, to));
}

core::Camera Walk::cameraAt(float metres) const {
  const glm::vec3 heading = headingOf(from, to);
  return walkerCamera(from + metres * heading, heading);
}

Walk walkAcross(const core::ForestDesc& desc, int frames) {
  glm::vec3 lo(0.0f), hi(0.0f);
  for (size_t i = 0; i < desc.trees.size(); ++i) {
    const glm::vec3 p = desc.trees[i].transform.position;
    lo = i == 0 ? p : glm::min(lo, p);
    hi = i == 0 ? p : glm::max(hi, p);
  }
  Walk w;
  w.from = glm::vec3(lo.x + 0.1f * (hi.x - lo.x), lo.y + 0.1f * (hi.y - lo.y), 3.0f);
  w.to = glm::vec3(hi.x - 0.1f * (hi.x - lo.x), hi.y - 0.1f * (hi.y - lo.y), 3.0f);
  w.frames = frames;
  return w;
}

}  // namespace seedwood::bench
