#pragma once
/// Seed packs (`.swpack`): a whole forest — its species in their binary form (deduplicated), the
/// trees, the winds with their trajectories, the global wind, the camera and the animation mode —
/// in one small checksummed file a game loads from memory. Byte layout: docs/seed-format.md
/// ("Seed packs"). Numbers are stored exactly (decimal floats, core/io/byte_writer.h), so loading
/// a pack gives bit for bit the forest that was written, and unpacking to JSON and packing again
/// gives the same bytes.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <seedwood/forest/forest_desc.h>
#include <seedwood/io/load_result.h>

namespace seedwood::core {

/// The first four bytes of every pack: "SWPK".
inline constexpr char kPackMagic[4] = {'S', 'W', 'P', 'K'};
/// The pack format version this build reads and writes (byte 4). Newer versions are refused.
inline constexpr int kPackVersion = 1;
/// Bytes before the payload: magic, version, flags, payload size, stored size, CRC-32.
inline constexpr std::size_t kPackHeaderBytes = 18;
/// Largest pack file accepted (checked before reading it), and largest payload once inflated.
inline constexpr std::size_t kMaxPackBytes = 32u << 20;
/// Largest payload once inflated (checked before allocating it).
inline constexpr std::size_t kMaxPackPayloadBytes = 32u << 20;

/// Whether writePack may deflate the payload.
enum class PackCompression {
  Auto,  ///< deflate (zlib, raw, level 9) when that makes the pack smaller
  None,  ///< store the payload as is
};

/// True when `bytes` starts with kPackMagic (what a loader uses to tell a pack from JSON). Pure.
[[nodiscard]] bool isSeedPack(std::span<const std::byte> bytes);

/// The pack of `f`. Species with a path are marked as coming from a file (see loadPack); the
/// camera's near/far planes are not stored (as in forest files). Precondition: every tree's
/// species indexes f.species. Pure and deterministic for a given zlib.
[[nodiscard]] std::vector<std::byte> writePack(const ForestDesc& f, PackCompression compression = PackCompression::Auto);

/// Loads a pack from memory; `name` labels errors. Every problem — truncation, wrong magic, newer
/// version, checksum mismatch, a count larger than the bytes that follow, an index out of range, a
/// value out of the forest file's ranges, an invalid species — is one error naming the byte offset
/// and the JSON pointer of the value in the equivalent forest file; nothing is allocated beyond
/// what the checked sizes allow. Species that came from files get the path "species/ID.json"
/// (see packedSpeciesPath), so writeForest of the result is what `seedwood unpack` writes.
/// Never throws.
[[nodiscard]] Expected<ForestDesc> loadPack(std::span<const std::byte> bytes, std::string_view name = "pack");
/// Reads (at most kMaxPackBytes) and loads the pack file `path`. Never throws.
[[nodiscard]] Expected<ForestDesc> loadPackFile(const std::string& path);

/// The path a loaded pack gives species `index` of `f` that came from a file: "species/ID.json"
/// when the id is a plain file name (letters, digits, '-', '_', '.', not starting with '.'), else
/// "species/species-N.json"; "-2", "-3" … are appended to keep the names of f.species unique. Pure.
[[nodiscard]] std::string packedSpeciesPath(const ForestDesc& f, std::size_t index);

/// One file of an unpacked pack: a path relative to the output folder and its text.
struct UnpackedFile {
  std::string path;
  std::string text;
};
/// The JSON files that hold `f` (what `seedwood unpack` writes): the forest file `forestFileName`
/// first, then one species file per species that came from a file, at packedSpeciesPath (embedded
/// species stay embedded). Loading the forest file and packing it gives writePack(f) again. Pure.
[[nodiscard]] std::vector<UnpackedFile> unpackedFiles(const ForestDesc& f, const std::string& forestFileName);

/// The payload of writePack (before compression and header). Pure; for tests and tools.
[[nodiscard]] std::vector<uint8_t> packPayload(const ForestDesc& f);
/// A pack around any payload bytes: header, checksum, optional deflate. For tests and tools that
/// need packs with a valid checksum around a hand-made payload.
[[nodiscard]] std::vector<std::byte> sealPack(std::span<const uint8_t> payload, PackCompression compression);

/// What a pack's header says (for `seedwood info`); `ok` is false when there is no valid header.
struct PackHeader {
  bool ok = false;
  int version = 0;
  bool deflated = false;
  std::size_t payloadBytes = 0;  ///< inflated
  std::size_t storedBytes = 0;   ///< as stored after the header
};
/// The header of `bytes` without checking the payload. Pure.
[[nodiscard]] PackHeader readPackHeader(std::span<const std::byte> bytes);

}  // namespace seedwood::core
