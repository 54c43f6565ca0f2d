// A FrameSink writing an MP4 file through VideoEncoder: the frames are shown at a constant rate, frame k
// from k / fps seconds, whatever simulation times they carry (the caller samples the run at fixed steps
// of simulation time, docs/rendering.md).
#pragma once

#include <filesystem>

#include "render/frame_sink.hpp"
#include "render/video_encoder.hpp"

namespace flapsim::render {

class VideoSink : public FrameSink {
 public:
  // Throws as VideoEncoder's constructor does.
  VideoSink(const std::filesystem::path& path, int width, int height, int fps, const VideoOptions& options = {});

  void add(const Image& image, double t) override;  // throws std::invalid_argument if t goes back in time
  void finish() override;

  const VideoEncoder& encoder() const { return encoder_; }

 private:
  VideoEncoder encoder_;
  double last_t_;
};

}  // namespace flapsim::render
