#pragma once
/// The statistic every benchmark figure is: the median over a walk's frames (or over repeated runs).
#include <vector>

namespace seedwood::bench {

/// The median of `v` (the mean of the two middle values for an even count; 0 for none).
[[nodiscard]] double median(std::vector<double> v);

}  // namespace seedwood::bench
