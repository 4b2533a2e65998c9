#pragma once
/// The centreline of a branch in its own frame: a circular arc (curvature, gravitropism) plus a
/// small noise wobble. Children sit on it, the mesher sweeps along it: one function for both.
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "skeleton/skeleton.h"

namespace seedwood::core {

/// Point at arc length s in [0, length] of the branch, in the branch's local frame (base at origin, axis +z).
[[nodiscard]] glm::vec3 centerlinePoint(const Branch& b, float s);
/// Rotation from the branch frame to the local frame of the arc at s (tangent = third column).
[[nodiscard]] glm::mat3 centerlineRotation(const Branch& b, float s);

/// Right-handed rotations about the local x, y and z axes by an angle in radians.
[[nodiscard]] glm::mat3 rotationX(float a);
[[nodiscard]] glm::mat3 rotationY(float a);
[[nodiscard]] glm::mat3 rotationZ(float a);

}  // namespace seedwood::core
