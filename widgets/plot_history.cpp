#include "widgets/plot_history.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include "widgets/ui_probe.h"

namespace seedwood::widgets {

void pushSample(PlotHistory& h, double t, std::span<const float> values) {
  if (!h.times.empty() && t < h.times.back()) {
    h.times.clear();
    h.values.clear();
    h.marks.clear();
  }
  if (h.values.size() != values.size()) {
    h.times.clear();
    h.values.assign(values.size(), {});
  }
  h.times.push_back(t);
  for (size_t k = 0; k < values.size(); ++k) h.values[k].push_back(values[k]);
  while (!h.times.empty() && h.times.front() < t - h.window) {
    h.times.pop_front();
    for (auto& v : h.values) v.pop_front();
  }
  while (!h.marks.empty() && h.marks.front() < t - h.window) h.marks.pop_front();
}

void pushMark(PlotHistory& h, double t) { h.marks.push_back(t); }

void valueRange(const PlotHistory& h, float minSpan, float& lo, float& hi) {
  lo = 0;
  hi = 1;
  bool any = false;
  for (const auto& series : h.values) {
    for (const float v : series) {
      lo = any ? std::min(lo, v) : v;
      hi = any ? std::max(hi, v) : v;
      any = true;
    }
  }
  if (!any) lo = 0, hi = 1;
  if (hi - lo < minSpan) {
    const float mid = 0.5f * (lo + hi);
    lo = mid - 0.5f * minSpan;
    hi = mid + 0.5f * minSpan;
  }
}

void drawHistoryPlot(std::string_view id, const PlotHistory& h, const PlotStyle& style, ImVec2 size) {
  // The legend on its own line above the plot (each series' latest value), so it never covers the bounds.
  for (size_t k = 0; k < h.values.size(); ++k) {
    const char* label = k < style.labels.size() ? style.labels[k] : "";
    char value[32];
    std::snprintf(value, sizeof value, style.format, static_cast<double>(h.values[k].empty() ? 0.0f : h.values[k].back()));
    const ImU32 color = k < style.colors.size() ? style.colors[k] : IM_COL32(220, 220, 220, 255);
    if (k > 0) ImGui::SameLine(0.0f, 0.6f * ImGui::GetFontSize());
    ImGui::PushStyleColor(ImGuiCol_Text, color);
    ImGui::Text("%s %s", label, value);
    ImGui::PopStyleColor();
  }
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton(std::string(id).c_str(), size);
  probeLastItem(id);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 p1(p0.x + size.x, p0.y + size.y);
  dl->AddRectFilled(p0, p1, IM_COL32(22, 24, 28, 255));
  dl->AddRect(p0, p1, IM_COL32(70, 74, 82, 255));
  float lo = 0, hi = 1;
  valueRange(h, style.minSpan, lo, hi);
  const double now = h.times.empty() ? 0.0 : h.times.back();
  const auto x = [&](double t) { return p0.x + static_cast<float>((t - (now - h.window)) / h.window) * size.x; };
  const auto y = [&](float v) { return p1.y - 4.0f - (v - lo) / (hi - lo) * (size.y - 8.0f); };
  dl->PushClipRect(p0, p1, true);
  if (lo < 0.0f && hi > 0.0f) dl->AddLine(ImVec2(p0.x, y(0.0f)), ImVec2(p1.x, y(0.0f)), IM_COL32(60, 64, 70, 255));
  for (const double m : h.marks) {
    dl->AddLine(ImVec2(x(m), p0.y), ImVec2(x(m), p1.y), IM_COL32(235, 220, 120, 200), 1.5f);
  }
  std::vector<ImVec2> points;
  for (size_t k = 0; k < h.values.size(); ++k) {
    points.clear();
    for (size_t i = 0; i < h.times.size(); ++i) points.emplace_back(x(h.times[i]), y(h.values[k][i]));
    const ImU32 color = k < style.colors.size() ? style.colors[k] : IM_COL32(220, 220, 220, 255);
    if (points.size() > 1) dl->AddPolyline(points.data(), static_cast<int>(points.size()), color, ImDrawFlags_None, 1.5f);
  }
  // The axis bounds at the left.
  char text[64];
  std::snprintf(text, sizeof text, style.format, static_cast<double>(hi));
  dl->AddText(ImVec2(p0.x + 3.0f, p0.y + 1.0f), IM_COL32(150, 155, 165, 255), text);
  std::snprintf(text, sizeof text, style.format, static_cast<double>(lo));
  dl->AddText(ImVec2(p0.x + 3.0f, p1.y - ImGui::GetFontSize() - 1.0f), IM_COL32(150, 155, 165, 255), text);
  dl->PopClipRect();
}

}  // namespace seedwood::widgets
