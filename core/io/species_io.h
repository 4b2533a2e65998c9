#pragma once
/// Species seed files ("format": "seedwood.species", "version": 1): parsing, loading and canonical
/// writing (load → save is byte-exact). Layout: docs/seed-format.md. The JSON reader they share
/// with the forest loader is io/json_reader.h.
#include <cstdint>
#include <string>
#include <string_view>

#include <seedwood/io/load_result.h>
#include <seedwood/species/species_params.h>

namespace seedwood::core {

/// Value of "format" in a species file.
inline constexpr std::string_view kSpeciesFormat = "seedwood.species";
/// The species file version this build reads and writes.
inline constexpr int kSpeciesVersion = 1;
/// The "levels" array of a species file comes right after this group (the trunk is depth 0).
inline constexpr std::string_view kLevelsAfterGroup = "trunk";
/// Largest species file accepted (checked before reading it): a canonical species is 1.2-1.9 KB,
/// one with 8 levels and a 64-character name under 5 KB (docs/reliability.md).
inline constexpr std::uintmax_t kMaxSpeciesFileBytes = 64u << 10;
/// Most JSON values in a species file: 8 levels use about 180.
inline constexpr std::size_t kMaxSpeciesJsonValues = 4096;

/// Parses a species file's text; `fileName` only labels errors. Missing fields keep their defaults,
/// unknown ones become warnings; values are checked with validateSpecies. Never throws.
[[nodiscard]] Expected<SpeciesParams> parseSpecies(std::string_view text, std::string_view fileName);
/// Reads (at most kMaxSpeciesFileBytes) and parses the species file `path`. Never throws.
[[nodiscard]] Expected<SpeciesParams> loadSpeciesFile(const std::string& path);
/// The canonical text of `s`: table key order, 2-space indent, shortest round-trip numbers,
/// trailing newline. Pure; parseSpecies(writeSpecies(s)) == s for any valid s.
[[nodiscard]] std::string writeSpecies(const SpeciesParams& s);

}  // namespace seedwood::core
