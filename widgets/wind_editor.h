#pragma once
/// Inspector fields of one wind primitive: kind, disk, force, pulsation, default-mode terms, the
/// trajectory settings and its key table.
#include "wind/wind_primitive.h"
#include "widgets/edit_result.h"

namespace seedwood::widgets {

/// What drawWindEditor did: value edits (applied in place) and key list changes it asks for (applied by the
/// caller after drawing, so the key list is never resized while it is drawn).
struct WindEditResult {
  EditResult edit;
  bool addKey = false;  ///< append a key after the last one
  int removeKey = -1;   ///< index of a key to delete, or -1
};

/// Edits `wind` in place. `time` (s) is shown as the disk's current position.
WindEditResult drawWindEditor(core::WindPrimitive& wind, double time);

/// Edits the map-wide wind in place.
EditResult drawGlobalWindEditor(core::GlobalWind& wind);

/// Appends a key to `path` one 5 s step after the last one, at `center` (used by the caller for addKey).
void appendTrajectoryKey(core::Trajectory& path, glm::vec2 center);

}  // namespace seedwood::widgets
