#include "io/species_binary.h"

#include <algorithm>
#include <cstdio>
#include <type_traits>

#include <zlib.h>

#include "io/byte_reader.h"
#include "io/byte_writer.h"
#include "species/param_table.h"
#include "species/validate_species.h"

namespace seedwood::core {

namespace {

constexpr std::size_t kChecksumBytes = 4;

/// The name's length bound, from the parameter table.
std::size_t maxNameChars() {
  std::size_t n = 0;
  SpeciesParams dummy;
  visitSpeciesFields(dummy, [&](auto& field, const FieldInfo& info) {
    if constexpr (std::is_same_v<std::remove_cvref_t<decltype(field)>, std::string>) n = static_cast<std::size_t>(info.max);
  });
  return n;
}

/// First byte of the optional physical response section; never a curated seed count (1 to kMaxCuratedSeeds).
constexpr uint8_t kPhysicsSectionTag = 0x50;  // 'P'
static_assert(kPhysicsSectionTag > kMaxCuratedSeeds);

/// Calls f(float&, info) for each physics field of `s`, in table order.
template <class S, class F>
void visitPhysics(S& s, F f) {
  visitSpeciesFields(s, [&](auto& field, const FieldInfo& info) {
    if constexpr (std::is_same_v<std::remove_cvref_t<decltype(field)>, float>) {
      if (info.group == kPhysicsGroup) f(field, info);
    }
  });
}

/// The defaults of the physics fields, in table order (at most 8: one mask byte).
std::vector<float> physicsDefaults() {
  std::vector<float> out;
  const SpeciesParams d;
  visitPhysics(d, [&](const float& v, const FieldInfo&) { out.push_back(v); });
  return out;
}

uint32_t crc32Of(std::span<const uint8_t> bytes) {
  return static_cast<uint32_t>(::crc32(::crc32(0L, Z_NULL, 0), bytes.data(), static_cast<uInt>(bytes.size())));
}

std::string fieldPointer(const FieldInfo& info, int level) {
  if (level >= 0) return "/levels/" + std::to_string(level) + "/" + std::string(info.key);
  return info.group.empty() ? "/" + std::string(info.key) : "/" + std::string(info.group) + "/" + std::string(info.key);
}

template <class T>
void writeValue(ByteWriter& w, const T& v) {
  if constexpr (std::is_same_v<T, float>) {
    w.decimalFloat(v);
  } else if constexpr (std::is_same_v<T, Color>) {
    w.decimalFloat(v.r);
    w.decimalFloat(v.g);
    w.decimalFloat(v.b);
  } else if constexpr (std::is_same_v<T, bool>) {
    w.u8(v ? 1 : 0);
  } else {
    static_assert(std::is_same_v<T, std::string>);  // the name, written first instead
  }
}

template <class T>
void readValue(ByteReader& r, T& out, const std::string& p) {
  if constexpr (std::is_same_v<T, float>) {
    (void)r.decimalFloat(out, p);
  } else if constexpr (std::is_same_v<T, Color>) {
    (void)r.decimalFloat(out.r, p + "/0");
    (void)r.decimalFloat(out.g, p + "/1");
    (void)r.decimalFloat(out.b, p + "/2");
  } else if constexpr (std::is_same_v<T, bool>) {
    uint8_t b = 0;
    if (r.choice(b, 2, p)) out = b != 0;
  }
}

}  // namespace

std::vector<uint8_t> encodeSpeciesBinary(const SpeciesParams& s) {
  ByteWriter w;
  w.u8(static_cast<uint8_t>(kSpeciesBinaryVersion));
  w.string(s.name);
  w.u8(static_cast<uint8_t>(std::clamp(s.levels, 0, kMaxLevels)));
  visitSpeciesFields(s, [&](const auto& field, const FieldInfo& info) {
    if (info.group != kPhysicsGroup) writeValue(w, field);
  });
  for (int i = 0; i < std::clamp(s.levels, 0, kMaxLevels); ++i) {
    visitLevelFields(s.level[static_cast<std::size_t>(i)], [&](const auto& field, const FieldInfo&) { writeValue(w, field); });
  }
  // The physical response, only when a field differs from its default: the tag, a mask of the fields that
  // follow (bit i: the i-th physics field of the table), then those fields. Without it: earlier builds' bytes.
  if (!(s.physics == SpeciesPhysics{})) {
    const std::vector<float> defaults = physicsDefaults();
    uint8_t mask = 0;
    std::size_t bit = 0;
    visitPhysics(s, [&](const float& field, const FieldInfo&) {
      if (field != defaults[bit]) mask = static_cast<uint8_t>(mask | (1u << bit));
      ++bit;
    });
    w.u8(kPhysicsSectionTag);
    w.u8(mask);
    bit = 0;
    visitPhysics(s, [&](const float& field, const FieldInfo&) {
      if ((mask >> bit++) & 1u) w.decimalFloat(field);
    });
  }
  // The curated seed list, only when non-empty: a species without one has the bytes of earlier builds.
  if (!s.curatedSeeds.empty()) {
    w.varint(s.curatedSeeds.size());
    for (const uint32_t seed : s.curatedSeeds) w.varint(seed);
  }
  w.u32(crc32Of(w.data()));
  return std::move(w.data());
}

Expected<SpeciesParams> decodeSpeciesBinary(std::span<const uint8_t> bytes, std::string_view name) {
  const std::string file(name);
  const auto fail = [&](std::string pointer, std::string message) {
    return Expected<SpeciesParams>::failure({LoadError{file, std::move(pointer), std::move(message)}});
  };
  if (bytes.size() > kMaxSpeciesBinaryBytes) {
    return fail("", "binary seed is " + std::to_string(bytes.size()) + " bytes, more than the " +
                        std::to_string(kMaxSpeciesBinaryBytes) + " allowed");
  }
  if (bytes.size() < 1 + kChecksumBytes) {
    return fail("", "truncated: a binary seed has at least " + std::to_string(1 + kChecksumBytes) + " bytes, got " +
                        std::to_string(bytes.size()));
  }
  try {
    const std::span<const uint8_t> body = bytes.first(bytes.size() - kChecksumBytes);
    ByteReader tail(bytes.subspan(body.size()), body.size());
    uint32_t stored = 0;
    (void)tail.u32(stored, "");
    if (const uint32_t computed = crc32Of(body); stored != computed) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "byte %zu: checksum mismatch (stored %08x, computed %08x): corrupted or truncated",
                    body.size(), stored, computed);
      return fail("", buf);
    }
    ByteReader r(body);
    uint8_t version = 0;
    (void)r.u8(version, "");
    if (version != kSpeciesBinaryVersion) {
      return fail("", "byte 0: unsupported version " + std::to_string(version) + " (this build reads version " +
                          std::to_string(kSpeciesBinaryVersion) + ")");
    }
    SpeciesParams s;
    (void)r.string(s.name, maxNameChars(), "/name");
    uint8_t levels = 0;
    if (r.choice(levels, kMaxLevels + 1, "/levels")) s.levels = levels;
    visitSpeciesFields(s, [&](auto& field, const FieldInfo& info) {
      if (info.group != kPhysicsGroup) readValue(r, field, fieldPointer(info, -1));
    });
    for (int i = 0; i < s.levels && r.ok(); ++i) {
      visitLevelFields(s.level[static_cast<std::size_t>(i)],
                       [&](auto& field, const FieldInfo& info) { readValue(r, field, fieldPointer(info, i)); });
    }
    if (r.ok() && !r.atEnd() && body[r.offset()] == kPhysicsSectionTag) {  // the optional physical response
      uint8_t tag = 0, mask = 0;
      (void)r.u8(tag, "/physics");
      const std::size_t maskAt = r.offset();
      const std::size_t fields = physicsDefaults().size();
      if (r.u8(mask, "/physics") && (mask == 0 || (mask >> fields) != 0)) {
        (void)r.failAt(maskAt, "/physics", "physics field mask " + std::to_string(mask) + " is not in [1, " +
                                               std::to_string((1u << fields) - 1) + "]");
      }
      std::size_t bit = 0;
      const std::vector<float> defaults = physicsDefaults();
      visitPhysics(s, [&](float& field, const FieldInfo& info) {
        const std::size_t i = bit++;
        if (((mask >> i) & 1u) == 0 || !r.ok()) return;
        const std::size_t at = r.offset();
        const std::string p = fieldPointer(info, -1);
        readValue(r, field, p);
        // Canonical: a field at its default is never written (one species, one byte string).
        if (r.ok() && field == defaults[i]) (void)r.failAt(at, p, "holds its default " + formatFloat(field) + ", which is never written");
      });
    }
    if (r.ok() && !r.atEnd()) {  // the optional curated seed list: a count in [1, kMaxCuratedSeeds], then the seeds
      const std::string p = "/" + std::string(kCuratedSeedsInfo.key);
      const std::size_t at = r.offset();
      std::size_t n = 0;
      if (r.count(n, kMaxCuratedSeeds, 1, p) && n == 0) {
        (void)r.failAt(at, p, "a curated seed list of 0 seeds is never written (1 to " + std::to_string(kMaxCuratedSeeds) +
                                  " seeds follow the last level, or nothing)");
      }
      for (std::size_t i = 0; i < n && r.ok(); ++i) {
        uint64_t seed = 0;
        const std::size_t seedAt = r.offset();
        const std::string sp = p + "/" + std::to_string(i);
        if (r.varint(seed, sp) && seed > 0xFFFFFFFFu) (void)r.failAt(seedAt, sp, "seed " + std::to_string(seed) + " is above 4294967295");
        if (r.ok()) s.curatedSeeds.push_back(static_cast<uint32_t>(seed));
      }
      if (r.ok() && !r.atEnd()) (void)r.fail("", std::to_string(r.remaining()) + " unexpected bytes after the curated seeds");
    }
    if (const auto& e = r.error()) return fail(e->pointer, "byte " + std::to_string(e->offset) + ": " + e->message);

    std::vector<LoadError> errors;
    for (const Problem& p : validateSpecies(s)) errors.push_back(LoadError{file, p.pointer, p.message});
    if (!errors.empty()) return Expected<SpeciesParams>::failure(std::move(errors));
    return s;
  } catch (const std::exception& e) {
    return fail("", std::string("cannot decode: ") + e.what());
  }
}

}  // namespace seedwood::core
