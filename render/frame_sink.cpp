#include "render/frame_sink.hpp"

#include <cstdio>

namespace flapsim::render {

PngSequenceSink::PngSequenceSink(const std::filesystem::path& dir) : out_(dir) {}

void PngSequenceSink::add(const Image& image) {
  char name[32];
  std::snprintf(name, sizeof name, "frame-%05d.png", frames_);
  write_png(image, out_.file(name));
  ++frames_;
}

}  // namespace flapsim::render
