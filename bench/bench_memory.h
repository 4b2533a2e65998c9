#pragma once
/// `seedwood bench --memory`: tree count against memory and frame cost (docs/performance.md, "Memory").
#include <string>

#include <seedwood/forest/forest_desc.h>

#include "bench/bench_settings.h"

namespace seedwood::bench {

/// The with-LOD walk on `base` tiled 1, 2 × 2, 4 × 4 and 8 × 8 times (256 to 16,384 trees for forest256; not
/// 8 × 8 unbounded: every skeleton kept, ~25 GB), each after a walk on `base` run just before it as the
/// denominator of its frame-cost ratio. The report: reportHeader, `scaling` (one row per tree count: `trees`,
/// `withLod` = walkReport + `budget`, `reference256FrameMs`, `lodFrameCostRatioTo256`) and `plot`.
[[nodiscard]] Json benchMemory(const core::ForestDesc& base, const BenchSettings& settings);

/// The report as text, one line per tree count.
[[nodiscard]] std::string memoryText(const Json& report);

}  // namespace seedwood::bench
