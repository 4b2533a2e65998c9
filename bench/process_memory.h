#pragma once
/// The process's resident size as the OS sees it (Linux /proc/self/status), for the walks' RSS figures.
#include <cstddef>

namespace seedwood::bench {

/// Resident bytes of this process: now (VmRSS) and the peak since the last resetPeakResident (VmHWM). 0 where
/// /proc is unreadable.
struct ProcessMemory {
  size_t resident = 0;
  size_t peak = 0;
};

[[nodiscard]] ProcessMemory processMemory();

/// Gives freed heap blocks back to the OS (malloc_trim), then resets the peak to the current resident size
/// ("5" to /proc/self/clear_refs), so that the next walk's peak is its own.
void resetPeakResident();

}  // namespace seedwood::bench
