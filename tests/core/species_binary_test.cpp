// The binary species (core/io/species_binary.h): exact round trips, its size, and refusal of every
// corruption (checksum), of names that are not UTF-8 and of invalid species.
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <zlib.h>

#include "io/species_binary.h"
#include "io/species_io.h"
#include "species/param_table.h"
#include "species/validate_species.h"

namespace seedwood::core {
namespace {

template <class T>
std::string errorsOf(const Expected<T>& r) {
  return formatErrors(r.errors());
}

SpeciesParams handmade() {
  SpeciesParams s;
  s.name = "Weeping test \"willow\" 🌳";
  s.trunkLength = 7.25f;
  s.trunkDiameter = 0.33f;
  s.taper = 1.0f / 3.0f;  // no decimal form: stored as float bits
  s.levels = 2;
  s.level[0] = {5, 1.5f, 0.3f, 0.97f, 0.61f, 0.2f, 0.55f, 62.5f, 12, 137.5f, 7.5f, -12.5f, true};
  s.level[1] = {7, 2, 0.1f, 1, 0.43f, 0.35f, 0.4f, 40, 9, 90, 20, -30, false};
  s.leafSize = 0.061f;
  s.leafColor = {0.1f, 0.52f, 0.07f};
  return s;
}

/// `body` (everything but the checksum) with a fresh CRC-32 appended.
std::vector<uint8_t> sealed(std::vector<uint8_t> body) {
  const auto crc = static_cast<uint32_t>(crc32(crc32(0L, Z_NULL, 0), body.data(), static_cast<uInt>(body.size())));
  for (int i = 0; i < 4; ++i) body.push_back(static_cast<uint8_t>(crc >> (8 * i)));
  return body;
}
std::vector<uint8_t> bodyOf(const std::vector<uint8_t>& bytes) { return {bytes.begin(), bytes.end() - 4}; }

std::vector<SpeciesParams> presets() {
  std::vector<SpeciesParams> out;
  for (const auto& e : std::filesystem::directory_iterator(std::string(SEEDWOOD_PRESETS_DIR) + "/species")) {
    if (auto sp = loadSpeciesFile(e.path().string())) out.push_back(sp.value());
  }
  return out;
}

}  // namespace

TEST(SpeciesBinary, EncodeThenDecodeGivesTheSameSpeciesBitForBit) {
  const SpeciesParams s = handmade();
  ASSERT_TRUE(validateSpecies(s).empty());
  const Expected<SpeciesParams> r = decodeSpeciesBinary(encodeSpeciesBinary(s), "handmade");
  ASSERT_TRUE(r) << errorsOf(r);
  EXPECT_EQ(r.value(), s);
  EXPECT_EQ(r.value().taper, 1.0f / 3.0f);
  EXPECT_EQ(encodeSpeciesBinary(r.value()), encodeSpeciesBinary(s));
}

TEST(SpeciesBinary, ShortDecimalsTakeOneByteAndOtherFloatsFive) {
  SpeciesParams s;
  s.name = "";
  s.levels = 0;
  visitSpeciesFields(s, [](auto& field, const FieldInfo& info) {
    if (info.group == kPhysicsGroup) return;  // at their defaults: no physics section
    if constexpr (std::is_same_v<std::remove_cvref_t<decltype(field)>, float>) field = 0;
    if constexpr (std::is_same_v<std::remove_cvref_t<decltype(field)>, Color>) field = {0, 0, 0};
  });
  // version, "" (length 0), levels, 19 numbers of one byte each, CRC-32.
  EXPECT_EQ(encodeSpeciesBinary(s).size(), 1u + 1 + 1 + 19 + 4);
  s.leafSize = 0.25f;  // mantissa 25, 2 digits: zigzag(25) × 8 + 2 = 402, a 2-byte varint
  EXPECT_EQ(encodeSpeciesBinary(s).size(), 1u + 1 + 1 + 19 + 1 + 4);
  s.leafSize = 1.0f / 3.0f;  // tag 7 + the float's 4 bytes
  EXPECT_EQ(encodeSpeciesBinary(s).size(), 1u + 1 + 1 + 19 + 4 + 4);
}

TEST(SpeciesBinary, WorstCaseValidSpeciesFitsIn1024Bytes) {
  SpeciesParams s = handmade();
  s.levels = kMaxLevels;
  s.name.clear();
  for (int i = 0; i < 64; ++i) s.name += "\xf0\x9f\x8c\xb3";  // 🌳: 64 characters of 4 bytes
  const float third = 1.0f / 3.0f;  // every number without a decimal form: 5 bytes each
  visitSpeciesFields(s, [&](auto& field, const FieldInfo&) {
    if constexpr (std::is_same_v<std::remove_cvref_t<decltype(field)>, float>) field = third;
    if constexpr (std::is_same_v<std::remove_cvref_t<decltype(field)>, Color>) field = {third, third, third};
  });
  s.wobble = third / 2;
  for (LevelParams& l : s.level) {
    l = {1.5f, 0.5f, 0.1f, 0.9f, 0.5f, 0.5f, 0.5f, 45.5f, 10.5f, 137.5f, 15.5f, 1.5f, true};
    visitLevelFields(l, [&](auto& field, const FieldInfo&) {
      if constexpr (std::is_same_v<std::remove_cvref_t<decltype(field)>, float>) field = field + third;
    });
    l.insertMin = 0.1f + third;
    l.insertMax = 0.5f + third;
  }
  ASSERT_TRUE(validateSpecies(s).empty()) << validateSpecies(s)[0].pointer << " " << validateSpecies(s)[0].message;
  const std::vector<uint8_t> bytes = encodeSpeciesBinary(s);
  // version, name (2-byte length + 256), levels, 19 numbers, 4 × (12 numbers + bool), the physics section (tag,
  // mask, 6 numbers), CRC: the bound is loose.
  EXPECT_NE(s.physics, SpeciesPhysics{});
  EXPECT_LE(bytes.size(), 1u + 2 + 256 + 1 + 19 * 5 + 4 * (12 * 5 + 1) + 2 + 6 * 5 + 4);
  EXPECT_LE(bytes.size(), kMaxSpeciesBinaryBytes);
  const Expected<SpeciesParams> r = decodeSpeciesBinary(bytes, "worst");
  ASSERT_TRUE(r) << errorsOf(r);
  EXPECT_EQ(r.value(), s);
}

TEST(SpeciesBinary, EveryBitFlipAndTruncationOfEveryPresetIsRefused) {
  const std::vector<SpeciesParams> species = presets();
  ASSERT_GE(species.size(), 6u);
  for (const SpeciesParams& s : species) {
    const std::vector<uint8_t> good = encodeSpeciesBinary(s);
    ASSERT_TRUE(decodeSpeciesBinary(good, s.name));
    for (std::size_t n = 0; n < good.size(); ++n) {
      const std::vector<uint8_t> cut(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(n));
      EXPECT_FALSE(decodeSpeciesBinary(cut, s.name)) << s.name << " cut at " << n;
    }
    for (std::size_t i = 0; i < good.size() * 8; ++i) {
      std::vector<uint8_t> bad = good;
      bad[i / 8] ^= static_cast<uint8_t>(1u << (i % 8));
      const Expected<SpeciesParams> r = decodeSpeciesBinary(bad, s.name);
      ASSERT_FALSE(r) << s.name << " bit " << i;
      EXPECT_NE(errorsOf(r).find("checksum mismatch"), std::string::npos) << errorsOf(r);
    }
  }
}

TEST(SpeciesBinary, BadInputsGiveExactErrors) {
  const std::vector<uint8_t> good = encodeSpeciesBinary(handmade());
  std::vector<uint8_t> version3 = bodyOf(good);
  version3[0] = 3;
  SpeciesParams badName = handmade();
  badName.name = "bad \xc3\x28 name";  // an invalid 2-byte sequence
  SpeciesParams overlong = handmade();
  overlong.name = "\xc0\xaf";  // overlong '/'
  SpeciesParams exploding;
  exploding.levels = 4;
  for (LevelParams& l : exploding.level) l.children = 60;
  std::vector<uint8_t> trailing = bodyOf(good);
  trailing.push_back(0);
  std::vector<uint8_t> badBool = bodyOf(good);
  // The last level's leader flag is the last byte before the checksum.
  badBool.back() = 2;

  EXPECT_EQ(errorsOf(decodeSpeciesBinary(std::vector<uint8_t>(kMaxSpeciesBinaryBytes + 1, 0), "b")),
            "b: binary seed is 1025 bytes, more than the 1024 allowed\n");
  EXPECT_EQ(errorsOf(decodeSpeciesBinary(std::vector<uint8_t>{2, 0, 0}, "b")),
            "b: truncated: a binary seed has at least 5 bytes, got 3\n");
  EXPECT_EQ(errorsOf(decodeSpeciesBinary(sealed(version3), "b")), "b: byte 0: unsupported version 3 (this build reads version 2)\n");
  EXPECT_EQ(errorsOf(decodeSpeciesBinary(encodeSpeciesBinary(badName), "b")), "b: /name: byte 1: string is not valid UTF-8\n");
  EXPECT_EQ(errorsOf(decodeSpeciesBinary(encodeSpeciesBinary(overlong), "b")), "b: /name: byte 1: string is not valid UTF-8\n");
  EXPECT_EQ(errorsOf(decodeSpeciesBinary(sealed(trailing), "b")),
            "b: /curatedSeeds: byte " + std::to_string(good.size() - 4) +
                ": a curated seed list of 0 seeds is never written (1 to 16 seeds follow the last level, or nothing)\n");
  EXPECT_EQ(errorsOf(decodeSpeciesBinary(sealed(badBool), "b")),
            "b: /levels/1/leader: byte " + std::to_string(good.size() - 5) + ": must be in [0, 1], got 2\n");
  EXPECT_EQ(errorsOf(decodeSpeciesBinary(encodeSpeciesBinary(exploding), "b")).substr(0, 55),
            "b: /levels: this species would make up to 2.4e7 branche");
  // A MessagePack seed of earlier builds (an array header) is refused by its version byte.
  std::vector<uint8_t> msgpack = {0xdc, 0x00, 0x2a, 0x01};
  EXPECT_EQ(errorsOf(decodeSpeciesBinary(sealed(msgpack), "b")), "b: byte 0: unsupported version 220 (this build reads version 2)\n");
}

TEST(SpeciesBinary, Utf8ValidationFollowsTheStandard) {
  for (const std::string ok : {"", "oak", "é", "€", "🌳", "\xf4\x8f\xbf\xbf"}) {
    SpeciesParams s = handmade();
    s.name = ok;
    EXPECT_TRUE(decodeSpeciesBinary(encodeSpeciesBinary(s), "b")) << ok;
  }
  for (const std::string bad : {"\x80", "\xc2", "\xe0\x80\x80", "\xed\xa0\x80", "\xf4\x90\x80\x80", "\xf5\x80\x80\x80", "a\xffz"}) {
    SpeciesParams s = handmade();
    s.name = bad;
    EXPECT_FALSE(decodeSpeciesBinary(encodeSpeciesBinary(s), "b"));
  }
}

}  // namespace seedwood::core

namespace seedwood::core {

// The seeds of the species_binary fuzz target (tools/fuzz) are the shipped species' binary forms, kept
// in tests/fuzz/corpus/species_binary/ and checked here against the encoder (SEEDWOOD_UPDATE_REFERENCES=1
// rewrites them: tools/update_references.sh).
TEST(SpeciesBinary, TheFuzzCorpusHoldsTheShippedSpeciesBinaryForms) {
  const std::filesystem::path dir = std::filesystem::path(SEEDWOOD_SOURCE_DIR) / "tests/fuzz/corpus/species_binary";
  const bool update = std::getenv("SEEDWOOD_UPDATE_REFERENCES") != nullptr;
  int checked = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(SEEDWOOD_PRESETS_DIR) + "/species")) {
    const Expected<SpeciesParams> sp = loadSpeciesFile(e.path().string());
    ASSERT_TRUE(sp) << e.path();
    const std::vector<uint8_t> expected = encodeSpeciesBinary(sp.value());
    const std::filesystem::path seed = dir / (e.path().stem().string() + ".swseed");
    if (update) {
      std::filesystem::create_directories(dir);
      std::ofstream(seed, std::ios::binary).write(reinterpret_cast<const char*>(expected.data()),
                                                  static_cast<std::streamsize>(expected.size()));
    }
    std::ifstream in(seed, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_TRUE(bytes.size() == expected.size() && std::memcmp(bytes.data(), expected.data(), expected.size()) == 0)
        << seed << " is out of date: run SEEDWOOD_UPDATE_REFERENCES=1 seedwood_core_tests --gtest_filter="
        << "SpeciesBinary.TheFuzzCorpusHoldsTheShippedSpeciesBinaryForms";
    ++checked;
  }
  EXPECT_GE(checked, 6);
  // And one with the optional physics section (no shipped species has one).
  Expected<SpeciesParams> oak = loadSpeciesFile(std::string(SEEDWOOD_PRESETS_DIR) + "/species/oak.json");
  ASSERT_TRUE(oak);
  SpeciesParams withPhysics = oak.value();
  withPhysics.physics.stiffnessScale = 2;
  withPhysics.physics.settleTime = 0.5f;
  withPhysics.physics.blendTime = 0.4f;
  const std::vector<uint8_t> expected = encodeSpeciesBinary(withPhysics);
  const std::filesystem::path seed = dir / "oak-physics.swseed";
  if (update) {
    std::ofstream(seed, std::ios::binary).write(reinterpret_cast<const char*>(expected.data()),
                                                static_cast<std::streamsize>(expected.size()));
  }
  std::ifstream in(seed, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_TRUE(bytes.size() == expected.size() && std::memcmp(bytes.data(), expected.data(), expected.size()) == 0)
      << seed << " is out of date";
}

// The optional physical response section (tag 0x50, field mask, the fields not at their default): a mask
// of no field or of a field the table lacks, and a field written at its default, are refused with the byte.
TEST(SpeciesBinary, AMalformedPhysicsSectionIsRefusedWithItsByte) {
  SpeciesParams s = handmade();
  const std::vector<uint8_t> plain = encodeSpeciesBinary(s);
  s.physics.settleTime = 0.5f;  // one byte: mantissa 5, one digit
  const std::vector<uint8_t> good = encodeSpeciesBinary(s);
  ASSERT_EQ(good.size(), plain.size() + 3);  // tag, mask, the value
  const size_t tagAt = plain.size() - 4;
  EXPECT_EQ(good[tagAt], 0x50);
  ASSERT_TRUE(decodeSpeciesBinary(good, "good.bin"));
  for (const uint8_t mask : {uint8_t{0}, uint8_t{0x40}}) {
    std::vector<uint8_t> bad = bodyOf(good);
    bad[tagAt + 1] = mask;
    const Expected<SpeciesParams> r = decodeSpeciesBinary(sealed(bad), "bad.bin");
    ASSERT_FALSE(r) << int{mask};
    EXPECT_EQ(r.errors()[0].pointer, "/physics");
    EXPECT_NE(r.errors()[0].message.find("byte " + std::to_string(tagAt + 1)), std::string::npos) << errorsOf(r);
  }
  std::vector<uint8_t> atDefault = bodyOf(good);
  atDefault[tagAt + 2] = 3 * 2 * 8;  // the decimal 3 (zigzag 6, no digit): the default settle time
  const Expected<SpeciesParams> r = decodeSpeciesBinary(sealed(atDefault), "bad.bin");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.errors()[0].pointer, "/physics/settleTime");
  EXPECT_NE(r.errors()[0].message.find("default"), std::string::npos) << errorsOf(r);
}

}  // namespace seedwood::core
