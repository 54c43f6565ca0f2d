// Links flapsim::render (and what it brings: stb, ImGui, FFmpeg) and encodes a 2 x 2 image as PNG.
#include <cstdio>

#include "render/image_codec.hpp"

int main() {
  flapsim::render::Image image(2, 2);
  image.pixel(1, 1)[0] = 255;
  const std::vector<std::uint8_t> png = flapsim::render::encode_png(image);
  const bool signature = png.size() > 8 && png[1] == 'P' && png[2] == 'N' && png[3] == 'G';
  std::printf("png %zu bytes%s\n", png.size(), signature ? ", PNG signature" : "");
  return signature ? 0 : 1;
}
