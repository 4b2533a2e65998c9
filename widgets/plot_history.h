#pragma once
/// A rolling history of a few numbers over the last seconds, with marked moments (e.g. animation mode
/// switches), and a small draw-list plot of it: the editor's Plots window (editor/app/plots_window.h).
#include <cstdint>
#include <deque>
#include <span>
#include <string_view>
#include <vector>

#include <imgui.h>

namespace seedwood::widgets {

/// Samples of `series` numbers at increasing times, the last `window` seconds of them.
struct PlotHistory {
  double window = 10;                     ///< s kept behind the latest sample
  std::deque<double> times;               ///< s, increasing
  std::vector<std::deque<float>> values;  ///< values[k][i]: series k at times[i]
  std::deque<double> marks;               ///< s, marked moments within the window
};

/// Appends one sample (one value per series; the first call fixes the series count) at time `t` and drops
/// samples and marks older than t − window. A time before the latest sample starts the history afresh.
void pushSample(PlotHistory& h, double t, std::span<const float> values);
/// Marks the moment `t` (drawn as a vertical line while it is within the window).
void pushMark(PlotHistory& h, double t);
/// Smallest and largest value of every series in the history (0, 1 if empty; a span of at least `minSpan`).
void valueRange(const PlotHistory& h, float minSpan, float& lo, float& hi);

/// How drawHistoryPlot shows the series: a label and a colour each, the number format of the legend.
struct PlotStyle {
  std::span<const char* const> labels;
  std::span<const ImU32> colors;
  const char* format = "%.1f";  ///< the latest value of each series in the legend
  float minSpan = 1.0f;         ///< the vertical axis spans at least this
};

/// Draws a legend line (each series' label and latest value), then `h` as lines over its window (the latest
/// sample at the right edge) with the marks as vertical lines, in a `size` px box (named `id` for ui_probe).
void drawHistoryPlot(std::string_view id, const PlotHistory& h, const PlotStyle& style, ImVec2 size);

}  // namespace seedwood::widgets
