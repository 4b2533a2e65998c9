#include "app/clock.h"

#include <algorithm>
#include <cmath>

namespace seedwood::editor {

double advanceClock(Clock& c, double realDt) {
  if (!c.playing) return 0.0;
  const double dt = std::clamp(realDt, 0.0, 0.1) * static_cast<double>(std::max(c.speed, 0.0f));
  c.time += dt;
  if (c.loop && c.duration > 0.0f && c.time > c.duration) c.time = std::fmod(c.time, static_cast<double>(c.duration));
  return dt;
}

}  // namespace seedwood::editor
