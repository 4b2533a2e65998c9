// seedwood simulate FILE: the docs/model.md experiments from the command line. A forest (or a species as a
// one-tree forest) is animated at a fixed frame step with scripted constant-force grabs; chosen branches
// are traced per frame and a summary reports switch jumps, the deviation after the forces stop
// (against an identical forest without grabs), the physical records left and any NaN.
#include "cli/simulate_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "animation/animate_tree.h"
#include "cli/command_line.h"
#include "cli/parse_args.h"
#include "forest/forest.h"
#include "io/load_scene.h"

namespace seedwood::editor {
namespace {

/// Largest --grab force magnitude accepted, model units (≈ N). The runtime caps a pull's force per branch
/// at 2 grabForceLimit k / l (docs/animation.md, "Bounds").
constexpr double kMaxGrabForce = 1e6;

/// Exit code of a run in which a joint angle became non-finite (an error of the model, reported).
constexpr int kExitNonFinite = 3;

/// One --grab: a constant force on a branch over [start, end).
struct GrabSpec {
  uint32_t tree = 0;
  core::BranchIndex branch = 0;
  glm::vec3 force{0.0f};
  double start = 0, end = 0;
};

/// One traced branch.
struct TracedBranch {
  uint32_t tree = 0;
  core::BranchIndex branch = 0;
};

/// A mode switch of a traced branch, with the largest per-frame angle change over the switch frame and the
/// two frames after it.
struct SwitchEvent {
  size_t traced = 0;
  double time = 0;
  core::BranchMode from = core::BranchMode::Fixed, to = core::BranchMode::Fixed;
  float jump = 0;
  int framesLeft = 3;
};

const char* modeName(core::BranchMode m) {
  switch (m) {
    case core::BranchMode::Fixed: return "fixed";
    case core::BranchMode::Procedural: return "procedural";
    case core::BranchMode::Physical: return "physical";
    case core::BranchMode::Blending: return "blending";
  }
  return "?";
}

bool parseUint(const std::string& s, uint32_t& out) {
  if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos || s.size() > 9) return false;
  out = static_cast<uint32_t>(std::stoul(s));
  return true;
}

bool parseNumber(const std::string& s, double& out) {
  if (s.empty()) return false;
  size_t used = 0;
  try {
    out = std::stod(s, &used);
  } catch (...) {
    return false;
  }
  return used == s.size() && std::isfinite(out);
}

/// TREE:BRANCH:FX,FY,FZ@T0-T1
std::optional<GrabSpec> parseGrab(const std::string& text) {
  const size_t c1 = text.find(':'), c2 = text.find(':', c1 == std::string::npos ? 0 : c1 + 1), at = text.find('@');
  if (c1 == std::string::npos || c2 == std::string::npos || at == std::string::npos || at < c2) return std::nullopt;
  GrabSpec g;
  if (!parseUint(text.substr(0, c1), g.tree) || !parseUint(text.substr(c1 + 1, c2 - c1 - 1), g.branch)) return std::nullopt;
  const std::string force = text.substr(c2 + 1, at - c2 - 1), span = text.substr(at + 1);
  const size_t k1 = force.find(','), k2 = force.find(',', k1 == std::string::npos ? 0 : k1 + 1);
  const size_t dash = span.find('-', 1);
  if (k1 == std::string::npos || k2 == std::string::npos || dash == std::string::npos) return std::nullopt;
  double f[3];
  if (!parseNumber(force.substr(0, k1), f[0]) || !parseNumber(force.substr(k1 + 1, k2 - k1 - 1), f[1]) ||
      !parseNumber(force.substr(k2 + 1), f[2]) || !parseNumber(span.substr(0, dash), g.start) ||
      !parseNumber(span.substr(dash + 1), g.end) || g.end < g.start) {
    return std::nullopt;
  }
  // Forces beyond kMaxGrabForce are refused (the runtime caps a pull's force per branch anyway).
  if (std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]) > kMaxGrabForce) return std::nullopt;
  g.force = glm::vec3(static_cast<float>(f[0]), static_cast<float>(f[1]), static_cast<float>(f[2]));
  return g;
}

/// "B" (tree 0) or "T:B", comma-separated.
std::optional<std::vector<TracedBranch>> parseBranches(const std::string& text) {
  std::vector<TracedBranch> out;
  size_t pos = 0;
  while (pos <= text.size()) {
    const size_t comma = std::min(text.find(',', pos), text.size());
    const std::string item = text.substr(pos, comma - pos);
    TracedBranch b;
    const size_t colon = item.find(':');
    if (colon == std::string::npos) {
      if (!parseUint(item, b.branch)) return std::nullopt;
    } else if (!parseUint(item.substr(0, colon), b.tree) || !parseUint(item.substr(colon + 1), b.branch)) {
      return std::nullopt;
    }
    out.push_back(b);
    pos = comma + 1;
  }
  return out;
}

bool poseIsFinite(const core::Pose& p) {
  for (float v : p.theta)
    if (!std::isfinite(v)) return false;
  for (float v : p.phi)
    if (!std::isfinite(v)) return false;
  return true;
}

}  // namespace

int runSimulateCommand(int argc, char** argv) {
  CLI::App app("Run the wind, the hybrid animation and scripted grabs headless; trace chosen branches.",
               "seedwood simulate");
  std::string file, mode, integrator = "implicit", branchList, tracePath;
  double duration = 10.0, dt = 1.0 / 60.0;
  std::vector<std::string> grabTexts;
  int physicalDepth = 0;
  bool json = false;
  app.add_option("FILE", file, "forest or species JSON file (a species is a one-tree forest)")->required();
  app.add_option("--duration", duration, "simulated time, s")->check(finiteIn(0.0, 36000.0))->capture_default_str();
  app.add_option("--dt", dt, "frame step, s (physics runs at its own fixed 1/120 s step)")
      ->check(finiteIn(1e-4, 1.0))->capture_default_str();
  app.add_option("--mode", mode, "animation model (default: the file's)")->check(CLI::IsMember({"faithful", "default"}));
  app.add_option("--integrator", integrator, "physics integrator")
      ->check(CLI::IsMember({"paper", "symplectic", "implicit"}))->capture_default_str();
  app.add_option("--grab", grabTexts, "constant force FX,FY,FZ on branch BRANCH of tree TREE from T0 to T1 s: "
                                      "TREE:BRANCH:FX,FY,FZ@T0-T1 (repeatable; one grab at a time, the later wins)");
  app.add_option("--branches", branchList, "branches to trace: B (tree 0) or TREE:B, comma-separated "
                                           "(default: tree 0's trunk and every grabbed branch)");
  app.add_option("--physical-depth", physicalDepth, "depths physical without a grab (0: physics only where grabbed)")
      ->check(CLI::Range(0, core::kDepthCount))->capture_default_str();
  app.add_option("--trace", tracePath, "write the per-frame trace of the chosen branches to this CSV file");
  app.add_flag("--json", json, "print the summary as JSON");
  if (auto code = parseArgs(app, argc, argv)) return *code;

  std::vector<GrabSpec> grabs;
  for (const std::string& g : grabTexts) {
    auto spec = parseGrab(g);
    if (!spec) {
      std::fprintf(stderr,
                   "seedwood simulate: --grab '%s': expected TREE:BRANCH:FX,FY,FZ@T0-T1 with finite numbers, "
                   "T0 <= T1 and a force of at most %g\n",
                   g.c_str(), kMaxGrabForce);
      return kExitUsage;
    }
    grabs.push_back(*spec);
  }
  std::vector<TracedBranch> traced;
  if (!branchList.empty()) {
    auto list = parseBranches(branchList);
    if (!list) {
      std::fprintf(stderr, "seedwood simulate: --branches '%s': expected B or TREE:B, comma-separated\n",
                   branchList.c_str());
      return kExitUsage;
    }
    traced = *list;
  }

  const auto scene = core::loadSceneFile(file);
  if (!scene) {
    std::fputs(core::formatErrors(scene.errors()).c_str(), stderr);
    return kExitInvalidInput;
  }
  core::ForestDesc desc = scene.value().forest;
  if (mode == "faithful") desc.animationMode = core::AnimationMode::Faithful;
  if (mode == "default") desc.animationMode = core::AnimationMode::Default;
  core::ForestSettings settings;
  settings.physicalDepth = physicalDepth;
  settings.params.integrator = integrator == "paper"        ? core::Integrator::Paper
                               : integrator == "symplectic" ? core::Integrator::Symplectic
                                                            : core::Integrator::Implicit;
  core::Forest forest(desc, settings);
  core::Forest reference(desc, settings);  // the same forest without grabs

  auto validBranch = [&](uint32_t tree, core::BranchIndex b) {
    return tree < forest.treeCount() && b < forest.skeleton(core::TreeId{tree}).branches.size();
  };
  for (const GrabSpec& g : grabs) {
    if (!validBranch(g.tree, g.branch)) {
      std::fprintf(stderr, "seedwood simulate: --grab: no branch %u in tree %u\n", g.branch, g.tree);
      return kExitInvalidInput;
    }
  }
  if (branchList.empty()) {
    if (forest.treeCount() > 0) traced.push_back({0, 0});
    for (const GrabSpec& g : grabs) {
      const bool known = std::any_of(traced.begin(), traced.end(), [&](const TracedBranch& t) {
        return t.tree == g.tree && t.branch == g.branch;
      });
      if (!known) traced.push_back({g.tree, g.branch});
    }
  }
  for (const TracedBranch& t : traced) {
    if (!validBranch(t.tree, t.branch)) {
      std::fprintf(stderr, "seedwood simulate: --branches: no branch %u in tree %u\n", t.branch, t.tree);
      return kExitInvalidInput;
    }
  }

  FILE* trace = nullptr;
  if (!tracePath.empty()) {
    trace = std::fopen(tracePath.c_str(), "w");
    if (trace == nullptr) {
      std::fprintf(stderr, "seedwood simulate: cannot write %s\n", tracePath.c_str());
      return kExitInvalidInput;
    }
    std::fputs("frame,time,tree,branch,depth,mode,blend,theta,phi,theta_rate,phi_rate,theta_rest,phi_rest,"
               "theta_free,phi_free,records\n", trace);
  }

  double forcesEnd = 0;
  for (const GrabSpec& g : grabs) forcesEnd = std::max(forcesEnd, g.end);
  const auto frames = static_cast<long>(std::llround(duration / dt));
  std::vector<float> prevTheta(traced.size()), prevPhi(traced.size());
  std::vector<core::BranchMode> prevMode(traced.size());
  std::vector<SwitchEvent> switches;
  float peakAfterForces = 0, finalDeviation = 0;
  bool nan = false;
  std::optional<size_t> held;
  double lastRelease = -1, handedBack = -1;  // the last release, and when every tree was handed back after it (-1: not)
  uint64_t physicsSteps = 0, maxStepsPerFrame = 0;
  uint32_t maxSubsteps = 1;
  for (long k = 0; k <= frames; ++k) {
    const double t = static_cast<double>(k) * dt;
    std::optional<size_t> want;  // the last listed grab active now
    for (size_t g = 0; g < grabs.size(); ++g) {
      if (grabs[g].start <= t && t < grabs[g].end) want = g;
    }
    if (want != held) {
      if (want) {
        forest.pull(core::TreeId{grabs[*want].tree}, grabs[*want].branch, grabs[*want].force);
      } else {
        forest.release();
        lastRelease = t;
        handedBack = -1;
      }
      held = want;
    }
    forest.update(t, k == 0 ? 0.0 : dt, core::unculledView(desc.camera));
    reference.update(t, k == 0 ? 0.0 : dt, core::unculledView(desc.camera));
    bool grabbing = false;
    for (uint32_t tree = 0; tree < forest.treeCount(); ++tree) {
      const core::TreeId id{tree};
      nan = nan || !poseIsFinite(forest.pose(id)) || !poseIsFinite(reference.pose(id));
      grabbing = grabbing || forest.animation(id).grab != core::GrabPhase::None;
      maxSubsteps = std::max(maxSubsteps, forest.animation(id).substeps);
    }
    if (lastRelease >= 0 && !held && handedBack < 0 && !grabbing) handedBack = t;
    physicsSteps += forest.physicsSteps();
    maxStepsPerFrame = std::max<uint64_t>(maxStepsPerFrame, forest.physicsSteps());

    float deviation = 0;
    for (size_t i = 0; i < traced.size(); ++i) {
      const core::TreeId tree{traced[i].tree};
      const core::BranchIndex b = traced[i].branch;
      const core::Branch& br = forest.skeleton(tree).branches[b];
      const float theta = forest.pose(tree).theta[b], phi = forest.pose(tree).phi[b];
      const float freeTheta = reference.pose(tree).theta[b], freePhi = reference.pose(tree).phi[b];
      const core::BranchMode m = forest.branchMode(tree, b);
      const float thetaRate = k == 0 ? 0.0f : static_cast<float>((theta - prevTheta[i]) / dt);
      const float phiRate = k == 0 ? 0.0f : static_cast<float>((phi - prevPhi[i]) / dt);
      const float change = k == 0 ? 0.0f : std::max(std::fabs(theta - prevTheta[i]), std::fabs(phi - prevPhi[i]));
      for (SwitchEvent& e : switches) {
        if (e.traced == i && e.framesLeft > 0) {
          e.jump = std::max(e.jump, change);
          --e.framesLeft;
        }
      }
      if (k > 0 && m != prevMode[i]) {
        switches.push_back(SwitchEvent{i, t, prevMode[i], m, change, 2});
      }
      deviation = std::max(deviation, std::max(std::fabs(theta - freeTheta), std::fabs(phi - freePhi)));
      if (trace != nullptr) {
        std::fprintf(trace, "%ld,%.6f,%u,%u,%u,%s,%.6g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%zu\n", k, t,
                     traced[i].tree, b, static_cast<unsigned>(br.depth), modeName(m), forest.branchBlend(tree, b),
                     theta, phi, thetaRate, phiRate, core::restTheta(br), br.phi0, freeTheta, freePhi,
                     forest.physicalStore().size());
      }
      prevTheta[i] = theta;
      prevPhi[i] = phi;
      prevMode[i] = m;
    }
    if (!grabs.empty() && t >= forcesEnd) peakAfterForces = std::max(peakAfterForces, deviation);
    finalDeviation = deviation;
  }
  // Every failed write is an error (--trace /dev/full exited 0): the stream's error flag, then the flush.
  if (trace != nullptr && (std::ferror(trace) != 0) + (std::fclose(trace) != 0) != 0) {
    std::fprintf(stderr, "seedwood simulate: --trace %s: cannot write the trace\n", tracePath.c_str());
    return kExitInvalidInput;
  }

  nlohmann::ordered_json out;
  out["file"] = file;
  out["mode"] = desc.animationMode == core::AnimationMode::Faithful ? "faithful" : "default";
  out["integrator"] = integrator;
  out["duration"] = duration;
  out["dt"] = dt;
  out["frames"] = frames + 1;
  out["trees"] = forest.treeCount();
  nlohmann::ordered_json sw = nlohmann::ordered_json::array();
  for (const SwitchEvent& e : switches) {
    sw.push_back({{"tree", traced[e.traced].tree}, {"branch", traced[e.traced].branch}, {"time", e.time},
                  {"from", modeName(e.from)}, {"to", modeName(e.to)}, {"maxFrameJump", e.jump}});
  }
  out["switches"] = sw;
  uint64_t fallbacks = 0, resets = 0;
  for (uint32_t tree = 0; tree < forest.treeCount(); ++tree) {
    fallbacks += forest.animation(core::TreeId{tree}).fallbacks;
    resets += forest.animation(core::TreeId{tree}).resets;
  }
  out["forcesEnd"] = forcesEnd;
  // A non-finite angle makes every deviation meaningless: null, never a reassuring 0.
  out["peakDeviationAfterForces"] = nan ? nlohmann::ordered_json() : nlohmann::ordered_json(peakAfterForces);
  out["finalDeviation"] = nan ? nlohmann::ordered_json() : nlohmann::ordered_json(finalDeviation);
  out["lastRelease"] = lastRelease >= 0 ? nlohmann::ordered_json(lastRelease) : nlohmann::ordered_json();
  out["handBackTime"] = handedBack >= 0 ? nlohmann::ordered_json(handedBack - lastRelease) : nlohmann::ordered_json();
  out["physicalRecordsAtEnd"] = forest.physicalStore().size();
  out["physicsStepsPerFrame"] = {{"max", maxStepsPerFrame}, {"mean", static_cast<double>(physicsSteps) / static_cast<double>(frames + 1)},
                                 {"atEnd", forest.physicsSteps()}};
  out["maxSubsteps"] = maxSubsteps;
  out["integratorFallbacks"] = fallbacks;
  out["nonFiniteResets"] = resets;
  out["nan"] = nan;
  if (json) {
    std::printf("%s\n", out.dump(2).c_str());
  } else {
    std::printf("%s: %zu trees, %ld frames of %.4g s, %s mode, %s integrator\n", file.c_str(), forest.treeCount(),
                frames + 1, dt, out["mode"].get<std::string>().c_str(), integrator.c_str());
    for (const SwitchEvent& e : switches) {
      std::printf("  t=%8.3f tree %u branch %u: %s -> %s, max per-frame jump %.3g rad\n", e.time,
                  traced[e.traced].tree, traced[e.traced].branch, modeName(e.from), modeName(e.to), e.jump);
    }
    if (!nan) {
      std::printf("  peak deviation from the ungrabbed forest after the forces stop (t >= %.3g s): %.3g rad\n",
                  forcesEnd, peakAfterForces);
      std::printf("  final deviation %.3g rad\n", finalDeviation);
    }
    if (lastRelease >= 0) {
      if (handedBack >= 0) {
        std::printf("  handed back %.3g s after the last release (t = %.3g s)\n", handedBack - lastRelease, lastRelease);
      } else {
        std::printf("  not handed back by the end, %.3g s after the last release (t = %.3g s)\n", duration - lastRelease,
                    lastRelease);
      }
    }
    std::printf("  physical records at the end: %zu; physics steps per frame: max %llu, at the end %llu; substeps up to %u; "
                "integrator fallbacks %llu; non-finite resets %llu\n",
                forest.physicalStore().size(), static_cast<unsigned long long>(maxStepsPerFrame),
                static_cast<unsigned long long>(forest.physicsSteps()), maxSubsteps,
                static_cast<unsigned long long>(fallbacks), static_cast<unsigned long long>(resets));
    std::printf("  NaN: %s\n", nan ? "yes" : "no");
  }
  if (nan) {
    std::fprintf(stderr, "seedwood simulate: %s: a joint angle became non-finite\n", file.c_str());
    return kExitNonFinite;
  }
  return kExitOk;
}

}  // namespace seedwood::editor
