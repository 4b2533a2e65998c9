#include "app/walk_mode.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace seedwood::editor {

namespace {
constexpr float kDegreesPerPixel = 0.2f;
constexpr float kLookLimit = 80.0f;
constexpr float kLookDistance = 1.0f;  // m from the eye to the camera's target
}  // namespace

void enterWalk(WalkState& w, const core::Camera& camera) {
  w.orbit = camera;
  const glm::vec3 eye = core::cameraEye(camera);
  w.position = {eye.x, eye.y};
  w.heading = camera.yaw;
  w.look = 0.0f;
  w.active = true;
}

void stepWalk(WalkState& w, const WalkInput& in, float dt) {
  w.heading = std::fmod(w.heading + kDegreesPerPixel * in.lookPixels.x + 360.0f, 360.0f);
  w.look = std::clamp(w.look - kDegreesPerPixel * in.lookPixels.y, -kLookLimit, kLookLimit);
  if (in.wheel != 0.0f) w.speed = std::clamp(w.speed * std::pow(1.25f, in.wheel), 0.2f, 20.0f);
  const float h = glm::radians(w.heading);
  const glm::vec2 forward{std::sin(h), std::cos(h)}, right{std::cos(h), -std::sin(h)};
  glm::vec2 move = forward * (static_cast<float>(in.forward) - static_cast<float>(in.back)) +
                   right * (static_cast<float>(in.right) - static_cast<float>(in.left));
  if (glm::length(move) > 0.0f) move = glm::normalize(move);
  w.position += move * (w.speed * (in.run ? 3.0f : 1.0f) * std::max(dt, 0.0f));
}

core::Camera walkCamera(const WalkState& w, const core::Camera& like) {
  core::Camera c = like;
  c.yaw = w.heading;
  c.pitch = -w.look;  // a camera's pitch raises the eye above the target: looking down
  c.distance = kLookDistance;
  const float yaw = glm::radians(c.yaw), pitch = glm::radians(c.pitch);
  const glm::vec3 back{-std::sin(yaw) * std::cos(pitch), -std::cos(yaw) * std::cos(pitch), std::sin(pitch)};
  const glm::vec3 eye{w.position.x, w.position.y, w.eyeHeight};
  c.target = eye - kLookDistance * back;  // so that cameraEye(c) is the walker's eye
  c.nearPlane = std::min(like.nearPlane, 0.05f);
  return c;
}

core::Camera leaveWalk(WalkState& w) {
  w.active = false;
  return w.orbit;
}

}  // namespace seedwood::editor
