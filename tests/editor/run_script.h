#pragma once
// The UI tests' headless editor: its set-up, and running an editor script (docs/scripting.md) in it.
#include <string>

#include <gtest/gtest.h>

#include "app/headless_host.h"
#include "app/script/script.h"
#include "app/script/script_runner.h"
#include "io/load_result.h"

namespace seedwood_test {

/// Creates `host` at width × height with the cheap view the UI tests share: no shadows, leaves at
/// `leafDensity` (software GL draws every frame of a test). Use as ASSERT_TRUE(startHost(host, w, h)).
inline ::testing::AssertionResult startHost(seedwood::editor::HeadlessHost& host, int width, int height,
                                            float leafDensity = 0.2f) {
  std::string error;
  if (!host.create(width, height, &error)) return ::testing::AssertionFailure() << "headless host: " << error;
  host.app().view.render.shadows = false;
  host.app().view.detail.leafDensity = leafDensity;
  return ::testing::AssertionSuccess();
}

/// Runs `steps` (a JSON list of script steps) in `host`, one frame after another, until the script is done
/// or `maxFrames` frames have passed. Returns the runner's error, "did not finish", or "" when it passed.
inline std::string runScript(seedwood::editor::HeadlessHost& host, const std::string& steps, int maxFrames = 3000) {
  using namespace seedwood::editor;
  auto parsed = parseScript(steps, "test.json");
  if (!parsed) return seedwood::core::formatErrors(parsed.errors());
  ScriptRunner runner(std::move(parsed).value(), "test.json");
  host.setScript(&runner);
  for (int i = 0; i < maxFrames && !runner.done(); ++i) host.frame();
  host.setScript(nullptr);
  return runner.failed() ? runner.error() : runner.done() ? std::string() : std::string("did not finish");
}

}  // namespace seedwood_test
