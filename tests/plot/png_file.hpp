// Reading a PNG back for the plot tests, with Cairo's own decoder (libpng): the plot tests need no
// other image library, so they build without the renderer too.
#pragma once

#include <cairo.h>

#include <cstring>
#include <filesystem>
#include <optional>

#include "render/image.hpp"

namespace flapsim::test_support {

// The opaque image in `path`, or nothing if it does not decode as PNG.
inline std::optional<render::Image> read_opaque_png(const std::filesystem::path& path) {
  cairo_surface_t* surface = cairo_image_surface_create_from_png(path.c_str());
  if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(surface);
    return std::nullopt;
  }
  cairo_surface_flush(surface);
  const int width = cairo_image_surface_get_width(surface), height = cairo_image_surface_get_height(surface);
  const unsigned char* data = cairo_image_surface_get_data(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  render::Image image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      std::uint32_t argb;  // opaque, so premultiplied or not is the same
      std::memcpy(&argb, data + static_cast<std::size_t>(y) * stride + 4 * x, 4);
      std::uint8_t* p = image.pixel(x, y);
      p[0] = (argb >> 16) & 0xff;
      p[1] = (argb >> 8) & 0xff;
      p[2] = argb & 0xff;
      p[3] = argb >> 24;
    }
  cairo_surface_destroy(surface);
  return image;
}

}  // namespace flapsim::test_support
