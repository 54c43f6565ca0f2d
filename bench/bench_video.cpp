// MP4 encoding speed (render/video_encoder.hpp): 1280 x 720 RGBA frames through swscale and libx264, per
// preset and thread count. The frames are made before timing: a vertical gradient (a rendered background)
// with a disc moving across it, 60 frames (2 s at 30 fps) per iteration, the MP4 trailer included.
// docs/performance.md, "Rendering", has the numbers.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "render/video_encoder.hpp"

namespace {

using flapsim::render::Image;

constexpr int kWidth = 1280, kHeight = 720, kFps = 30, kFrames = 60;

std::vector<Image> moving_disc() {
  std::vector<Image> frames;
  for (int k = 0; k < kFrames; ++k) {
    Image image(kWidth, kHeight);
    const double cx = 200 + 14.0 * k, cy = 360 + 120 * std::sin(0.2 * k);
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        std::uint8_t* p = image.pixel(x, y);
        const bool disc = std::hypot(x - cx, y - cy) < 90;
        p[0] = disc ? 220 : static_cast<std::uint8_t>(30 + y / 8);
        p[1] = disc ? 80 : static_cast<std::uint8_t>(40 + y / 10);
        p[2] = disc ? 40 : static_cast<std::uint8_t>(70 + y / 6);
        p[3] = 255;
      }
    frames.push_back(std::move(image));
  }
  return frames;
}

const char* preset_name(int index) {
  static const char* presets[] = {"ultrafast", "veryfast", "medium"};
  return presets[index];
}

void BM_EncodeMp4(benchmark::State& state) {
  static const std::vector<Image> frames = moving_disc();
  const flapsim::render::VideoOptions options{.preset = preset_name(state.range(0)),
                                              .threads = static_cast<int>(state.range(1))};
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "flapsim_bench_video.mp4";
  for (auto _ : state) {
    flapsim::render::VideoEncoder encoder(file, kWidth, kHeight, kFps, options);
    for (const Image& frame : frames) encoder.add(frame);
    encoder.finish();
  }
  state.SetItemsProcessed(state.iterations() * kFrames);  // items per second = frames per second
  state.SetLabel(std::string(options.preset) + ", " + std::to_string(std::filesystem::file_size(file) / 1024) +
                 " KiB");
  std::filesystem::remove(file);
}

// Arguments: preset (0 ultrafast, 1 veryfast: the default, 2 medium: x264's default), encoder threads.
BENCHMARK(BM_EncodeMp4)
    ->ArgsProduct({{0, 1, 2}, {1, 2}})
    ->ArgNames({"preset", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
