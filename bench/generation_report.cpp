#include "bench/generation_report.h"

#include <chrono>
#include <vector>

#include <seedwood/mesh/mesh.h>
#include <seedwood/mesh/mesh_detail.h>
#include <seedwood/skeleton/forward_kinematics.h>
#include <seedwood/skeleton/generate_skeleton.h>
#include <seedwood/skeleton/pose.h>

// Internal: the mesher's entry point at a uniform detail.
#include "mesh/build_mesh.h"

namespace seedwood::bench {

Json generationReport(const core::SpeciesParams& species, const std::string& path) {
  using Clock = std::chrono::steady_clock;
  const auto msSince = [](Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); };
  core::Skeleton s;
  core::Pose pose;
  std::vector<core::BranchFrame> frames;
  core::Mesh mesh;
  size_t vertices = 0, triangles = 0, branches = 0, leaves = 0;
  double skeletonMs = 0, meshMs = 0;
  for (uint32_t seed = 0; seed <= 256; ++seed) {  // seed 0 warms the buffers up and is not counted
    const auto t0 = Clock::now();
    core::generateSkeleton(species, seed == 0 ? 1 : seed, s);
    core::restPose(s, pose);
    core::forwardKinematics(s, pose, core::BranchFrame{}, 1.0f, frames);
    const double ms0 = msSince(t0);
    mesh.clear();
    const auto t1 = Clock::now();
    core::buildMesh(s, frames, 1.0f, core::MeshDetail{}, mesh);
    const double ms1 = msSince(t1);
    if (seed == 0) continue;
    skeletonMs += ms0, meshMs += ms1;
    vertices += mesh.vertexCount(), triangles += mesh.triangleCount();
    branches += s.branches.size(), leaves += s.leaves.size();
  }
  const double trees = 256;
  Json j;
  j["species"] = path;
  j["seeds"] = "1..256";
  j["detail"] = Json{{"radialSegments", core::MeshDetail{}.radialSegments},
                     {"lengthSegments", core::MeshDetail{}.lengthSegments}, {"leafDensity", 1}};
  j["branchesPerTree"] = static_cast<double>(branches) / trees;
  j["leavesPerTree"] = static_cast<double>(leaves) / trees;
  j["verticesPerTree"] = static_cast<double>(vertices) / trees;
  j["trianglesPerTree"] = static_cast<double>(triangles) / trees;
  j["skeletonMsPerTree"] = skeletonMs / trees;
  j["meshMsPerTree"] = meshMs / trees;
  j["msPerTree"] = (skeletonMs + meshMs) / trees;
  j["verticesPerMs"] = static_cast<double>(vertices) / (skeletonMs + meshMs);
  return j;
}

}  // namespace seedwood::bench
