#include "cli/command_line.h"

#include <cstdio>
#include <string_view>

#include "cli/bench_command.h"
#include "cli/commands.h"
#include "cli/simulate_command.h"

namespace seedwood::editor {
namespace {

constexpr const char* kUsage =
    "Seedwood: tree species, wind and forests for games.\n"
    "\n"
    "usage: seedwood                      open the editor on the default forest preset\n"
    "       seedwood edit FILE            open the editor on a species or forest file\n"
    "       seedwood render FILE -o OUT.png [--width W] [--height H] [--seed N] [--camera ...]\n"
    "       seedwood info FILE... [--json] branches, leaves, vertices, triangles, binary size, hashes\n"
    "       seedwood validate FILE...     one line per problem: FILE: /json/pointer: message\n"
    "       seedwood simulate FILE [...]  run the wind and physics headless (see --help)\n"
    "       seedwood bench [FOREST] [...] measure frame cost with and without LOD (see --help)\n"
    "       seedwood export-gltf FILE -o OUT.glb [...]  glTF trees with their wind data (see --help)\n"
    "       seedwood fmt FILE...          rewrite files in canonical form\n"
    "       seedwood docs                 print the generated seed-format reference\n"
    "       seedwood pack FILE -o OUT.swpack   a forest as one small seed pack for a game\n"
    "       seedwood unpack IN.swpack -o DIR   a seed pack back to JSON files\n"
    "\n"
    "Every subcommand takes --help. Exit codes: 0 ok, 1 invalid input, 2 usage.\n";

}  // namespace

int runCommandLine(int argc, char** argv) {
  if (argc < 2) return runEditorCommand(argc - 1, argv + 1);
  const std::string_view cmd = argv[1];
  if (cmd == "-h" || cmd == "--help" || cmd == "help") {
    std::fputs(kUsage, stdout);
    return kExitOk;
  }
  const int subArgc = argc - 1;
  char** subArgv = argv + 1;
  if (cmd == "edit") return runEditorCommand(subArgc, subArgv);
  if (cmd == "render") return runRenderCommand(subArgc, subArgv);
  if (cmd == "info") return runInfoCommand(subArgc, subArgv);
  if (cmd == "validate") return runValidateCommand(subArgc, subArgv);
  if (cmd == "simulate") return runSimulateCommand(subArgc, subArgv);
  if (cmd == "bench") return runBenchCommand(subArgc, subArgv);
  if (cmd == "export-gltf") return runExportGltfCommand(subArgc, subArgv);
  if (cmd == "fmt") return runFormatCommand(subArgc, subArgv);
  if (cmd == "docs") return runDocsCommand(subArgc, subArgv);
  if (cmd == "pack") return runPackCommand(subArgc, subArgv);
  if (cmd == "unpack") return runUnpackCommand(subArgc, subArgv);
  std::fprintf(stderr, "seedwood: unknown command '%s'\n\n%s", argv[1], kUsage);
  return kExitUsage;
}

}  // namespace seedwood::editor
