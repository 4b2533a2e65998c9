// seedwood pack FILE -o OUT.swpack / seedwood unpack IN.swpack -o DIR: seed packs
// (core/io/seed_pack.h, docs/seed-format.md) from and back to JSON files.
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

#include "cli/commands.h"
#include "cli/parse_args.h"
#include "platform/atomic_file.h"
#include "io/seed_pack.h"

namespace seedwood::editor {

int runPackCommand(int argc, char** argv) {
  CLI::App app("Write a forest (or a species, as one tree) as a seed pack: one small checksummed file for a game.",
               "seedwood pack");
  std::string file, out;
  bool noDeflate = false;
  uint32_t seed = 1;
  app.add_option("FILE", file, "forest or species JSON file, or a seed pack")->required();
  app.add_option("-o,--output", out, "the .swpack file to write")->required();
  app.add_flag("--no-deflate", noDeflate, "store the payload uncompressed even when deflate would make it smaller");
  app.add_option("--seed", seed, "seed of the tree when FILE is a species")->capture_default_str();
  if (auto code = parseArgs(app, argc, argv)) return *code;

  const auto scene = loadSceneOrReport(file, seed);
  if (!scene) return kExitInvalidInput;
  const std::vector<std::byte> pack =
      core::writePack(scene->forest, noDeflate ? core::PackCompression::None : core::PackCompression::Auto);
  std::string error;
  if (!saveTextFileAtomic(out, std::string_view(reinterpret_cast<const char*>(pack.data()), pack.size()), &error)) {
    std::fprintf(stderr, "%s: %s\n", out.c_str(), error.c_str());
    return kExitInvalidInput;
  }
  const core::PackHeader h = core::readPackHeader(pack);
  std::printf("%s: %zu bytes (%zu species, %zu trees, %zu winds; payload %zu bytes%s)\n", out.c_str(), pack.size(),
              scene->forest.species.size(), scene->forest.trees.size(), scene->forest.winds.size(), h.payloadBytes,
              h.deflated ? ", deflated" : "");
  return kExitOk;
}

int runUnpackCommand(int argc, char** argv) {
  CLI::App app("Write a seed pack back as JSON files: the forest, and its species under species/. Packing the forest "
               "file again gives the same bytes.",
               "seedwood unpack");
  std::string file, dir;
  app.add_option("FILE", file, "the .swpack file")->required();
  app.add_option("-o,--output", dir, "folder to write into (created if missing)")->required();
  if (auto code = parseArgs(app, argc, argv)) return *code;

  const auto scene = loadSceneOrReport(file, 1);
  if (!scene) return kExitInvalidInput;
  if (scene->kind != core::DocumentKind::Pack) {
    std::fprintf(stderr, "%s: not a seed pack (it is a JSON file already)\n", file.c_str());
    return kExitInvalidInput;
  }
  std::string stem;
  try {
    stem = std::filesystem::path(file).stem().string();
  } catch (const std::exception&) {
  }
  if (stem.empty() || stem[0] == '.') stem = "forest";
  for (const core::UnpackedFile& f : core::unpackedFiles(scene->forest, stem + ".json")) {
    const std::filesystem::path path = std::filesystem::path(dir) / f.path;
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    std::string error;
    if (ec) error = ec.message();
    if (!ec && !saveTextFileAtomic(path.string(), f.text, &error)) ec = std::make_error_code(std::errc::io_error);
    if (ec) {
      std::fprintf(stderr, "%s: %s\n", path.string().c_str(), error.c_str());
      return kExitInvalidInput;
    }
    std::printf("%s\n", path.string().c_str());
  }
  return kExitOk;
}

}  // namespace seedwood::editor
