// seedwood [edit FILE]: the editor window on a species or forest (default: the grove preset).
#include <cstdio>
#include <filesystem>
#include <string>

#include "app/window.h"
#include "cli/commands.h"
#include "cli/parse_args.h"
#include "io/load_scene.h"
#include "mesh/build_mesh.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/generate_skeleton.h"

namespace seedwood::editor {
namespace {

/// The default forest: next to the executable's install, else in the source tree it was built from.
std::string defaultPreset() {
  const std::string relative = "presets/forests/grove.json";
  if (std::filesystem::exists(relative)) return relative;
  return std::string(SEEDWOOD_PRESETS_DIR) + "/forests/grove.json";
}

}  // namespace

int runEditorCommand(int argc, char** argv) {
  CLI::App app("Open the editor on a species or forest file.", "seedwood edit");
  std::string file = defaultPreset();
  int frames = 0;
  std::string screenshot;
  app.add_option("FILE", file, "species or forest JSON file")->capture_default_str();
  app.add_option("--frames", frames, "close after this many frames (for tests)");
  app.add_option("--screenshot", screenshot, "with --frames: save the last frame to this PNG");
  if (argc > 0) {
    if (auto code = parseArgs(app, argc, argv)) return *code;
  }

  const auto scene = core::loadSceneFile(file);
  if (!scene) {
    std::fputs(core::formatErrors(scene.errors()).c_str(), stderr);
    return kExitInvalidInput;
  }
  const core::ForestDesc forest = scene.value().forest;

  WindowOptions options;
  options.title = "Seedwood - " + file;
  options.camera = forest.camera;
  options.maxFrames = frames;
  options.screenshotPath = screenshot;
  core::Skeleton skeleton;
  core::Pose pose;
  std::vector<core::BranchFrame> branchFrames;
  const int code = runWindow(options, [&](double, core::Camera&, core::Mesh& mesh) {
    mesh.clear();
    for (const core::TreeInstance& t : forest.trees) {
      core::generateSkeleton(forest.species[t.species].params, t.seed, skeleton);
      core::restPose(skeleton, pose);
      core::forwardKinematics(skeleton, pose, core::instanceFrame(t.transform), t.transform.scale, branchFrames);
      core::buildMesh(skeleton, branchFrames, t.transform.scale, core::MeshDetail{}, mesh);
    }
  });
  if (code == kWindowExitNoDisplay) {
    std::fprintf(stderr, "seedwood: no display to open the editor on; try `seedwood render %s -o out.png`\n",
                 file.c_str());
  }
  return code == kWindowExitOk ? kExitOk : kExitInvalidInput;
}

}  // namespace seedwood::editor
