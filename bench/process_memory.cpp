#include "bench/process_memory.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>
#include <malloc.h>
#include <string>

namespace seedwood::bench {
namespace {

/// A line of /proc/self/status in bytes (its values are in kB), 0 if absent.
size_t statusBytes(const std::string& status, const char* key) {
  const size_t n = std::strlen(key);
  size_t at = 0;
  while (at < status.size()) {
    const size_t end = std::min(status.find('\n', at), status.size());
    if (status.compare(at, n, key) == 0 && at + n < end && status[at + n] == ':') {
      return std::stoull(status.substr(at + n + 1, end - at - n - 1)) * 1024;
    }
    at = end + 1;
  }
  return 0;
}

}  // namespace

ProcessMemory processMemory() {
  std::ifstream in("/proc/self/status");
  const std::string status((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return {statusBytes(status, "VmRSS"), statusBytes(status, "VmHWM")};
}

void resetPeakResident() {
  malloc_trim(0);
  std::ofstream out("/proc/self/clear_refs");
  out << "5";
}

}  // namespace seedwood::bench
