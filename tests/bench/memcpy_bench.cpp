// Memory bandwidth reference for the meshing benchmarks' bytes/s: a plain large memcpy.
#include <benchmark/benchmark.h>

#include <cstring>
#include <vector>

namespace {

// Copies range(0) MiB; bytes/s counts the bytes written, as SetBytesProcessed does for meshing.
void BM_Memcpy(benchmark::State& state) {
  const size_t bytes = static_cast<size_t>(state.range(0)) << 20;
  std::vector<char> src(bytes, 1), dst(bytes, 0);
  for (auto _ : state) {
    std::memcpy(dst.data(), src.data(), bytes);
    benchmark::DoNotOptimize(dst.data());
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(state.iterations() * static_cast<int64_t>(bytes));
}
BENCHMARK(BM_Memcpy)->Arg(1)->Arg(64);

}  // namespace
