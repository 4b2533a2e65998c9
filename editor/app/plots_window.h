#pragma once
/// The Plots window (View > Plots): the frame time (ms, one decimal), the branches per animation mode
/// (the paper's Fig. 3 partition, counted over every resident tree) and the two joint angles of the
/// selected branch over the last 10 s, each moment that branch changed mode marked, so the continuity of
/// the switches (docs/animation.md: instantaneous procedural→physical, smooth physical→procedural) shows.
#include <cstdint>

#include "animation/animate_tree.h"
#include "forest/forest.h"
#include "widgets/plot_history.h"

namespace seedwood::editor {

struct App;

/// What the Plots window remembers between frames.
struct PlotsState {
  bool open = false;
  double time = 0;                       ///< s of real time since the window opened (the plots' clock)
  widgets::PlotHistory frameMs;          ///< one series: the frame time, ms
  widgets::PlotHistory modes;            ///< four series: physical, blending, procedural, fixed branches
  widgets::PlotHistory joint;            ///< two series: the branch's θ − θ0 and φ − φ0, degrees
  core::TreeId tree{0};                  ///< the branch plotted: the last grabbed, else the selected tree's trunk
  core::BranchIndex branch = 0;
  int lastMode = -1;                     ///< its mode (legend index) in the last sample, −1 before any, −2 just grabbed
  uint32_t switches = 0;                 ///< mode switches of that branch marked so far
};

/// Samples this frame into the histories (frame time, mode counts, the branch's angles; a mark when the
/// branch's mode changed). `realDt`: the frame's wall step, s.
void samplePlots(App& app, double realDt);
/// Draws the window when open (sampling first).
void drawPlotsWindow(App& app);

}  // namespace seedwood::editor
