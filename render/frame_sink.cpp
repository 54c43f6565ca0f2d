#include "render/frame_sink.hpp"

#include <cstdio>
#include <string>

namespace flapsim::render {

PngSequenceSink::PngSequenceSink(std::filesystem::path dir) : dir_(std::move(dir)) {
  std::filesystem::create_directories(dir_);
}

void PngSequenceSink::add(const Image& frame, double /*t*/) {
  write_png(frame, dir_ / frame_file_name(frames_));
  ++frames_;
}

std::string frame_file_name(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05d.png", index);
  return name;
}

}  // namespace flapsim::render
