// An MP4 file of H.264 video (Debian's FFmpeg libraries: libavformat, libavcodec, libswscale), written
// frame by frame from RGBA images at a constant frame rate.
//
// The file appears only when finish() succeeds: frames go into a hidden sibling, `.NAME.partial.mp4`,
// which finish() renames to NAME. Destroying the encoder without finish() (an exception, a stop request
// unwinding the stack) removes the partial file, so an interrupted run leaves a playable file or none.
//
// Stopping on Ctrl-C: the encoder installs no signal handler. A caller that renders many frames holds a
// StopRequest (core/common/stop_request.hpp) and checks it between frames; when it is set it either throws
// (the encoder's destructor removes the partial: no file) or calls finish() (a playable file with the
// frames so far). `flapsim render --video` throws.
//
// Output is deterministic: the same frames and options give the same bytes with the same FFmpeg and x264
// builds (fixed encoder thread count, AV_CODEC_FLAG_BITEXACT and AVFMT_FLAG_BITEXACT, so no library
// version or creation time is written into the container).
//
// Making an encoder silences FFmpeg's own log for the process (x264 prints statistics to stderr); every
// failure reaches the caller as an exception with FFmpeg's reason in its message.
#pragma once

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "render/image.hpp"

namespace flapsim::render {

// No H.264 encoder can be opened in this libavcodec; the message names each encoder tried.
class VideoUnavailable : public std::runtime_error {
 public:
  explicit VideoUnavailable(const std::string& message) : std::runtime_error(message) {}
};

struct VideoOptions {
  int crf = 18;                   // libx264 constant rate factor, 0 (lossless) .. 51; 18 is visually lossless
  std::string preset = "veryfast";  // libx264 speed/size trade-off, "ultrafast" .. "veryslow" (docs/performance.md)
  int threads = 1;                // encoder threads; the bytes depend on it, so it is fixed, not "every core"
};

class VideoEncoder {
 public:
  // Opens `path` (written as MP4 whatever its extension) for width x height frames at `fps` frames per
  // second. Throws InputError before any frame if width or height is not even and in 2 .. 8192 (4:2:0
  // chroma halves both; odd sizes are refused rather than cropped or padded), fps is not in 1 .. 240, an
  // option is out of range, or the partial file cannot be created beside `path`; VideoUnavailable if no
  // H.264 encoder opens (tried in order: libx264, libopenh264, any other H.264 encoder).
  VideoEncoder(std::filesystem::path path, int width, int height, int fps, const VideoOptions& options = {});
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // Encodes the next frame, shown from frames() / fps seconds. Throws std::invalid_argument if the image
  // is not width x height, std::logic_error after finish().
  void add(const Image& frame);
  // Flushes the encoder, writes the MP4 index and renames the partial file to `path` (replacing a file
  // there). Throws std::logic_error if no frame was added (the partial is removed) or if called twice.
  void finish();

  const std::string& encoder_name() const;  // "libx264", ...
  int frames() const;                        // added so far

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace flapsim::render
