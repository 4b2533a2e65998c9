#pragma once
// The heap-allocation counter of seedwood_core_tests. The binary replaces the global operator new once
// (in lod_test.cpp); suites that check "no allocation per frame" share its counter through this header.
#include <atomic>
#include <cstddef>

namespace seedwood::core::test {

/// Counting is on while true; operator new then increments gAllocations.
extern bool gCountAllocations;
/// Allocations counted so far (reset it before a measured section).
extern size_t gAllocations;
/// Bytes the heap holds for operator new right now (malloc_usable_size of every live block), always counted.
extern std::atomic<size_t> gLiveBytes;

}  // namespace seedwood::core::test
