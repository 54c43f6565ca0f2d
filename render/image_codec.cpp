#include "render/image_codec.hpp"

#include <stb_image_write.h>

#include <stdexcept>

namespace flapsim::render {
namespace {

void append(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(context);
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

}  // namespace

std::vector<std::uint8_t> encode_png(const Image& image) {
  std::vector<std::uint8_t> out;
  if (!stbi_write_png_to_func(append, &out, image.width, image.height, 4, image.rgba.data(), image.width * 4))
    throw std::runtime_error("PNG encoding failed");
  return out;
}

std::vector<std::uint8_t> encode_jpeg(const Image& image, int quality) {
  std::vector<std::uint8_t> out;
  if (!stbi_write_jpg_to_func(append, &out, image.width, image.height, 4, image.rgba.data(), quality))
    throw std::runtime_error("JPEG encoding failed");
  return out;
}

}  // namespace flapsim::render
