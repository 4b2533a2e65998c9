#include "bench/bench_gpu_path.h"

#include <cstdio>

#include <seedwood/parallel/thread_pool.h>

#include "bench/gpu_comparison.h"

namespace seedwood::bench {

Json benchGpuPath(const core::ForestDesc& base, const BenchSettings& settings) {
  core::ThreadPool pool(settings.threads);
  const Walk walk = walkAcross(base, settings.frames);
  const WalkOptions& lod = settings.walk;
  WalkOptions gpuPath = lod;
  gpuPath.gpu = true;
  if (settings.progress) settings.progress("256-tree walk on the GPU path and with CPU meshing");
  const WalkResult gpuWalk = runWalk(base, walk, gpuPath, &pool);
  const WalkResult cpuWalk = runWalk(base, walk, lod, &pool);
  Json j = reportHeader(settings);
  Json g = gpuComparison(gpuWalk, cpuWalk, gpuPath);
  g["cpuMeshing"] = walkReport(cpuWalk);
  g["cpuPerFrame"] = Json::array();
  for (size_t k = 0; k < cpuWalk.builds.size(); ++k) {
    const core::ForestBuildStats& b = cpuWalk.builds[k];
    g["cpuPerFrame"].push_back({cpuWalk.frameMs[k], b.firstBuilds, b.rebuilds, b.leafArrays, b.leafCaches, b.ahead});
  }
  g["perFrame"] = {{"frameMs", gpuWalk.frameMs}, {"updateMs", gpuWalk.updateMs}, {"prepareMs", gpuWalk.meshMs},
                   {"rebuiltTrees", gpuWalk.rebuiltTrees}, {"rebuiltVertices", gpuWalk.rebuiltVertices},
                   {"triangles", gpuWalk.triangles}, {"cpuMeshingFrameMs", cpuWalk.frameMs},
                   {"builds", buildsPerFrame(gpuWalk)}};
  j["gpuPath"] = g;
  return j;
}

std::string gpuPathText(const Json& report) {
  const Json& g = report["gpuPath"];
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "GPU path: %.2f ms/frame (update %.2f, prepare %.2f; p99/median %.2f) against CPU meshing %.2f "
                "(update %.2f, LOD %.2f, mesh %.2f; p99/median %.2f): %.3fx; upload %.3fx\n",
                g["frameMs"].get<double>(), g["updateMs"].get<double>(), g["meshMs"].get<double>(),
                g["stall"]["p99OverMedian"].get<double>(), g["cpuMeshingFrameMs"].get<double>(),
                g["cpuMeshing"]["updateMs"].get<double>(), g["cpuMeshing"]["lodMs"].get<double>(),
                g["cpuMeshing"]["meshMs"].get<double>(), g["cpuMeshing"]["stall"]["p99OverMedian"].get<double>(),
                g["cpuFrameRatio"].get<double>(), g["uploadRatio"].get<double>());
  return buf;
}

}  // namespace seedwood::bench
