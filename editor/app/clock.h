#pragma once
/// Simulation time of the editor: play, pause, speed, loop. Not part of the document.

namespace seedwood::editor {

/// The time the forest is animated at.
struct Clock {
  double time = 0;       ///< s, simulation time shown
  float speed = 1;       ///< simulated seconds per real second, ≥ 0
  bool playing = true;
  bool loop = true;      ///< wrap to 0 at `duration`
  float duration = 20;   ///< s, end of the timeline (the scrub range)
};

/// Advances `c` by `realDt` (s) when playing; returns the simulated step to animate with (≥ 0).
double advanceClock(Clock& c, double realDt);

}  // namespace seedwood::editor
