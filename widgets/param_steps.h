#pragma once
/// The parameter gallery's model: which numbers of a species can be stepped, and the values one of them
/// takes when stepped across its soft range (FieldInfo::uiMin..uiMax, log or whole steps as the table says).
#include <optional>
#include <string>
#include <vector>

#include "species/param_table.h"

namespace seedwood::widgets {

/// One steppable number: its JSON pointer ("/trunk/length", "/levels/1/angle"), label and table entry.
struct SteppableParam {
  std::string pointer;
  std::string label;  ///< "Trunk length", "Level 2: Angle"
  core::FieldInfo info;
};

/// Every float field of `s` (levels in use included), in table order. Colours, flags and the name are not
/// stepped. Pure.
[[nodiscard]] std::vector<SteppableParam> steppableParams(const core::SpeciesParams& s);
/// The value of the float field at `pointer`, or nullopt if there is none. Pure.
[[nodiscard]] std::optional<float> paramValue(const core::SpeciesParams& s, std::string_view pointer);
/// Sets the float field at `pointer`; false if there is none or it already had `v`.
bool setParamValue(core::SpeciesParams& s, std::string_view pointer, float v);
/// Step `i` of `n` (n ≥ 2) across the soft range: uiMin at 0, uiMax at n - 1, geometric on a log field,
/// rounded on an integer one. Pure.
[[nodiscard]] float stepValue(const core::FieldInfo& info, int i, int n);

}  // namespace seedwood::widgets
