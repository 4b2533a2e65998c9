#pragma once
// Shared inputs of the micro-benchmarks: one tree of a given species, posed at rest and seen from a
// given distance, with every buffer owned here so the timed loops only write into warm memory.
#include <vector>

#include "bench/mesh_bytes.h"  // meshBytes: what the mesher wrote
#include "lod/lod_view.h"
#include "lod/select_lod.h"
#include "mesh/build_mesh.h"
#include "skeleton/generate_skeleton.h"
#include "../core/test_species.h"

namespace seedwood::bench {

/// A 4-level broad tree (about 250 branches and 2000 leaves): the heavy case for meshing.
inline core::SpeciesParams denseSpecies() {
  core::SpeciesParams s = core::test::naturalSpecies();
  s.levels = 4;
  s.level[3].children = 3;
  return s;
}

/// One posed tree and a camera looking at it from `distance` metres.
struct BenchTree {
  core::Skeleton skeleton;
  core::Pose pose;
  std::vector<core::BranchFrame> frames;
  core::LeafCache leaves;  // as the Forest keeps it per tree
  core::LodView view;

  BenchTree(const core::SpeciesParams& species, uint32_t seed, float distance) {
    core::generateSkeleton(species, seed, skeleton);
    core::restPose(skeleton, pose);
    core::forwardKinematics(skeleton, pose, core::BranchFrame{}, 1.0f, frames);
    core::cacheLeaves(skeleton, leaves);
    core::Camera c;
    c.target = glm::vec3(0.0f, 0.0f, 5.0f);
    c.distance = distance;
    view = core::makeLodView(c, 1920.0f, 1080.0f);
  }
};

}  // namespace seedwood::bench
