#include "render/video_sink.hpp"

#include <limits>
#include <stdexcept>
#include <string>

namespace flapsim::render {

VideoSink::VideoSink(const std::filesystem::path& path, int width, int height, int fps, const VideoOptions& options)
    : encoder_(path, width, height, fps, options), last_t_(-std::numeric_limits<double>::infinity()) {}

void VideoSink::add(const Image& image, double t) {
  if (!(t > last_t_))
    throw std::invalid_argument("VideoSink::add: frame time " + std::to_string(t) + " s does not follow " +
                                std::to_string(last_t_) + " s");
  encoder_.add(image);
  last_t_ = t;
}

void VideoSink::finish() { encoder_.finish(); }

}  // namespace flapsim::render
