#pragma once
/// The machine's memory bandwidth in the same process and minutes as the walks, the reference of the bench's
/// "mesh write against memcpy" ratio (docs/performance.md). BM_Memcpy (tests/bench/memcpy_bench.cpp) measures
/// the same copy in Google Benchmark's harness, apart from any walk.
namespace seedwood::bench {

/// Bytes written per second by a plain memcpy of 256 MiB: the median of 5 copies after one that faults the
/// pages in.
[[nodiscard]] double copyBandwidth();

}  // namespace seedwood::bench
