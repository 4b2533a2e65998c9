#pragma once
/// A Forest's running state for save / restore (bitwise round trip): the editor's undo of a simulation
/// and the tests use it. Internal: not installed.
#include <vector>

#include "animation/animate_tree.h"
#include "animation/physical_store.h"
#include "forest/forest.h"
#include "skeleton/pose.h"

namespace seedwood::core {

/// Everything a Forest changes while it runs, for save / restore (bitwise round trip).
struct ForestState {
  std::vector<TreeAnimation> trees;
  std::vector<Pose> poses;
  std::vector<PhysicalEntry> records;
  double lastTime = 0;
};

}  // namespace seedwood::core
