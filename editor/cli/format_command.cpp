// seedwood fmt FILE...: rewrite species and forest files in canonical form (atomic, only if valid).
// Never drops data silently: a file with unknown fields is left as is (the canonical form would lose
// them) and reported; a symbolic link is written through to its target, and a hard link's other
// names are said to keep the old text (docs/reliability.md).
#include <sys/stat.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "cli/commands.h"
#include "cli/parse_args.h"
#include "io/forest_io.h"
#include "io/load_scene.h"
#include "io/read_text_file.h"
#include "io/seed_pack.h"
#include "io/species_io.h"
#include "platform/atomic_file.h"

namespace seedwood::editor {

int runFormatCommand(int argc, char** argv) {
  CLI::App app("Rewrite species and forest files in canonical form (stable key order, shortest floats).",
               "seedwood fmt");
  std::vector<std::string> files;
  bool check = false;
  app.add_option("FILE", files, "species or forest JSON files")->required();
  app.add_flag("--check", check, "do not write; exit 1 if a file is not in canonical form");
  if (auto code = parseArgs(app, argc, argv)) return *code;

  bool failed = false;
  for (const std::string& f : files) {
    const auto scene = core::loadSceneFile(f, 1, cliSpeciesPathRules());
    if (!scene) {
      std::fputs(core::formatErrors(scene.errors()).c_str(), stdout);
      failed = true;
      continue;
    }
    if (!scene.warnings.empty()) {
      for (const core::LoadError& w : scene.warnings) std::printf("%s (warning)\n", w.format().c_str());
      std::printf("%s: not rewritten: the canonical form would drop the unknown fields above\n", f.c_str());
      failed = true;
      continue;
    }
    const core::ForestDesc& forest = scene.value().forest;
    const std::vector<std::byte> pack = scene.value().kind == core::DocumentKind::Pack ? core::writePack(forest)
                                                                                     : std::vector<std::byte>{};
    const std::string text = scene.value().kind == core::DocumentKind::Species
                                 ? core::writeSpecies(forest.species.front().params)
                             : scene.value().kind == core::DocumentKind::Pack
                                 ? std::string(reinterpret_cast<const char*>(pack.data()), pack.size())
                                 : core::writeForest(forest);
    const auto current = core::readTextFile(f, core::kMaxForestFileBytes);
    const bool same = current && current.value() == text;
    if (check) {
      if (!same) {
        std::printf("%s: not in canonical form\n", f.c_str());
        failed = true;
      }
      continue;
    }
    if (same) continue;
    // Through a symbolic link, the file it names is rewritten (the link stays).
    std::string target = f;
    struct stat st {};
    if (::lstat(f.c_str(), &st) == 0 && S_ISLNK(st.st_mode)) {
      std::error_code ec;
      target = std::filesystem::canonical(f, ec).string();
      if (ec) {
        std::printf("%s: cannot resolve the symbolic link: %s\n", f.c_str(), ec.message().c_str());
        failed = true;
        continue;
      }
      (void)::stat(target.c_str(), &st);
    }
    std::string error;
    if (!saveTextFileAtomic(target, text, &error)) {
      std::printf("%s: %s\n", f.c_str(), error.c_str());
      failed = true;
      continue;
    }
    if (target != f) std::printf("%s: a symbolic link: rewrote %s\n", f.c_str(), target.c_str());
    if (st.st_nlink > 1) {
      std::printf("%s: had %ju hard links: this name now holds the canonical text, the other %ju keep the old one\n",
                  f.c_str(), static_cast<uintmax_t>(st.st_nlink), static_cast<uintmax_t>(st.st_nlink - 1));
    }
  }
  return failed ? kExitInvalidInput : kExitOk;
}

}  // namespace seedwood::editor
