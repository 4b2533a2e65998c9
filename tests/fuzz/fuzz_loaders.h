#pragma once
// One input through every loader: the species and forest JSON parsers and the binary seed decoder.
// Shared by the libFuzzer target (fuzz_loaders.cpp) and the deterministic mutation test in the suite.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "io/forest_io.h"
#include "io/species_binary.h"
#include "io/species_io.h"
#include "species/validate_species.h"

namespace seedwood::fuzz {

/// Feeds `data` to each loader. Aborts (so the fuzzer reports it) if a loader returns a value that
/// does not validate, or a failure without any error: the contract is value-and-valid or errors.
inline void fuzzLoaders(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto species = core::parseSpecies(text, "fuzz.json");
  if (species ? !core::validateSpecies(species.value()).empty() : species.errors().empty()) __builtin_trap();
  const auto forest = core::parseForest(text, "fuzz.json", "/nonexistent");
  if (!forest && forest.errors().empty()) __builtin_trap();
  const auto binary = core::decodeSpeciesBinary(std::span<const uint8_t>(data, size), "fuzz.bin");
  if (binary ? !core::validateSpecies(binary.value()).empty() : binary.errors().empty()) __builtin_trap();
}

}  // namespace seedwood::fuzz
