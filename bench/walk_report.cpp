#include "bench/walk_report.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "bench/median.h"

namespace seedwood::bench {
namespace {

Json memorySplit(const core::ForestMemory& f, size_t meshBytes) {
  return Json{{"skeletons", f.skeletons}, {"leafCaches", f.leafCaches}, {"animation", f.animation},
              {"meshBuffers", f.meshBuffers + meshBytes}, {"outputMesh", meshBytes}, {"other", f.other},
              {"residentTrees", f.residentTrees}, {"leafCachedTrees", f.leafCachedTrees}};
}

/// Runtime memory of the forest from its buffers' capacities (Forest::memoryUse) plus the output mesh (and the
/// GPU path's rest meshes): peak over the walk and steady (after its last frame); the process's resident size
/// over the walk as the OS saw it (peak and at the end, less the size before the forest).
Json memoryReport(const WalkResult& r) {
  const core::ForestMemory& m = r.steadyMemory;
  const double steady = static_cast<double>(m.total() + r.steadyMeshBytes);
  Json mem;
  mem["peakBytes"] = *std::max_element(r.memoryBytes.begin(), r.memoryBytes.end());
  mem["steadyBytes"] = steady;
  mem["bytesPerTree"] = r.trees > 0 ? steady / static_cast<double>(r.trees) : 0.0;
  mem["steady"] = memorySplit(m, r.steadyMeshBytes);
  mem["peak"] = memorySplit(r.peakMemory, r.peakMeshBytes);
  mem["peakFrame"] = r.peakFrame;
  mem["peakAnimatedTrees"] = r.peakAnimated;
  mem["peakMeshedTrees"] = r.peakMeshed;
  mem["rssPeakBytes"] = static_cast<double>(r.rssPeak) - static_cast<double>(r.rssStart);
  mem["rssSteadyBytes"] = static_cast<double>(r.rssEnd) - static_cast<double>(r.rssStart);
  return mem;
}

/// Stalls: frames after the first against their median (the camera walks into new areas all along), and the
/// slowest later frames with what the forest built in them (the work behind a stall). Needs 3 frames or more.
Json stallReport(const WalkResult& r) {
  std::vector<double> later(r.frameMs.begin() + 1, r.frameMs.end());
  const double med = median(later);
  std::sort(later.begin(), later.end());
  const double p99 = later[static_cast<size_t>(0.99 * static_cast<double>(later.size() - 1))];
  Json stall = {{"firstFrameMs", r.frameMs.front()}, {"p99Ms", p99}, {"maxMs", later.back()},
                {"p99OverMedian", med > 0 ? p99 / med : 0.0}, {"maxOverMedian", med > 0 ? later.back() / med : 0.0},
                {"firstFrameTriangles", r.trianglesPerFrame.empty() ? 0 : r.trianglesPerFrame.front()}};
  std::vector<size_t> slow(r.frameMs.size() - 1);
  std::iota(slow.begin(), slow.end(), size_t{1});
  std::stable_sort(slow.begin(), slow.end(), [&](size_t a, size_t b) { return r.frameMs[a] > r.frameMs[b]; });
  Json worst = Json::array();
  for (size_t k = 0; k < std::min<size_t>(5, slow.size()); ++k) {
    const size_t f = slow[k];
    const core::ForestBuildStats& b = r.builds[f];
    worst.push_back({{"frame", f}, {"ms", r.frameMs[f]}, {"overMedian", med > 0 ? r.frameMs[f] / med : 0.0},
                     {"firstBuilds", b.firstBuilds}, {"rebuilds", b.rebuilds}, {"leafArrays", b.leafArrays},
                     {"leafCaches", b.leafCaches}, {"ahead", b.ahead}});
  }
  stall["slowest"] = worst;
  return stall;
}

Json buildTotals(const WalkResult& r) {
  core::ForestBuildStats sum;
  for (const core::ForestBuildStats& b : r.builds) {
    sum.firstBuilds += b.firstBuilds, sum.rebuilds += b.rebuilds, sum.leafArrays += b.leafArrays;
    sum.leafCaches += b.leafCaches, sum.ahead += b.ahead;
  }
  return {{"firstBuilds", sum.firstBuilds}, {"rebuilds", sum.rebuilds}, {"leafArrays", sum.leafArrays},
          {"leafCaches", sum.leafCaches}, {"ahead", sum.ahead}};
}

double mean(const std::vector<double>& v) {
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

}  // namespace

Json buildsPerFrame(const WalkResult& r) {
  Json frames = Json::array();
  for (const core::ForestBuildStats& b : r.builds) {
    frames.push_back({b.firstBuilds, b.rebuilds, b.leafArrays, b.leafCaches, b.ahead});
  }
  return frames;
}

Json walkReport(const WalkResult& r) {
  Json j;
  j["frameMs"] = median(r.frameMs);
  j["updateMs"] = median(r.updateMs);
  j["lodMs"] = median(r.lodMs);
  j["meshMs"] = median(r.meshMs);
  j["triangles"] = median(r.triangles);
  j["vertices"] = median(r.vertices);
  j["meshBytesPerSecond"] = median(r.bytesPerSecond);
  j["branches"] = {{"physical", median(r.physical)}, {"procedural", median(r.procedural)}, {"fixed", median(r.fixed)}};
  j["maxPhysicalBranches"] = r.physical.empty() ? 0.0 : *std::max_element(r.physical.begin(), r.physical.end());
  j["culledTrees"] = median(r.culledTrees);
  j["uploadBytesPerFrame"] = median(r.uploadBytes);
  j["meshUploadBytesPerFrame"] = median(r.meshUploadBytes);
  j["paletteBytesPerFrame"] = median(r.paletteBytes);
  j["meanUploadBytesPerFrame"] = mean(r.uploadBytes);
  j["rebuiltTreesPerFrame"] = median(r.rebuiltTrees);
  if (!r.memoryBytes.empty()) j["memory"] = memoryReport(r);
  if (r.frameMs.size() > 2) {
    j["stall"] = stallReport(r);
    j["builds"] = buildTotals(r);
  }
  return j;
}

Json budgetReport(const WalkResult& r, size_t target) {
  const auto deviation = [&](size_t k) {
    return std::fabs(static_cast<double>(r.trianglesPerFrame[k]) / static_cast<double>(target) - 1.0);
  };
  int settledFrom = -1;
  for (int k = static_cast<int>(r.trianglesPerFrame.size()) - 1; k >= 0; --k) {
    if (deviation(static_cast<size_t>(k)) > 0.10) break;
    settledFrom = k;
  }
  double worst = 0;
  for (size_t k = 5; k < r.trianglesPerFrame.size(); ++k) worst = std::max(worst, deviation(k));
  return Json{{"target", target}, {"withinTenPercentFromFrame", settledFrom}, {"maxDeviationAfterFrame5", worst}};
}

}  // namespace seedwood::bench
