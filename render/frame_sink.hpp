// Where the frames of an animation go, one image at a time in time order with its simulation time: a PNG
// sequence here, an MP4 file in video_sink.hpp (`flapsim render --video`).
#pragma once

#include <filesystem>
#include <string>

#include "render/image.hpp"

namespace flapsim::render {

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual void add(const Image& frame, double t) = 0;  // t: simulation time, s
  // Completes the output (an unfinished sink leaves none behind).
  virtual void finish() {}
};

// DIR/frame_00000.png, frame_00001.png, ... in the order added; the directory is created if missing.
class PngSequenceSink final : public FrameSink {
 public:
  explicit PngSequenceSink(std::filesystem::path dir);
  void add(const Image& frame, double t) override;  // throws InputError if the file cannot be written
  int frames() const { return frames_; }

 private:
  std::filesystem::path dir_;
  int frames_ = 0;
};

// "frame_00042.png" for index 42.
std::string frame_file_name(int index);

}  // namespace flapsim::render
