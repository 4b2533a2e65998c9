#pragma once
// The heap-allocation counter of seedwood_core_tests. The binary replaces the global operator new once
// (in lod_test.cpp); suites that check "no allocation per frame" share its counter through this header.
#include <cstddef>

namespace seedwood::core::test {

/// Counting is on while true; operator new then increments gAllocations.
extern bool gCountAllocations;
/// Allocations counted so far (reset it before a measured section).
extern size_t gAllocations;

}  // namespace seedwood::core::test
