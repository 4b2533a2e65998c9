// libFuzzer entry point for seed packs (core/io/seed_pack.h). Configure with clang:
//   CC=clang CXX=clang++ cmake -S . -B build/fuzz -DSEEDWOOD_BUILD_FUZZERS=ON -DSEEDWOOD_BUILD_EDITOR=OFF \
//     -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined"
//   cmake --build build/fuzz --target seedwood_fuzz_pack
//   build/fuzz/tests/seedwood_fuzz_pack -max_len=65536 -max_total_time=60 tests/fuzz/corpus/pack
// The corpus holds the preset packs and their payloads (tests/core/pack_test.cpp checks they are current).
#include "fuzz/fuzz_pack.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  seedwood::fuzz::fuzzPack(data, size);
  return 0;
}
