// seedwood render FILE -o OUT.png: a species (one tree, framed) or a forest, rendered offscreen
// through OSMesa by the same renderer the editor draws with.
#include <cstdio>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/parse_args.h"
#include "forest/forest.h"
#include "io/forest_io.h"
#include "io/load_scene.h"
#include "lod/lod_budget.h"
#include "lod/lod_view.h"
#include "render/render_to_png.h"

namespace seedwood::editor {

int runRenderCommand(int argc, char** argv) {
  CLI::App app("Render a species (one tree, framed) or a forest to a PNG, headless (OSMesa).", "seedwood render");
  std::string file, output;
  int width = 1280, height = 720;
  uint32_t seed = 1;
  std::vector<float> orbit, target;
  float fov = 0;
  bool noShadows = false;
  double time = 0;
  size_t budget = 0;
  app.add_option("FILE", file, "species or forest JSON file")->required();
  app.add_option("-o,--output", output, "PNG file to write")->required();
  app.add_option("--width", width, "image width in pixels")->check(CLI::Range(16, 8192))->capture_default_str();
  app.add_option("--height", height, "image height in pixels")->check(CLI::Range(16, 8192))->capture_default_str();
  app.add_option("--seed", seed, "seed of the tree when FILE is a species")->capture_default_str();
  app.add_option("--camera", orbit, "orbit camera: YAW,PITCH,DISTANCE (degrees, degrees in [-89, 89], metres > 0)")
      ->delimiter(',')->expected(3)->check(finiteIn(-core::kMaxCoordinate, core::kMaxCoordinate));
  app.add_option("--target", target, "point looked at: X,Y,Z (metres)")
      ->delimiter(',')->expected(3)->check(finiteIn(-core::kMaxCoordinate, core::kMaxCoordinate));
  app.add_option("--fov", fov, "vertical field of view, degrees")->check(finiteIn(5, 120));
  app.add_flag("--no-shadows", noShadows, "disable sun shadows");
  app.add_option("--time", time, "animate the forest's wind up to this time first, seconds (0: rest pose)")
      ->check(finiteIn(0, 3600));
  app.add_option("--budget", budget, "triangle budget for levels of detail (0: every tree at full detail)");
  if (auto code = parseArgs(app, argc, argv)) return *code;
  if (orbit.size() == 3 && !(orbit[1] >= -89 && orbit[1] <= 89 && orbit[2] >= core::kMinCameraDistance)) {
    std::fprintf(stderr, "seedwood render: --camera: the pitch must be in [-89, 89] and the distance at least %g\n",
                 core::kMinCameraDistance);
    return kExitUsage;
  }

  const auto scene = loadSceneOrReport(file, seed);
  if (!scene) return kExitInvalidInput;
  const core::ForestDesc& forest = scene->forest;
  core::Camera cam = forest.camera;
  if (orbit.size() == 3) {
    cam.yaw = orbit[0];
    cam.pitch = orbit[1];
    cam.distance = orbit[2];
  }
  if (target.size() == 3) cam.target = {target[0], target[1], target[2]};
  if (fov > 0) cam.fovY = fov;

  // The wind is a pure function of time, but physics and LOD transitions are not: play up to `time`.
  core::Forest live(forest);
  constexpr double kStep = 1.0 / 60.0;
  const int steps = static_cast<int>(time / kStep + 0.5);
  for (int i = 1; i <= steps; ++i) live.update(i * kStep, kStep, core::unculledView(cam));
  core::Mesh mesh;
  float factor = 0;
  if (budget == 0) {
    live.appendMesh(core::unculledView(cam), core::MeshDetail{}, mesh);
  } else {
    // The same-frame budget loop settles G within a few passes; a few frames make it exact.
    const core::LodView view = core::makeLodView(cam, static_cast<float>(width), static_cast<float>(height));
    core::LodBudget lod;
    lod.targetTriangles = budget;
    for (int i = 0; i < 4; ++i) {
      mesh.clear();
      live.appendMesh(view, &lod, mesh);
    }
    factor = lod.factor;
  }
  RenderSettings settings;
  settings.shadows = !noShadows;
  std::string error;
  if (!renderToPng(mesh, cam, settings, width, height, output, &error)) {
    std::fprintf(stderr, "seedwood render: %s\n", error.c_str());
    return kExitInvalidInput;
  }
  std::printf("%s: %zu trees, %zu triangles (bark %zu, leaves %zu)", file.c_str(), forest.trees.size(),
              mesh.triangleCount(), mesh.bark.indices.size() / 3, mesh.leaves.indices.size() / 3);
  if (budget != 0) std::printf(", LOD factor G %.3f", static_cast<double>(factor));
  std::printf(" -> %s\n", output.c_str());
  return kExitOk;
}

}  // namespace seedwood::editor
