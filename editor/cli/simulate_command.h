#pragma once
/// seedwood simulate FILE [...]: runs the wind, the hybrid animation and scripted grabs headless and
/// writes a per-frame trace (docs/animation.md describes the columns) and a JSON summary.

namespace seedwood::editor {

/// Entry point of `seedwood simulate` (argv[0] = "simulate"). Exit codes: 0 ok, 1 invalid input, 2 usage.
[[nodiscard]] int runSimulateCommand(int argc, char** argv);

}  // namespace seedwood::editor
