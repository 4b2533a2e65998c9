#pragma once
/// The compact binary form of a species seed: a MessagePack array
/// [version, name, levels, v0, v1, …] of the table's values in table order (colours as three
/// numbers, floats as float32, only the used levels). At most kMaxSpeciesBinaryBytes for any valid species.
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "io/load_result.h"
#include "species/species_params.h"

namespace seedwood::core {

/// Version written as the first element of a binary seed.
inline constexpr int kSpeciesBinaryVersion = 1;
/// Largest binary seed of a valid species; larger input is refused before decoding.
inline constexpr std::size_t kMaxSpeciesBinaryBytes = 1024;

/// The binary seed of `s`. Pure; does not validate (an invalid `s` may exceed the size bound).
[[nodiscard]] std::vector<uint8_t> encodeSpeciesBinary(const SpeciesParams& s);
/// Decodes a binary seed and validates it like parseSpecies; `name` labels errors, whose pointers are
/// "/index" in the array for type errors and species-file pointers for validation. Never throws.
[[nodiscard]] Expected<SpeciesParams> decodeSpeciesBinary(std::span<const uint8_t> bytes, std::string_view name);

}  // namespace seedwood::core
