#pragma once
/// Forest files ("format": "seedwood.forest", "version": 1): camera, species (by file path relative
/// to the forest file, or embedded), trees, winds and the global wind. Layout and ranges:
/// docs/seed-format.md. Load → save is byte-exact, like species files.
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <seedwood/forest/forest_desc.h>
#include <seedwood/io/load_result.h>

namespace seedwood::core {

/// Value of "format" in a forest file.
inline constexpr std::string_view kForestFormat = "seedwood.forest";
/// The forest file version this build reads and writes.
inline constexpr int kForestVersion = 1;
/// Largest forest file accepted (checked before reading it): 20,000 canonical trees take 3.6 MB,
/// 256 embedded species 1.3 MB (docs/reliability.md).
inline constexpr std::uintmax_t kMaxForestFileBytes = 16u << 20;
/// Most JSON values in a forest file (each costs ~50-100 bytes parsed): 20,000 trees use 160,000.
inline constexpr std::size_t kMaxForestJsonValues = 1u << 20;
/// Most species entries in a forest.
inline constexpr std::size_t kMaxForestSpecies = 256;
/// Most trees in a forest (the forest-wide memory budget may refuse fewer).
inline constexpr std::size_t kMaxTrees = 20000;
/// Most wind primitives in a forest.
inline constexpr std::size_t kMaxWinds = 256;
/// Most keys in one wind trajectory.
inline constexpr std::size_t kMaxTrajectoryKeys = 1024;
/// Largest |coordinate| (m) of positions, camera target and trajectory keys; also bounds camera
/// yaw, wind phase and key times.
inline constexpr double kMaxCoordinate = 1e5;
/// Largest |yaw| of a tree, degrees.
inline constexpr double kMaxTreeYaw = 360;
/// Smallest camera distance, m.
inline constexpr double kMinCameraDistance = 0.01;
/// Smallest and largest wind radius, m.
inline constexpr double kMinWindRadius = 0.1;
inline constexpr double kMaxWindRadius = 1000;
/// Largest |component| of a wind force and of the global wind's force (model units; presets use < 3).
inline constexpr double kMaxWindForce = 100;
/// Largest |mean| of a wind primitive (fraction of its force).
inline constexpr double kMaxWindMean = 10;
/// Largest pulsation or gust pulsation, rad/s.
inline constexpr double kMaxPulsation = 100;
/// Smallest and largest tree scale (a 1e-15 scale made the physics divide by ~0).
inline constexpr double kMinTreeScale = 0.01;
inline constexpr double kMaxTreeScale = 100;
/// Largest trajectory playback speed.
inline constexpr double kMaxTrajectorySpeed = 100;
/// Largest turbulence and gust amplitude, fractions of the force.
inline constexpr double kMaxTurbulence = 10;
/// Longest forest, species id and wind name, in characters.
inline constexpr std::size_t kMaxNameLength = 64;
/// Most memory a forest may need by estimateForestBytes, checked at load so that every accepted
/// forest runs (rendered at full detail) on a machine with 8 GB (docs/reliability.md).
inline constexpr double kMaxForestBytes = 4.0 * (1ull << 30);

/// A species file's text, as a resolver found it.
struct ResolvedSpecies {
  std::string name;  ///< labels the species' errors (a file path for files)
  std::string text;
};
/// Gives the species file a forest names by `path` (its "path" string as written), or one error
/// saying why not (pointer empty: the forest's loader places it at /species/N/path).
using SpeciesResolver = std::function<Expected<ResolvedSpecies>(const std::string& path)>;

/// Which folders a forest's species paths may lead into.
struct SpeciesPathRules {
  /// Folders allowed besides the forest's own folder and the "species" folder beside it
  /// (the presets, or what a user allowed).
  std::vector<std::string> extraRoots;
};

/// The resolver reading species files from disk: `path` is relative to `forestDir` and refused when
/// absolute, empty, holding a NUL, or when its real location (symlinks followed) is outside
/// `forestDir`, `forestDir`/../species and `rules.extraRoots`; only regular files are read, at most
/// kMaxSpeciesFileBytes.
[[nodiscard]] SpeciesResolver fileSpeciesResolver(const std::string& forestDir, const SpeciesPathRules& rules = {});

/// Upper bound of the memory a forest needs with every tree at full detail (skeleton, leaf cache,
/// pose and frames, mesh), from estimateMaxCounts of each tree's species. Pure.
[[nodiscard]] double estimateForestBytes(const ForestDesc& f);
/// estimateForestBytes of `f` as it runs once opened: its numbers out of range (withForestValuesInRange) and its
/// invalid species at their defaults, as for a file opened for repair. What opening a forest file holds against
/// kMaxForestBytes, and what the editor holds its edits against. Pure.
[[nodiscard]] double estimateOpenedForestBytes(const ForestDesc& f);
/// Empty when `bytes` (estimateOpenedForestBytes) is within kMaxForestBytes; else why the forest is refused: how much
/// it would need, the limit and what to do. The error a forest file over the limit gets at /trees, and what the
/// editor says when it refuses an edit that would take its forest over (a file it could not open again).
[[nodiscard]] std::string forestBytesProblem(double bytes);

/// Parses a forest file's text; `fileName` labels errors; species paths are handed to `resolve`
/// and parsed (their errors name the species). Refuses a forest over kMaxForestBytes. Returns
/// errors and no value if anything is wrong. Never throws.
[[nodiscard]] Expected<ForestDesc> parseForest(std::string_view text, std::string_view fileName, const SpeciesResolver& resolve);
/// Same, with species files read from disk by fileSpeciesResolver(baseDir, rules) ("" = the
/// current directory).
[[nodiscard]] Expected<ForestDesc> parseForest(std::string_view text, std::string_view fileName, const std::string& baseDir,
                                               const SpeciesPathRules& rules = {});
/// Reads (at most kMaxForestFileBytes) and parses the forest file `path`, with species paths relative
/// to its directory. Never throws.
[[nodiscard]] Expected<ForestDesc> loadForestFile(const std::string& path, const SpeciesPathRules& rules = {});
/// The canonical text of `f`: species with a path are written as {"id", "path"} (their parameters
/// belong to the species file), others embedded as "params". Camera near/far planes are not saved.
/// Precondition: every tree's species indexes f.species. Pure.
[[nodiscard]] std::string writeForest(const ForestDesc& f);

/// The numbers of `forest` outside the ranges its file format allows (tree position, yaw and scale, the
/// camera, every wind field and trajectory key, the global wind), as the forest reader words them
/// ("/trees/3/scale: must be in [0.01, 100], got 0"), labelled `fileName`. Empty when all are in range.
/// What the editor lists and marks for a forest opened for repair, and what refuses its save. Pure.
[[nodiscard]] std::vector<LoadError> forestValueProblems(const ForestDesc& forest, const std::string& fileName = {});
/// `forest` with every number forestValueProblems lists replaced by its default (clamped into range when the
/// default is not in it; trajectory key times kept increasing): what runs while a file is repaired. Pure.
[[nodiscard]] ForestDesc withForestValuesInRange(ForestDesc forest);

}  // namespace seedwood::core
