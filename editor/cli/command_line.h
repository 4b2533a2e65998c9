#pragma once
/// The `seedwood` command line: dispatches to the editor window or a headless subcommand.
/// Exit codes: 0 ok, 1 invalid input, 2 usage.

namespace seedwood::editor {

inline constexpr int kExitOk = 0;
inline constexpr int kExitInvalidInput = 1;
inline constexpr int kExitUsage = 2;

/// Runs `seedwood` with the process arguments; returns the process exit code.
[[nodiscard]] int runCommandLine(int argc, char** argv);

}  // namespace seedwood::editor
