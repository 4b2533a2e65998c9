// seedwood [edit FILE]: the editor on a species or forest (default: the grove preset), in a window, or
// headless (OSMesa) for screenshots.
#include <cstdio>
#include <algorithm>
#include <cstdlib>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "app/app.h"
#include "app/headless_host.h"
#include "app/script/script_runner.h"
#include "app/theme.h"
#include "app/window.h"
#include "cli/commands.h"
#include "cli/parse_args.h"
#include <glm/common.hpp>

#include "forest/picking.h"
#include "render/gl.h"
#include "render/image_io.h"

namespace seedwood::editor {
namespace {

/// The default forest: next to the executable's install, else in the source tree it was built from.
std::string defaultPreset() {
  const std::string relative = "presets/forests/grove.json";
  if (std::filesystem::exists(relative)) return relative;
  return std::string(SEEDWOOD_PRESETS_DIR) + "/forests/grove.json";
}

/// What the command line asked for.
struct EditorArgs {
  std::string file;
  int frames = 0;
  std::string screenshot;
  int width = 1600, height = 900;
  bool headless = false;
  bool demoGrab = false;
  std::string select;  ///< "tree:N" or "wind:N"
  float uiScale = 0.0f;  ///< 0: the monitor's content scale in a window, 1 headless
  int lodBudget = 0;   ///< > 0: the viewport starts with levels of detail held to this many triangles
  std::string script;  ///< a script of steps to run (docs/scripting.md)
  std::string benchJson;  ///< headless: write per-frame timings (median, p95) here
  bool fullDetail = false;  ///< no levels of detail: every tree at full detail (reference images)
  bool cpuPath = false;     ///< mesh on the CPU every frame instead of the GPU path
  double autosaveSeconds = 0;  ///< > 0: autosave unsaved work every this many seconds (headless too)
  unsigned threads = 0;        ///< > 0: the forest runs on this many threads (0: editorThreads())
};

/// Median and 95th percentile of `v` (sorted in place).
nlohmann::json percentiles(std::vector<double>& v) {
  if (v.empty()) return {{"median", 0.0}, {"p95", 0.0}};
  std::sort(v.begin(), v.end());
  const auto at = [&](double q) { return v[std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size() - 1) + 0.5))]; };
  const auto round1 = [](double x) { return std::round(x * 100.0) / 100.0; };
  return {{"median", round1(at(0.5))}, {"p95", round1(at(0.95))}};
}

/// Loads the script of `args`, or reports its errors; nullopt when there is none or it failed (`*code`).
std::optional<ScriptRunner> loadScript(const EditorArgs& args, int* code) {
  *code = kExitOk;
  if (args.script.empty()) return std::nullopt;
  auto steps = loadScriptFile(args.script);
  if (!steps) {
    std::fputs(core::formatErrors(steps.errors()).c_str(), stderr);
    *code = kExitInvalidInput;
    return std::nullopt;
  }
  return ScriptRunner(std::move(steps).value(), args.script);
}

/// The exit code of a script that ran: 1 with its message when a step failed.
int scriptExit(const ScriptRunner& script) {
  if (!script.failed()) return kExitOk;
  std::fprintf(stderr, "%s\n", script.error().c_str());
  return kExitInvalidInput;
}

void applyViewArgs(const EditorArgs& args, App& app) {
  if (args.threads > 0) {
    app.jobs = std::make_unique<core::ThreadPool>(args.threads);
    useJobSystem(app.scene, app.jobs.get());
  }
  if (args.fullDetail) {
    app.view.lod.enabled = false;
    if (args.autosaveSeconds > 0.0) {
      app.autosave.enabled = true;
      app.autosave.intervalSeconds = args.autosaveSeconds;
    }
    return;
  }
  if (args.autosaveSeconds > 0.0) {
    app.autosave.enabled = true;
    app.autosave.intervalSeconds = args.autosaveSeconds;
  }
  useInteractiveDefaults(app);
  if (args.cpuPath) app.view.lod.gpuPath = false;
  if (args.lodBudget <= 0) return;
  app.view.lod.adaptive = false;  // a fixed budget, as asked
  app.view.lod.triangleBudget = args.lodBudget;
}

/// A screen point on a branch of depth 2 (else 1) nearest the middle of the viewport, for the grab demo.
bool findGrabPoint(const App& app, glm::vec2& out) {
  const glm::vec2 size = app.view.viewportSize;
  float best = 1e30f;
  for (int y = 1; y < 120; ++y) {
    for (int x = 1; x < 160; ++x) {
      // Whole screen pixels, as ImGui floors the mouse position.
      const glm::vec2 screen = glm::floor(app.view.viewportOrigin +
                                          glm::vec2(size.x * static_cast<float>(x) / 160.0f, size.y * static_cast<float>(y) / 120.0f));
      const glm::vec2 px = screen - app.view.viewportOrigin;
      const core::Ray ray = core::cameraRay(app.view.camera, px.x, px.y, size.x, size.y);
      const auto hit = core::pickBranch(app.scene.forest, ray);
      if (!hit) continue;
      const int depth = app.scene.forest.skeleton(hit->tree).branches[hit->branch].depth;
      // Prefer depth-2 branches: supple enough to bend visibly under the grab spring.
      const float d = glm::length(px - 0.5f * size) + (depth == 2 ? 0.0f : size.x);
      if (depth >= 1 && depth <= 2 && d < best) {
        best = d;
        out = screen;
      }
    }
  }
  return best < 1e30f;
}

int runHeadless(const EditorArgs& args) {
  HeadlessHost host;
  std::string error;
  if (!host.create(args.width, args.height, &error, chooseUiScale(args.uiScale, 1.0f))) {
    std::fprintf(stderr, "seedwood: %s\n", error.c_str());
    return kExitInvalidInput;
  }
  App& app = host.app();
  if (!openInApp(app, args.file)) {
    std::fputs(app.messages.modalText.c_str(), stderr);
    return kExitInvalidInput;
  }
  if (!app.document.repairs.empty()) {
    std::fprintf(stderr, "seedwood: %s\n%s", app.messages.modalTitle.c_str(), app.messages.modalText.c_str());
  }
  applyViewArgs(args, app);
  // Headless runs are for looking (screenshots, scripts): full-quality images. Only the benchmark measures
  // the interactive cheap mode a software renderer uses while things move.
  if (args.benchJson.empty()) app.view.quality.cheapWhileMoving = false;
  if (!args.select.empty()) {
    const bool tree = args.select.rfind("tree:", 0) == 0, wind = args.select.rfind("wind:", 0) == 0;
    const auto index = static_cast<uint32_t>(std::strtoul(args.select.c_str() + 5, nullptr, 10));
    const core::ForestDesc& f = app.document.forest;
    if (tree && index < f.trees.size()) app.selection = {Selection::Kind::Tree, index, f.trees[index].species};
    if (wind && index < f.winds.size()) app.selection = {Selection::Kind::Wind, index, 0};
  }
  int code = kExitOk;
  std::optional<ScriptRunner> script = loadScript(args, &code);
  if (code != kExitOk) return code;
  if (args.benchJson.empty()) host.warmUp();  // complete screenshots from the first counted frame
  if (script) {
    host.setScript(&*script);
    // The script runs until it quits (or fails); --frames, if given, bounds it.
    const long limit = args.frames > 0 ? args.frames : 10000000L;
    for (long k = 0; k < limit && !script->done() && !app.quit; ++k) host.frame();
    host.setScript(nullptr);
    if (!script->done() && !script->failed()) {
      std::fprintf(stderr, "%s: stopped after %d frames at step %zu\n", args.script.c_str(), args.frames, script->stepIndex());
    }
    if (!args.screenshot.empty() && !writePng(args.screenshot, host.width(), host.height(), host.readRgba(), &error)) {
      std::fprintf(stderr, "seedwood: screenshot failed: %s\n", error.c_str());
      return kExitInvalidInput;
    }
    return scriptExit(*script);
  }
  if (!args.benchJson.empty()) {
    app.stats.finishGl = true;
    const int budgetStart = app.view.lod.triangleBudget;
    std::vector<double> frame, update, mesh, viewport, uploaded;
    size_t shadowsReused = 0, imagesKept = 0;
    const int warmup = std::min(10, args.frames / 5);
    for (int k = 0; k < args.frames; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      const int skippedBefore = app.view.quality.framesSkipped;
      host.frame();
      const bool skipped = app.view.quality.framesSkipped != skippedBefore;
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      if (k < warmup) continue;
      frame.push_back(ms);
      update.push_back(app.stats.updateMs);
      mesh.push_back(app.stats.meshMs);
      viewport.push_back(app.stats.viewportMs);
      uploaded.push_back(skipped ? 0.0 : static_cast<double>(app.renderer.stats().uploadedBytes));
      shadowsReused += !skipped && app.renderer.stats().shadowReused ? 1 : 0;
      imagesKept += skipped ? 1 : 0;
    }
    nlohmann::json out;
    out["file"] = args.file;
    out["width"] = args.width;
    out["height"] = args.height;
    out["frames"] = frame.size();
    out["warmupFrames"] = warmup;
    const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    out["renderer"] = renderer ? renderer : "";
    out["threads"] = app.jobs->threadCount();
    out["lod"] = {{"enabled", app.view.lod.enabled}, {"adaptive", app.view.lod.adaptive},
                  {"targetMs", app.view.lod.targetMs}, {"budgetStart", budgetStart},
                  {"budgetEnd", app.view.lod.triangleBudget}};
    out["triangles"] = app.scene.triangles;
    out["samples"] = app.view.quality.samplesUsed;
    out["shadowMapSize"] = app.view.render.shadows ? app.view.render.shadowMapSize : 0;
    out["gpuPath"] = app.scene.gpuDrawn;
    out["uploadedBytes"] = percentiles(uploaded);
    out["shadowPassesSkipped"] = shadowsReused;
    out["viewportImagesKept"] = imagesKept;
    out["renderScale"] = app.view.quality.scaleUsed;
    std::vector<double> fps;
    for (double ms : frame) fps.push_back(1000.0 / ms);
    out["frame_ms"] = percentiles(frame);
    out["fps_median"] = std::round(percentiles(fps)["median"].get<double>() * 10.0) / 10.0;
    out["update_ms"] = percentiles(update);
    out["mesh_ms"] = percentiles(mesh);
    out["upload_gl_ms"] = percentiles(viewport);
    std::ofstream file(args.benchJson);
    file << out.dump(2) << "\n";
    if (!file) {
      std::fprintf(stderr, "seedwood: cannot write %s\n", args.benchJson.c_str());
      return kExitInvalidInput;
    }
    std::printf("%s\n", out.dump().c_str());
    return kExitOk;
  }
  const int frames = std::max(args.frames, 1);
  const int grabStart = frames / 2;
  glm::vec2 press{0.0f};
  bool grabbing = false;
  for (int k = 0; k < frames; ++k) {
    HeadlessInput input;
    if (args.demoGrab && k == grabStart) grabbing = findGrabPoint(app, press);
    if (grabbing && k >= grabStart) {
      // Hover at the point, press there on the next frame, then drag away over 60 % of the remaining frames.
      const float u = std::clamp(static_cast<float>(k - grabStart - 1) / std::max(1.0f, 0.6f * (frames - grabStart)), 0.0f, 1.0f);
      input.mouse = press + u * glm::vec2(app.view.viewportSize.x * 0.07f, -app.view.viewportSize.y * 0.05f);
      input.buttons[0] = k > grabStart;  // press on the frame after the cursor arrives
      input.ctrl = true;
    }
    host.frame(input);
  }
  if (args.demoGrab && !app.view.grab.active) std::fprintf(stderr, "seedwood: --demo-grab found no branch to grab\n");
  if (!args.screenshot.empty() && !writePng(args.screenshot, host.width(), host.height(), host.readRgba(), &error)) {
    std::fprintf(stderr, "seedwood: screenshot failed: %s\n", error.c_str());
    return kExitInvalidInput;
  }
  return kExitOk;
}

}  // namespace

int runEditorCommand(int argc, char** argv) {
  CLI::App cli("Open the editor on a species or forest file.", "seedwood edit");
  EditorArgs args;
  args.file = defaultPreset();
  cli.add_option("FILE", args.file, "species or forest JSON file")->capture_default_str();
  cli.add_option("--frames", args.frames, "close after this many frames (tests, screenshots)")->check(CLI::Range(0, 1000000));
  cli.add_option("--screenshot", args.screenshot, "with --frames: save the last frame to this PNG");
  cli.add_option("--width", args.width, "window width in pixels")->check(CLI::Range(320, 8192));
  cli.add_option("--height", args.height, "window height in pixels")->check(CLI::Range(240, 8192));
  cli.add_option("--ui-scale", args.uiScale, "font and spacing scale (default: the monitor's content scale; 1 headless)")->check(CLI::Range(0.5f, 3.0f));
  cli.add_flag("--headless", args.headless, "no window: run the frames offscreen (OSMesa); needs --frames or --script");
  cli.add_option("--bench-json", args.benchJson, "headless: run --frames N and write the frame times (median, p95 ms of "
                 "the frame, update, mesh, upload + GL) to this JSON file");
  cli.add_flag("--full-detail", args.fullDetail, "every tree at full detail (no levels of detail)");
  cli.add_option("--autosave", args.autosaveSeconds,
                 "autosave unsaved work to a recovery file every this many seconds (window default 30; headless: off)")
      ->check(CLI::Range(0.01, 86400.0));
  cli.add_flag("--cpu-path", args.cpuPath, "mesh every tree on the CPU each frame instead of the GPU path (docs/gpu-path.md)");
  cli.add_option("--script", args.script, "run this JSON list of steps (docs/scripting.md); exits 1 at a failing step");
  cli.add_option("--select", args.select, "headless: select tree:N or wind:N first (screenshots)");
  cli.add_flag("--demo-grab", args.demoGrab, "headless: grab a branch half-way and drag it (for screenshots)");
  cli.add_option("--lod", args.lodBudget, "start the viewport with levels of detail held to this many triangles")
      ->check(CLI::Range(1000, 100000000));
  cli.add_option("--threads", args.threads, "threads the forest runs on (default: the machine's, at most 8)")
      ->check(CLI::Range(1u, 256u));
  if (argc > 0) {
    if (auto code = parseArgs(cli, argc, argv)) return *code;
  }
  if ((args.headless || args.demoGrab) && args.frames <= 0 && args.script.empty()) {
    std::fputs("seedwood edit: --headless and --demo-grab need --frames N (or --script)\n", stderr);
    return kExitUsage;
  }
  // The command line reports a file that does not open and stops; one with species values out of range
  // opens for repair (app/document.h).
  const auto probe = openDocument(args.file);
  if (!probe) {
    std::fputs(core::formatErrors(probe.errors()).c_str(), stderr);
    return kExitInvalidInput;
  }
  if (args.headless || args.demoGrab) return runHeadless(args);

  WindowOptions options;
  options.title = "Seedwood - " + args.file;
  options.width = args.width;
  options.height = args.height;
  options.maxFrames = args.frames;
  options.screenshotPath = args.screenshot;
  options.uiScale = args.uiScale;
  int scriptCode = kExitOk;
  std::optional<ScriptRunner> script = loadScript(args, &scriptCode);
  if (scriptCode != kExitOk) return scriptCode;
  options.script = script ? &*script : nullptr;
  App app;
  applyViewArgs(args, app);
  const int code = runWindow(options, app, args.file);
  if (code == kWindowExitNoDisplay && (args.frames > 0 || script)) return runHeadless(args);
  if (script && code == kWindowExitOk) return scriptExit(*script);
  if (code == kWindowExitNoDisplay) {
    std::fprintf(stderr, "seedwood: no display to open the editor on; try `seedwood render %s -o out.png`\n",
                 args.file.c_str());
  }
  return code == kWindowExitOk ? kExitOk : kExitInvalidInput;
}

}  // namespace seedwood::editor
