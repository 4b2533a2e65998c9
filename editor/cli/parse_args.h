#pragma once
/// Shared CLI11 glue for the subcommands: parse, print help or the usage error, map to exit codes.
#include <cstdio>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/command_line.h"
#include "io/load_scene.h"

namespace seedwood::editor {

/// Parses argv (argv[0] = subcommand) into `app`. Returns an exit code when the command should stop
/// here (help printed: 0; usage error printed: 2), or nothing to go on.
[[nodiscard]] inline std::optional<int> parseArgs(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    app.exit(e);
    return kExitOk;
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitUsage;
  }
  return std::nullopt;
}

/// Loads a command's species or forest FILE; on failure prints every `FILE: /pointer: message` to stderr.
[[nodiscard]] inline std::optional<core::Scene> loadSceneOrReport(const std::string& file, uint32_t seed) {
  auto scene = core::loadSceneFile(file, seed);
  if (!scene) {
    std::fputs(core::formatErrors(scene.errors()).c_str(), stderr);
    return std::nullopt;
  }
  return std::move(scene).value();
}

}  // namespace seedwood::editor
