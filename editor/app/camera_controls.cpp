#include "app/camera_controls.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace seedwood::editor {
namespace {

constexpr float kDegreesPerPixel = 0.3f;
constexpr float kZoomPerStep = 0.88f;

}  // namespace

void orbitCamera(core::Camera& cam, float dxPixels, float dyPixels) {
  cam.yaw = std::fmod(cam.yaw + dxPixels * kDegreesPerPixel, 360.0f);
  cam.pitch = std::clamp(cam.pitch + dyPixels * kDegreesPerPixel, -89.0f, 89.0f);
}

void panCamera(core::Camera& cam, float dxPixels, float dyPixels, float viewportHeight) {
  if (viewportHeight <= 0.0f) return;
  const float yaw = glm::radians(cam.yaw), pitch = glm::radians(cam.pitch);
  const glm::vec3 forward{std::sin(yaw) * std::cos(pitch), std::cos(yaw) * std::cos(pitch), -std::sin(pitch)};
  const glm::vec3 right{std::cos(yaw), -std::sin(yaw), 0.0f};
  const glm::vec3 up = glm::cross(right, forward);
  const float metresPerPixel = 2.0f * cam.distance * std::tan(glm::radians(cam.fovY) * 0.5f) / viewportHeight;
  cam.target += (-dxPixels * right + dyPixels * up) * metresPerPixel;
}

void zoomCamera(core::Camera& cam, float wheelSteps) {
  cam.distance = std::clamp(cam.distance * std::pow(kZoomPerStep, wheelSteps), 0.2f, 5000.0f);
}

}  // namespace seedwood::editor
