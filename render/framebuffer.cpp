#include "render/framebuffer.hpp"

#include <algorithm>
#include <string>

#include "render/gl_api.hpp"
#include "render/gl_context.hpp"

namespace flapsim::render {

using namespace flapsim::gl;

namespace {

void check_complete(const char* which, int width, int height) {
  if (const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER); status != GL_FRAMEBUFFER_COMPLETE)
    throw GlUnavailable(std::string(which) + " framebuffer " + std::to_string(width) + " x " + std::to_string(height) +
                        " is incomplete (status " + std::to_string(status) + ")");
}

}  // namespace

Framebuffer::Framebuffer(int width, int height, int samples) : width_(width), height_(height) {
  GLint max_samples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples_ = std::clamp(samples, 1, std::max(1, static_cast<int>(max_samples)));
  glGenFramebuffers(1, &multisampled_);
  glGenRenderbuffers(1, &colour_);
  glGenRenderbuffers(1, &depth_stencil_);
  glGenFramebuffers(1, &resolved_);
  glGenRenderbuffers(1, &resolved_colour_);
  const GLsizei storage_samples = samples_ > 1 ? samples_ : 0;  // 0: a plain single-sampled buffer
  try {
    glBindRenderbuffer(GL_RENDERBUFFER, colour_);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, storage_samples, GL_RGBA8, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_stencil_);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, storage_samples, GL_DEPTH24_STENCIL8, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, multisampled_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_stencil_);
    check_complete("multisampled", width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, resolved_colour_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, resolved_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolved_colour_);
    check_complete("resolve", width, height);
  } catch (const GlUnavailable&) {
    release();
    throw;
  }
}

Framebuffer::~Framebuffer() { release(); }

void Framebuffer::release() {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteFramebuffers(1, &multisampled_);
  glDeleteFramebuffers(1, &resolved_);
  glDeleteRenderbuffers(1, &colour_);
  glDeleteRenderbuffers(1, &depth_stencil_);
  glDeleteRenderbuffers(1, &resolved_colour_);
}

void Framebuffer::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, multisampled_);
  glViewport(0, 0, width_, height_);
}

Image Framebuffer::read_pixels() const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, multisampled_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolved_);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  Image image(width_, height_);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolved_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  // GL's rows run bottom-up; images top-down.
  const std::size_t row = static_cast<std::size_t>(width_) * 4;
  for (int y = 0; y < height_ / 2; ++y)
    std::swap_ranges(image.pixel(0, y), image.pixel(0, y) + row, image.pixel(0, height_ - 1 - y));
  return image;
}

}  // namespace flapsim::render
