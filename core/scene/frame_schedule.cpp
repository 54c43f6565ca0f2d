#include "core/scene/frame_schedule.hpp"

#include <cmath>
#include <stdexcept>

namespace flapsim::scene {
namespace {
constexpr double kBeatOnScreen = 1.5;     // s of video per period
constexpr double kMothPeriod = 1 / 22.2;  // s, Smith (1996)
constexpr double kRounding = 1e-9;        // of a step: t_k = n dt exactly shows step n
}  // namespace

std::vector<FrameTime> frame_schedule(double dt, int steps, double fps, double slowdown) {
  if (!(dt > 0) || steps < 1 || !(fps > 0) || !(slowdown > 0))
    throw std::invalid_argument("frame_schedule: dt, fps and slowdown must be positive, steps at least 1");
  const double frame_dt = 1.0 / (fps * slowdown);
  std::vector<FrameTime> frames;
  for (long k = 0;; ++k) {
    const double t = static_cast<double>(k) * frame_dt;
    if (t / dt > steps - 1 + kRounding) break;  // past the last step
    frames.push_back({t, static_cast<int>(std::floor(t / dt + kRounding))});
  }
  return frames;
}

double default_slowdown(std::optional<double> period_s) {
  return kBeatOnScreen / (period_s && *period_s > 0 ? *period_s : kMothPeriod);
}

}  // namespace flapsim::scene
