#include "widgets/param_steps.h"

#include <cmath>
#include <string>
#include <type_traits>

#include "widgets/field_pointer.h"

namespace seedwood::widgets {
namespace {

/// Calls f(float&, info, pointer, level) for every float field of `s` (levels in use).
template <class S, class F>
void forEachFloat(S& s, F f) {
  core::visitSpeciesFields(s, [&](auto& field, const core::FieldInfo& info) {
    if constexpr (std::is_same_v<std::remove_cvref_t<decltype(field)>, float>) f(field, info, fieldPointer(info), -1);
  });
  for (int l = 0; l < s.levels && l < core::kMaxLevels; ++l) {
    core::visitLevelFields(s.level[static_cast<size_t>(l)], [&](auto& field, const core::FieldInfo& info) {
      if constexpr (std::is_same_v<std::remove_cvref_t<decltype(field)>, float>) f(field, info, fieldPointer(info, l), l);
    });
  }
}

}  // namespace

std::vector<SteppableParam> steppableParams(const core::SpeciesParams& s) {
  std::vector<SteppableParam> out;
  forEachFloat(s, [&](const float&, const core::FieldInfo& info, const std::string& pointer, int level) {
    if (info.group == core::kPhysicsGroup) return;  // the response changes no picture
    std::string label = level < 0 ? std::string(info.label) : "Level " + std::to_string(level + 1) + ": " + std::string(info.label);
    out.push_back({pointer, std::move(label), info});
  });
  return out;
}

std::optional<float> paramValue(const core::SpeciesParams& s, std::string_view pointer) {
  std::optional<float> v;
  forEachFloat(s, [&](const float& field, const core::FieldInfo&, const std::string& p, int) {
    if (p == pointer) v = field;
  });
  return v;
}

bool setParamValue(core::SpeciesParams& s, std::string_view pointer, float v) {
  bool changed = false;
  forEachFloat(s, [&](float& field, const core::FieldInfo&, const std::string& p, int) {
    if (p != pointer || field == v) return;
    field = v;
    changed = true;
  });
  return changed;
}

float stepValue(const core::FieldInfo& info, int i, int n) {
  const double t = n > 1 ? static_cast<double>(i) / static_cast<double>(n - 1) : 0.0;
  double v = info.uiMin + t * (info.uiMax - info.uiMin);
  if (info.scale == core::FieldScale::Log && info.uiMin > 0) v = info.uiMin * std::pow(info.uiMax / info.uiMin, t);
  if (info.scale == core::FieldScale::Integer) v = std::round(v);
  // Three significant decimals: the values read well in the gallery and take few bytes in the seed.
  if (info.scale != core::FieldScale::Integer && v != 0.0) {
    const double scale = std::pow(10.0, 2 - std::floor(std::log10(std::abs(v))));
    v = std::round(v * scale) / scale;
  }
  return static_cast<float>(std::fmin(std::fmax(v, info.min), info.max));
}

}  // namespace seedwood::widgets
