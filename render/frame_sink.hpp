// Where rendered frames go, one at a time in time order: a PNG sequence, an MP4 file (video_sink.hpp).
#pragma once

#include "render/image.hpp"

namespace flapsim::render {

struct FrameSink {
  virtual ~FrameSink() = default;
  // `image` shows the simulation at time t, s.
  virtual void add(const render::Image& image, double t) = 0;
  // Completes the output (an unfinished sink leaves none behind).
  virtual void finish() {}
};

}  // namespace flapsim::render
