// A framebuffer object of fixed size drawn into multisampled (RGBA8 colour, 24-bit depth / 8-bit stencil,
// `samples` per pixel) and resolved into a single-sampled RGBA8 one when read: the scene's triangle edges
// are anti-aliased by the coverage of the samples (llvmpipe supports 4 and 8).
#pragma once

#include "render/image.hpp"

namespace flapsim::render {

class Framebuffer {
 public:
  // Needs a current context. `samples` is clamped to the driver's GL_MAX_SAMPLES (1: no multisampling).
  // Throws GlUnavailable if the driver rejects the attachments.
  Framebuffer(int width, int height, int samples);
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }
  void bind() const;          // the multisampled buffer as the draw and read target, the viewport over it
  Image read_pixels() const;  // resolves the samples, waits for drawing to finish; row 0 at the top

 private:
  void release();

  int width_, height_, samples_;
  unsigned multisampled_ = 0, colour_ = 0, depth_stencil_ = 0;  // drawn into
  unsigned resolved_ = 0, resolved_colour_ = 0;                 // read from
};

}  // namespace flapsim::render
