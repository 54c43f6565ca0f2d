// An image encoded in memory (stb_image_write), for streaming frames to a browser.
#pragma once

#include <cstdint>
#include <vector>

#include "render/image.hpp"

namespace flapsim::render {

std::vector<std::uint8_t> encode_png(const Image& image);
// Baseline JPEG at `quality` (1-100), alpha dropped: a tenth of the PNG's encoding time for a 1280 x 720 frame.
std::vector<std::uint8_t> encode_jpeg(const Image& image, int quality);

}  // namespace flapsim::render
