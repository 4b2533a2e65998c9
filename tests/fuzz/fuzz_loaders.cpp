// libFuzzer entry point. Configure with clang, core instrumented for coverage:
//   CC=clang CXX=clang++ cmake -S . -B build/fuzz -DSEEDWOOD_BUILD_FUZZERS=ON -DSEEDWOOD_BUILD_EDITOR=OFF \
//     -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined"
//   cmake --build build/fuzz --target seedwood_fuzz_loaders
//   build/fuzz/tests/seedwood_fuzz_loaders -max_len=4096 CORPUS_DIR   (seed CORPUS_DIR with presets/species/*.json)
#include "fuzz/fuzz_loaders.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  seedwood::fuzz::fuzzLoaders(data, size);
  return 0;
}
