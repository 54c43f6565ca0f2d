// Which step each frame of an animation shows. Frames are sampled by simulation time, not per step:
// frame k shows t_k = k / (fps * slowdown), drawn from the last step at or before t_k (step n solves at
// t = n dt), for every t_k up to the last step's time. A slowdown of 1 is real time.
#pragma once

#include <optional>
#include <vector>

namespace flapsim::scene {

struct FrameTime {
  double t = 0;  // s, the frame's simulation time t_k
  int step = 0;  // the step drawn: floor(t_k / dt), up to a rounding tolerance
};

// Throws std::invalid_argument unless dt, fps and slowdown are positive and steps >= 1.
std::vector<FrameTime> frame_schedule(double dt, int steps, double fps, double slowdown);

// The default slowdown: one period (a wing beat) lasts 1.5 s of video; without a period, the moth's
// (1.5 s for its 45 ms beat at 22.2 Hz, Smith 1996).
double default_slowdown(std::optional<double> period_s);

}  // namespace flapsim::scene
