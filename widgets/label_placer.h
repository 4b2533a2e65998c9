#pragma once
/// Places short text labels next to their anchors so that no two overprint: each label tries a few
/// positions around its anchor and is dropped when all of them overlap a label already placed.
#include <vector>

#include <imgui.h>

namespace seedwood::widgets {

/// The labels of one draw (clear it, or make a new one, every frame).
class LabelPlacer {
 public:
  /// Draws `text` near `anchor` (px) in `color` at the first free spot; returns false if none was free.
  bool place(ImDrawList& dl, ImVec2 anchor, ImU32 color, const char* text);
  /// Reserves a screen rectangle (a toolbar, a legend) that labels must avoid.
  void reserve(ImVec2 min, ImVec2 max) { placed_.push_back({min, max}); }
  [[nodiscard]] size_t placedCount() const { return placed_.size(); }

  /// A screen rectangle taken by a label or reserved.
  struct Box {
    ImVec2 min, max;
  };
  /// Everything placed or reserved so far, in order.
  [[nodiscard]] const std::vector<Box>& boxes() const { return placed_; }

 private:
  std::vector<Box> placed_;
};

}  // namespace seedwood::widgets
