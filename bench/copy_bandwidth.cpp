#include "bench/copy_bandwidth.h"

#include <chrono>
#include <cstring>
#include <vector>

#include "bench/median.h"

namespace seedwood::bench {

double copyBandwidth() {
  using Clock = std::chrono::steady_clock;
  const size_t bytes = size_t{256} << 20;
  std::vector<unsigned char> a(bytes, 1), b(bytes, 0);
  std::vector<double> rates;
  for (int i = 0; i < 6; ++i) {
    const auto t0 = Clock::now();
    std::memcpy(b.data(), a.data(), bytes);
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    if (i > 0) rates.push_back(static_cast<double>(bytes) / s);  // the first pass faults pages in
    a[static_cast<size_t>(i)] = b[bytes - 1 - static_cast<size_t>(i)];
  }
  return median(rates);
}

}  // namespace seedwood::bench
