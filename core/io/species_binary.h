#pragma once
/// The compact binary form of a species seed (docs/seed-format.md, "Binary species"): a version
/// byte, the name, the level count, the table's values in table order (core/species/param_table.h;
/// colours as three numbers, only the used levels), the physical response when a field of it is not at its
/// default (the tag 0x50, a mask byte of the fields present, those fields; absent in older seeds), the curated seed list when it is not empty (a varint
/// count, then each seed as a varint; absent in older seeds, which still decode) and a CRC-32 of all that. Numbers are exact
/// decimal floats (core/io/byte_writer.h): 0.55 takes 2 bytes, an arbitrary float 5, and decoding
/// gives back the very same float. At most kMaxSpeciesBinaryBytes for any valid species.
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "io/load_result.h"
#include "species/species_params.h"

namespace seedwood::core {

/// Version written as the first byte of a binary seed (1 was the MessagePack array of earlier builds).
inline constexpr int kSpeciesBinaryVersion = 2;
/// Largest binary seed of a valid species; larger input is refused before decoding.
inline constexpr std::size_t kMaxSpeciesBinaryBytes = 1024;

/// The binary seed of `s`. Pure; does not validate (an invalid `s` may exceed the size bound).
[[nodiscard]] std::vector<uint8_t> encodeSpeciesBinary(const SpeciesParams& s);
/// Decodes a binary seed and validates it like parseSpecies; `name` labels errors. A format error
/// has the pointer of the value in a species file and names the byte offset; validation errors are
/// those of a species file. A wrong checksum, a truncation, a trailing byte or a name that is not
/// UTF-8 is refused. Never throws.
[[nodiscard]] Expected<SpeciesParams> decodeSpeciesBinary(std::span<const uint8_t> bytes, std::string_view name);

}  // namespace seedwood::core
