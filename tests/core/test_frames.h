#pragma once
// Frames of test skeletons for core tests.
#include <vector>

#include "skeleton/forward_kinematics.h"
#include "skeleton/pose.h"
#include "skeleton/skeleton.h"

namespace seedwood::core::test {

/// World frames of `s` in its rest pose, at the origin, scale 1.
inline std::vector<BranchFrame> restFrames(const Skeleton& s) {
  Pose pose;
  restPose(s, pose);
  std::vector<BranchFrame> frames;
  forwardKinematics(s, pose, BranchFrame{}, 1.0f, frames);
  return frames;
}

}  // namespace seedwood::core::test
