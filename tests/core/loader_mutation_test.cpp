// A deterministic mini-fuzzer run by every test pass (and under ASan + UBSan in CI): thousands of
// byte-level mutations of the shipped presets and their binary seeds go through every loader.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fuzz/fuzz_loaders.h"
#include "math/rng.h"

namespace seedwood::core {
namespace {

std::vector<std::vector<uint8_t>> corpus() {
  std::vector<std::vector<uint8_t>> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(SEEDWOOD_PRESETS_DIR)) {
    if (e.path().extension() != ".json" || std::filesystem::file_size(e.path()) > 8192) continue;
    std::ifstream f(e.path(), std::ios::binary);
    out.emplace_back(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
    if (auto sp = parseSpecies(std::string_view(reinterpret_cast<const char*>(out.back().data()), out.back().size()), "x"))
      out.push_back(encodeSpeciesBinary(sp.value()));
  }
  return out;
}

/// One random edit: flip a byte, insert a digit or a structural character, delete, or truncate.
void mutate(std::vector<uint8_t>& bytes, Rng& rng) {
  static constexpr char kInteresting[] = "0123456789-.eE+[]{}\",:nul \xff\x00";
  const auto n = static_cast<uint32_t>(bytes.size());
  switch (rng.below(5)) {
    case 0: if (n) bytes[rng.below(n)] = static_cast<uint8_t>(rng.next()); break;
    case 1: bytes.insert(bytes.begin() + (n ? rng.below(n) : 0), static_cast<uint8_t>(kInteresting[rng.below(sizeof kInteresting - 1)])); break;
    case 2: if (n) bytes.erase(bytes.begin() + rng.below(n)); break;
    case 3: if (n) bytes.resize(rng.below(n)); break;
    default: if (n) bytes[rng.below(n)] = static_cast<uint8_t>(kInteresting[rng.below(sizeof kInteresting - 1)]); break;
  }
}

}  // namespace

TEST(LoaderMutations, NoInputCrashesOrYieldsAnInvalidValue) {
  const auto seeds = corpus();
  ASSERT_FALSE(seeds.empty());
  Rng rng(20011);
  for (int i = 0; i < 20000; ++i) {
    std::vector<uint8_t> bytes = seeds[rng.below(static_cast<uint32_t>(seeds.size()))];
    const uint32_t edits = 1 + rng.below(4);
    for (uint32_t k = 0; k < edits; ++k) mutate(bytes, rng);
    fuzz::fuzzLoaders(bytes.data(), bytes.size());  // traps on a broken contract
  }
}

}  // namespace seedwood::core
