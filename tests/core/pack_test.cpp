// Seed packs (core/io/seed_pack.h): exact round trips on every preset (forest, skeletons, frames),
// the size goal, and refusal of every truncation, bit flip and lying field with its byte offset.
#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

#include <gtest/gtest.h>

#include "forest/forest.h"
#include "fuzz/fuzz_pack.h"
#include "io/byte_writer.h"
#include "io/forest_io.h"
#include "io/load_scene.h"
#include "io/seed_pack.h"
#include "io/species_binary.h"
#include "math/rng.h"
#include "mesh_measures.h"
#include "skeleton/generate_skeleton.h"

namespace seedwood::core {
namespace {

namespace fs = std::filesystem;

template <class T>
std::string errorsOf(const Expected<T>& r) {
  return formatErrors(r.errors());
}

/// Every shipped preset as the scene a command would load: forests as they are, species as one tree.
std::vector<std::pair<std::string, ForestDesc>> presetScenes() {
  std::vector<std::pair<std::string, ForestDesc>> out;
  for (const char* folder : {"/forests", "/species"}) {
    std::vector<fs::path> paths;
    for (const auto& e : fs::directory_iterator(std::string(SEEDWOOD_PRESETS_DIR) + folder)) {
      if (e.path().extension() == ".json") paths.push_back(e.path());
    }
    std::sort(paths.begin(), paths.end());
    for (const fs::path& p : paths) {
      Expected<Scene> s = loadSceneFile(p.string(), 7);
      EXPECT_TRUE(s) << errorsOf(s);
      if (s) out.emplace_back(p.stem().string(), std::move(s).value().forest);
    }
  }
  return out;
}

ForestDesc presetForest(const std::string& name) {
  Expected<ForestDesc> f = loadForestFile(std::string(SEEDWOOD_PRESETS_DIR) + "/forests/" + name + ".json");
  EXPECT_TRUE(f) << errorsOf(f);
  return f ? f.value() : ForestDesc{};
}

std::span<const std::byte> asBytes(const std::vector<uint8_t>& v) {
  return {reinterpret_cast<const std::byte*>(v.data()), v.size()};
}

class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() / ("seedwood-pack-" + std::to_string(::getpid()) + "-" + info->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  [[nodiscard]] const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

/// Everything but the species paths (a pack gives species from files the path "species/ID.json").
void expectSameForest(const ForestDesc& a, const ForestDesc& b, const std::string& label) {
  EXPECT_EQ(a.name, b.name) << label;
  EXPECT_EQ(a.animationMode, b.animationMode) << label;
  // Like forest files, packs leave out the camera's near and far planes.
  EXPECT_EQ(a.camera.target, b.camera.target) << label;
  EXPECT_EQ(a.camera.yaw, b.camera.yaw) << label;
  EXPECT_EQ(a.camera.pitch, b.camera.pitch) << label;
  EXPECT_EQ(a.camera.distance, b.camera.distance) << label;
  EXPECT_EQ(a.camera.fovY, b.camera.fovY) << label;
  EXPECT_EQ(a.trees, b.trees) << label;
  EXPECT_EQ(a.winds, b.winds) << label;
  EXPECT_EQ(a.globalWind, b.globalWind) << label;
  ASSERT_EQ(a.species.size(), b.species.size()) << label;
  for (std::size_t i = 0; i < a.species.size(); ++i) {
    EXPECT_EQ(a.species[i].id, b.species[i].id) << label;
    EXPECT_EQ(a.species[i].params, b.species[i].params) << label;
    EXPECT_EQ(a.species[i].path.empty(), b.species[i].path.empty()) << label;
  }
}

/// A small valid payload written field by field (docs/seed-format.md, "Payload"), with knobs to lie.
struct TinyPayload {
  std::string name = "tiny";
  uint64_t speciesCount = 1;
  uint64_t blobRef = 0;
  uint64_t treeCount = 1;
  uint64_t treeSpecies = 0;
  float scale = 1;
  uint64_t windCount = 1;
  uint64_t keyCount = 2;
  float secondKeyTime = 5;
  bool trailingByte = false;

  [[nodiscard]] std::vector<uint8_t> bytes() const {
    ByteWriter w;
    w.string(name);
    w.u8(0);
    for (float v : {0.0f, 0.0f, 4.0f, 30.0f, 12.0f, 20.0f, 45.0f}) w.decimalFloat(v);
    w.varint(speciesCount);
    w.string("oak");
    w.u8(1);
    w.varint(blobRef);
    const std::vector<uint8_t> blob = encodeSpeciesBinary(SpeciesParams{});
    w.varint(blob.size());
    w.bytes(blob.data(), blob.size());
    w.varint(treeCount);
    w.varint(treeSpecies);
    w.svarint(42);
    for (float v : {3.5f, -2.0f, 0.0f, 90.0f}) {
      w.u8(8);
      w.decimalFloat(v);
    }
    w.u8(8);
    w.decimalFloat(scale);
    w.varint(windCount);
    w.string("w");
    w.u8(0);
    for (int i = 0; i < 9; ++i) w.decimalFloat(1);
    w.u8(1);
    w.u8(1);
    w.decimalFloat(1);
    w.varint(keyCount);
    w.decimalFloat(0);
    w.decimalFloat(1);
    w.decimalFloat(2);
    w.decimalFloat(secondKeyTime);
    w.decimalFloat(3);
    w.decimalFloat(4);
    w.u8(1);
    for (int i = 0; i < 6; ++i) w.decimalFloat(0.5f);
    if (trailingByte) w.u8(0);
    return std::move(w.data());
  }
  [[nodiscard]] std::string load() const {
    return errorsOf(loadPack(sealPack(bytes(), PackCompression::None), "t.swpack"));
  }
};

}  // namespace

TEST(Pack, EveryPresetLoadsBackExactlyWithTheSameSkeletons) {
  const auto scenes = presetScenes();
  ASSERT_GE(scenes.size(), 8u);
  for (const auto& [name, forest] : scenes) {
    const std::vector<std::byte> pack = writePack(forest);
    const Expected<ForestDesc> back = loadPack(pack, name);
    ASSERT_TRUE(back) << errorsOf(back);
    expectSameForest(forest, back.value(), name);
    for (std::size_t i = 0; i < forest.trees.size(); ++i) {
      const TreeInstance& t = back.value().trees[i];
      EXPECT_EQ(hashSkeleton(generateSkeleton(back.value().species[t.species].params, t.seed)),
                hashSkeleton(generateSkeleton(forest.species[forest.trees[i].species].params, forest.trees[i].seed)))
          << name << " tree " << i;
    }
    // Uncompressed, the same forest.
    const Expected<ForestDesc> plain = loadPack(writePack(forest, PackCompression::None), name);
    ASSERT_TRUE(plain) << errorsOf(plain);
    EXPECT_EQ(plain.value(), back.value()) << name;
    RecordProperty(name + "_pack_bytes", static_cast<int>(pack.size()));
  }
}

TEST(Pack, UnpackedJsonPacksAgainToTheSameBytes) {
  for (const auto& [name, forest] : presetScenes()) {
    const std::vector<std::byte> pack = writePack(forest);
    const Expected<ForestDesc> back = loadPack(pack, name);
    ASSERT_TRUE(back) << errorsOf(back);
    TempDir dir;
    const std::vector<UnpackedFile> files = unpackedFiles(back.value(), name + ".json");
    ASSERT_EQ(files.size(), 1 + forest.species.size()) << name;  // every preset species comes from a file
    for (const UnpackedFile& f : files) {
      fs::create_directories((dir.path() / f.path).parent_path());
      std::ofstream(dir.path() / f.path, std::ios::binary) << f.text;
    }
    const Expected<ForestDesc> json = loadForestFile((dir.path() / files[0].path).string());
    ASSERT_TRUE(json) << errorsOf(json);
    EXPECT_EQ(json.value(), back.value()) << name;
    EXPECT_EQ(writePack(json.value()), pack) << name;
    EXPECT_EQ(unpackedFiles(json.value(), name + ".json")[0].text, files[0].text) << name;
  }
}

TEST(Pack, TheRuntimeDrawsTheSameFramesFromThePack) {
  for (const std::string name : {"grove"}) {
    const ForestDesc json = presetForest(name);
    const Expected<ForestDesc> pack = loadPack(writePack(json), name);
    ASSERT_TRUE(pack) << errorsOf(pack);
    Forest a(json), b(pack.value());
    for (int frame = 0; frame < 3; ++frame) {
      const double t = 0.5 * frame;
      a.update(t, 0.5, unculledView(json.camera));
      b.update(t, 0.5, unculledView(pack.value().camera));
      Mesh ma, mb;
      a.appendMesh(unculledView(json.camera), MeshDetail{}, ma);
      b.appendMesh(unculledView(pack.value().camera), MeshDetail{}, mb);
      ASSERT_GT(ma.triangleCount(), 0u);
      EXPECT_TRUE(test::sameMeshBytes(ma, mb)) << name << " frame " << frame;
    }
  }
}

TEST(Pack, The256TreeForestFitsIn4Kilobytes) {
  const ForestDesc f = presetForest("forest256");
  ASSERT_EQ(f.trees.size(), 256u);
  const std::vector<std::byte> pack = writePack(f);
  EXPECT_LE(pack.size(), 4096u);
  EXPECT_LT(pack.size(), writePack(f, PackCompression::None).size());  // deflate pays here
  EXPECT_TRUE(readPackHeader(pack).deflated);
  RecordProperty("forest256_pack_bytes", static_cast<int>(pack.size()));
}

TEST(Pack, ArbitraryFloatsAndEdgeValuesSurviveBitForBit) {
  ForestDesc f = presetForest("grove");
  Rng rng(77);
  for (TreeInstance& t : f.trees) {
    t.transform.position = {rng.uniform() * 200 - 100, rng.uniform() * 200 - 100, rng.uniform()};
    t.transform.yaw = rng.uniform() * 360;
    t.transform.scale = 0.01f + rng.uniform();
    t.seed = static_cast<uint32_t>(rng.next());
  }
  f.trees[0].transform.position.z = -0.0f;
  f.trees[1].transform.position.x = -100000;
  f.trees[2].seed = 0xFFFFFFFF;
  f.trees[3].seed = 0;
  f.trees[4].transform.scale = 100;
  f.winds[0].trajectory.keys[1].time = 1.0f / 3.0f;
  const Expected<ForestDesc> back = loadPack(writePack(f), "arbitrary");
  ASSERT_TRUE(back) << errorsOf(back);
  expectSameForest(f, back.value(), "arbitrary");
  EXPECT_TRUE(std::signbit(back.value().trees[0].transform.position.z));
}

TEST(Pack, EveryTruncationIsRefusedWithAByteOffset) {
  for (const std::string name : {"grove", "forest256"}) {
    const std::vector<std::byte> pack = writePack(presetForest(name));
    for (std::size_t n = 0; n < pack.size(); ++n) {
      const Expected<ForestDesc> r = loadPack(std::span(pack).first(n), "cut.swpack");
      ASSERT_FALSE(r) << name << " cut at " << n;
      EXPECT_NE(errorsOf(r).find("byte "), std::string::npos) << errorsOf(r);
    }
    const std::vector<uint8_t> payload = packPayload(presetForest(name));
    for (std::size_t n = 0; n < payload.size(); ++n) {
      const Expected<ForestDesc> r = loadPack(sealPack(std::span(payload).first(n), PackCompression::None), "cut.swpack");
      ASSERT_FALSE(r) << name << " payload cut at " << n;
      EXPECT_NE(errorsOf(r).find("byte "), std::string::npos) << errorsOf(r);
    }
  }
}

TEST(Pack, EveryBitFlipIsRefused) {
  for (const std::string name : {"grove", "forest256"}) {
    const std::vector<std::byte> pack = writePack(presetForest(name));
    for (std::size_t i = 0; i < pack.size() * 8; ++i) {
      std::vector<std::byte> bad = pack;
      bad[i / 8] ^= static_cast<std::byte>(1u << (i % 8));
      ASSERT_FALSE(loadPack(bad, "flip.swpack")) << name << " bit " << i;
    }
  }
}

TEST(Pack, HeaderProblemsGiveExactErrors) {
  const std::vector<std::byte> good = writePack(presetForest("grove"));
  const auto with = [&](std::size_t at, uint8_t v) {
    std::vector<std::byte> b = good;
    b[at] = static_cast<std::byte>(v);
    return errorsOf(loadPack(b, "p"));
  };
  EXPECT_EQ(with(0, 'X'), "p: byte 0: not a seed pack (wrong magic, expected \"SWPK\")\n");
  EXPECT_EQ(errorsOf(loadPack(asBytes({'{', '}'}), "p")), "p: byte 0: not a seed pack (wrong magic, expected \"SWPK\")\n");
  EXPECT_EQ(errorsOf(loadPack(asBytes({'S', 'W'}), "p")),
            "p: byte 2: truncated: a seed pack starts with an 18-byte header, got 2 bytes\n");
  EXPECT_EQ(with(4, 2), "p: byte 4: format version 2 is newer than this build, which reads version 1\n");
  EXPECT_EQ(with(5, 0x81), "p: byte 5: unknown flags 129\n");
  EXPECT_EQ(with(9, 0x7f).substr(0, 22), "p: byte 6: payload of ");
  std::vector<std::byte> longer = good;
  longer.push_back(std::byte{0});
  EXPECT_EQ(errorsOf(loadPack(longer, "p")), "p: byte 10: the header gives " + std::to_string(good.size() - 18) +
                                                   " payload bytes, the pack has " + std::to_string(good.size() - 17) +
                                                   " (trailing bytes)\n");
  const std::string crc = with(good.size() - 1, static_cast<uint8_t>(good.back()) ^ 1);
  EXPECT_EQ(crc.substr(0, 34), "p: byte 14: checksum mismatch (sto") << crc;
}

TEST(Pack, PayloadProblemsNameTheValueAndItsByte) {
  ASSERT_EQ(TinyPayload{}.load(), "");
  // Offsets: the header (18), "tiny" (5), the animation (1) and the camera (11) put the species count
  // at byte 35; then the count (1), "oak" (4), the source (1), the reference (1), the blob's size (1),
  // the blob and the tree count (1) come before the first tree's species index.
  const std::size_t blobBytes = encodeSpeciesBinary(SpeciesParams{}).size();
  ASSERT_LT(blobBytes, 128u);
  EXPECT_EQ((TinyPayload{.speciesCount = 300}).load().substr(0, 68),
            "t.swpack: /species: byte 35: count 300 is more than the 256 allowed\n");
  // 200 species cannot fit in what follows: refused before anything is allocated.
  EXPECT_NE((TinyPayload{.speciesCount = 200}).load().find("count 200 needs at least 800 bytes"), std::string::npos);
  EXPECT_NE((TinyPayload{.treeCount = 90000}).load().find("/trees: byte"), std::string::npos);
  EXPECT_NE((TinyPayload{.blobRef = 1}).load().find("/species/0/params: byte"), std::string::npos);
  EXPECT_NE((TinyPayload{.treeSpecies = 1}).load().find("/trees/0/species: byte " + std::to_string(35 + 9 + blobBytes) +
                                                        ": species index 1 out of range: the pack has 1 species"),
            std::string::npos)
      << (TinyPayload{.treeSpecies = 1}).load();
  EXPECT_NE((TinyPayload{.scale = 0}).load().find("/trees/0/scale: byte"), std::string::npos);
  EXPECT_NE((TinyPayload{.scale = 0}).load().find("must be in (0, 100], got 0"), std::string::npos);
  EXPECT_NE((TinyPayload{.keyCount = 5000}).load().find("/winds/0/trajectory/keys: byte"), std::string::npos);
  EXPECT_NE((TinyPayload{.secondKeyTime = -1}).load().find("/winds/0/trajectory/keys/1/t: byte"), std::string::npos);
  EXPECT_NE((TinyPayload{.trailingByte = true}).load().find("1 unexpected bytes after the global wind"), std::string::npos);
  EXPECT_NE((TinyPayload{.name = "\xff"}).load().find("t.swpack: /name: byte 18: string is not valid UTF-8"), std::string::npos);
  // A deflate flag on data that is not deflated.
  std::vector<std::byte> notDeflated = sealPack(TinyPayload{}.bytes(), PackCompression::None);
  notDeflated[5] = std::byte{1};
  EXPECT_NE(errorsOf(loadPack(notDeflated, "p")).find("checksum mismatch"), std::string::npos);
}

TEST(Pack, MutatedPayloadsFailOrAreExactlyThePayloadOfWhatTheyGive) {
  std::vector<std::vector<uint8_t>> seeds = {TinyPayload{}.bytes(), packPayload(presetForest("grove"))};
  Rng rng(4242);
  int accepted = 0;
  for (int i = 0; i < 3000; ++i) {
    std::vector<uint8_t> bytes = seeds[rng.below(static_cast<uint32_t>(seeds.size()))];
    for (uint32_t k = 0, edits = 1 + rng.below(3); k < edits; ++k) {
      const auto n = static_cast<uint32_t>(bytes.size());
      switch (rng.below(4)) {
        case 0: bytes[rng.below(n)] ^= static_cast<uint8_t>(1u << rng.below(8)); break;
        case 1: bytes[rng.below(n)] = static_cast<uint8_t>(rng.next()); break;
        case 2: bytes.erase(bytes.begin() + rng.below(n)); break;
        default: bytes.insert(bytes.begin() + rng.below(n), static_cast<uint8_t>(rng.next())); break;
      }
    }
    fuzz::fuzzPack(bytes.data(), bytes.size());  // traps on a broken contract
    accepted += loadPack(sealPack(bytes, PackCompression::None), "m") ? 1 : 0;
  }
  RecordProperty("accepted_mutations", accepted);
}

TEST(Pack, TheFuzzCorpusHoldsTheCurrentPresetPacks) {
  for (const std::string name : {"grove", "forest256"}) {
    const std::string path = std::string(SEEDWOOD_SOURCE_DIR) + "/tests/fuzz/corpus/pack/" + name + ".swpack";
    std::ifstream in(path, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::vector<std::byte> pack = writePack(presetForest(name));
    EXPECT_TRUE(bytes.size() == pack.size() && std::memcmp(bytes.data(), pack.data(), pack.size()) == 0)
        << path << " is out of date: run `seedwood pack presets/forests/" << name << ".json -o " << path << "`";
    std::ifstream p(std::string(SEEDWOOD_SOURCE_DIR) + "/tests/fuzz/corpus/pack/" + name + ".payload", std::ios::binary);
    const std::vector<char> payload((std::istreambuf_iterator<char>(p)), std::istreambuf_iterator<char>());
    const std::vector<uint8_t> expected = packPayload(presetForest(name));
    EXPECT_TRUE(payload.size() == expected.size() && std::memcmp(payload.data(), expected.data(), expected.size()) == 0)
        << name << ".payload is out of date: it is the inflated payload of " << name << ".swpack (bytes 18 on)";
  }
}

}  // namespace seedwood::core
