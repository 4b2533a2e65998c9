#pragma once
/// What a widget did to the value it edits, so the caller decides what an edit means (undo steps).

namespace seedwood::widgets {

/// `changed`: the value differs from last frame's; `committed`: a gesture ended (one undo step).
struct EditResult {
  bool changed = false;
  bool committed = false;
  EditResult& operator|=(const EditResult& o) {
    changed |= o.changed;
    committed |= o.committed;
    return *this;
  }
};

/// The result of the last ImGui item: changed = `changed`, committed = deactivated after an edit.
[[nodiscard]] EditResult lastItemResult(bool changed);

}  // namespace seedwood::widgets
