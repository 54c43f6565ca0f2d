// Where the session's saved frames go: a PNG sequence (frame-00000.png, ...) written into a staging
// directory and moved into place only by finish(), so an interrupted save leaves nothing behind.
#pragma once

#include <filesystem>
#include <memory>

#include "core/io/staged_output.hpp"
#include "render/image.hpp"

namespace flapsim::render {

class FrameSink {
 public:
  virtual ~FrameSink() = default;  // without finish(): whatever was written is removed
  virtual void add(const Image& image) = 0;
  virtual void finish() = 0;
  virtual int frames() const = 0;
};

class PngSequenceSink final : public FrameSink {
 public:
  // Throws InputError naming `dir` if it cannot be made.
  explicit PngSequenceSink(const std::filesystem::path& dir);
  void add(const Image& image) override;
  void finish() override { out_.commit(); }
  int frames() const override { return frames_; }

 private:
  StagedOutput out_;
  int frames_ = 0;
};

}  // namespace flapsim::render
