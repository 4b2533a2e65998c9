#pragma once
// One input through the seed pack reader, twice: as a whole pack, and as a payload behind a valid
// header and checksum (so that mutations reach the payload reader instead of stopping at the CRC).
// Shared by the libFuzzer target (fuzz_pack.cpp) and the mutation tests in tests/core/pack_test.cpp.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "io/seed_pack.h"
#include "species/validate_species.h"

namespace seedwood::fuzz {

/// Aborts (so the fuzzer reports it) unless `r` is a failure with errors, or a valid forest that
/// packs and loads back to itself.
inline void checkLoadedPack(const core::Expected<core::ForestDesc>& r) {
  if (!r) {
    if (r.errors().empty()) __builtin_trap();
    return;
  }
  const core::ForestDesc& f = r.value();
  for (const core::SpeciesEntry& e : f.species) {
    if (!core::validateSpecies(e.params).empty() || e.id.empty()) __builtin_trap();
  }
  for (const core::TreeInstance& t : f.trees) {
    if (t.species >= f.species.size()) __builtin_trap();
  }
  const auto again = core::loadPack(core::writePack(f), "again");
  if (!again || !(again.value() == f)) __builtin_trap();
}

/// Feeds `data` to the pack reader as a pack, then as a sealed payload; an accepted payload must be
/// exactly the payload of the forest it gave (the format has one encoding per forest).
inline void fuzzPack(const uint8_t* data, size_t size) {
  checkLoadedPack(core::loadPack(std::span<const std::byte>(reinterpret_cast<const std::byte*>(data), size), "fuzz.swpack"));
  const std::span<const uint8_t> payload(data, size);
  const auto sealed = core::loadPack(core::sealPack(payload, core::PackCompression::None), "fuzz.swpack");
  checkLoadedPack(sealed);
  if (sealed && core::packPayload(sealed.value()) != std::vector<uint8_t>(payload.begin(), payload.end())) __builtin_trap();
}

}  // namespace seedwood::fuzz
