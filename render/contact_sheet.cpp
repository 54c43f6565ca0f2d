#include "render/contact_sheet.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace flapsim::render {

ContactSheetLayout contact_sheet_layout(int count, int width, int height, int name_height) {
  if (count < 1 || width < 1 || height < 1) throw std::invalid_argument("contact sheet: nothing to lay out");
  ContactSheetLayout l;
  l.width = width;
  l.height = height;
  l.columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(count))));
  l.rows = (count + l.columns - 1) / l.columns;
  const int cell_width = width / l.columns, cell_height = height / l.rows;
  const int room = std::max(1, cell_height - name_height);
  const int margin = 4;  // pixels between neighbouring thumbnails
  l.factor = std::max({1, (width + cell_width - margin - 1) / std::max(1, cell_width - margin),
                       (height + room - margin - 1) / std::max(1, room - margin)});
  l.thumb_width = width / l.factor;
  l.thumb_height = height / l.factor;
  for (int k = 0; k < count; ++k) {
    const int column = k % l.columns, row = k / l.columns;
    l.x.push_back(column * cell_width + (cell_width - l.thumb_width) / 2);
    l.y.push_back(row * cell_height + (room - l.thumb_height) / 2);
  }
  return l;
}

Image box_downscale(const Image& image, int factor) {
  Image out(image.width / factor, image.height / factor);
  const int n = factor * factor;
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      for (int c = 0; c < 4; ++c) {
        int sum = 0;
        for (int dy = 0; dy < factor; ++dy)
          for (int dx = 0; dx < factor; ++dx) sum += image.pixel(x * factor + dx, y * factor + dy)[c];
        out.pixel(x, y)[c] = static_cast<std::uint8_t>((sum + n / 2) / n);
      }
  return out;
}

void paste(Image& target, const Image& source, int x, int y) {
  for (int row = std::max(0, -y); row < source.height && y + row < target.height; ++row)
    for (int column = std::max(0, -x); column < source.width && x + column < target.width; ++column)
      std::copy_n(source.pixel(column, row), 4, target.pixel(x + column, y + row));
}

scene::Scene contact_sheet_scene(const ContactSheetLayout& l, const std::vector<std::string>& names) {
  constexpr scene::Colour frame{0.6f, 0.6f, 0.6f, 1.0f}, text{0.15f, 0.15f, 0.15f, 1.0f};
  scene::Scene s;
  auto at = [](double x, double y) { return Vec3(x, y, 0.0); };
  for (std::size_t k = 0; k < names.size() && k < l.x.size(); ++k) {
    // Pixel centres: the frame runs half a pixel outside the thumbnail's first and last rows and columns.
    const double x0 = l.x[k] - 0.5, y0 = l.y[k] - 0.5, x1 = l.x[k] + l.thumb_width + 0.5,
                 y1 = l.y[k] + l.thumb_height + 0.5;
    const Vec3 corners[4] = {at(x0, y0), at(x1, y0), at(x1, y1), at(x0, y1)};
    for (int c = 0; c < 4; ++c) s.segments.push_back({corners[c], corners[(c + 1) % 4], frame, 1.0f});
    s.labels.push_back({at(0.5 * (x0 + x1), y1), names[k], text, {0, 17}});
  }
  // Image pixels as world units: x right, y down (the camera looks along +z with -y up).
  s.camera.projection = scene::Projection::Orthographic;
  s.camera.target = at(0.5 * l.width, 0.5 * l.height);
  s.camera.eye = s.camera.target - Vec3(0, 0, 1);
  s.camera.up = Vec3(0, -1, 0);
  s.camera.visible_extent = Vec2(l.width, l.height);
  return s;
}

}  // namespace flapsim::render
