// libFuzzer entry point (clang -fsanitize=fuzzer,address): configure with
//   CXX=clang++ cmake -S . -B build/fuzz -DSEEDWOOD_BUILD_FUZZERS=ON -DSEEDWOOD_BUILD_EDITOR=OFF
// and run build/fuzz/tests/seedwood_fuzz_loaders presets/species (the presets are a good seed corpus).
#include "fuzz/fuzz_loaders.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  seedwood::fuzz::fuzzLoaders(data, size);
  return 0;
}
