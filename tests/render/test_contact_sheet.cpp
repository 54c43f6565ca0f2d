// The contact sheet's arithmetic, without GL: the grid, the integer shrink factor, box-filter averages
// and pasting.
#include <gtest/gtest.h>

#include "render/contact_sheet.hpp"

using namespace flapsim;
using namespace flapsim::render;

TEST(ContactSheet, FiveFiguresMakeAThreeByTwoGridOfThumbnailsThatFitTheirCells) {
  const ContactSheetLayout l = contact_sheet_layout(5, 1280, 720, 44);
  EXPECT_EQ(l.columns, 3);
  EXPECT_EQ(l.rows, 2);
  EXPECT_EQ(l.factor, 4);  // 1280 / 4 = 320 fits a 426 px cell; 720 / 3 = 240 would not fit 360 - 44
  EXPECT_EQ(l.thumb_width, 320);
  EXPECT_EQ(l.thumb_height, 180);
  ASSERT_EQ(l.x.size(), 5u);
  for (int k = 0; k < 5; ++k) {
    const int cell_x = (k % 3) * (1280 / 3), cell_y = (k / 3) * 360;
    EXPECT_GE(l.x[k], cell_x);
    EXPECT_LE(l.x[k] + l.thumb_width, cell_x + 1280 / 3);
    EXPECT_GE(l.y[k], cell_y);
    EXPECT_LE(l.y[k] + l.thumb_height + 44, cell_y + 360);
  }
  const ContactSheetLayout one = contact_sheet_layout(1, 640, 360, 22);
  EXPECT_EQ(one.columns, 1);
  EXPECT_EQ(one.factor, 2);
  EXPECT_THROW(contact_sheet_layout(0, 640, 360, 22), std::invalid_argument);
}

TEST(ContactSheet, BoxDownscaleAveragesEachBlockAndDropsPartialOnes) {
  Image image(5, 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 5; ++x)
      for (int c = 0; c < 4; ++c) image.pixel(x, y)[c] = static_cast<std::uint8_t>(10 * x + 100 * y + c);
  const Image small = box_downscale(image, 2);
  ASSERT_EQ(small.width, 2);
  ASSERT_EQ(small.height, 1);
  // Block (0..1, 0..1) channel 0: (0 + 10 + 100 + 110) / 4 = 55; block (2..3): (20 + 30 + 120 + 130) / 4 = 75.
  EXPECT_EQ(small.pixel(0, 0)[0], 55);
  EXPECT_EQ(small.pixel(1, 0)[0], 75);
  EXPECT_EQ(small.pixel(1, 0)[3], 78);
}

TEST(ContactSheet, PasteCopiesIntoPlaceAndClipsAtTheEdges) {
  Image target(4, 3), source(2, 2);
  for (auto& v : source.rgba) v = 200;
  paste(target, source, 3, 2);  // only the top-left source pixel lands inside
  int painted = 0;
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x) painted += target.pixel(x, y)[0] == 200 ? 1 : 0;
  EXPECT_EQ(painted, 1);
  EXPECT_EQ(target.pixel(3, 2)[0], 200);
}

TEST(ContactSheet, SceneFramesAndNamesEveryThumbnailInPixelCoordinates) {
  const ContactSheetLayout l = contact_sheet_layout(3, 640, 360, 22);
  const scene::Scene s = contact_sheet_scene(l, {"mesh", "modes", "roots"});
  EXPECT_EQ(s.segments.size(), 12u);
  ASSERT_EQ(s.labels.size(), 3u);
  EXPECT_EQ(s.labels[1].text, "modes");
  const scene::Bounds b = scene::scene_bounds(s);
  EXPECT_GE(b.lo.x(), -0.5);
  EXPECT_LE(b.hi.x(), 640.5);
  EXPECT_GE(b.lo.y(), -0.5);
  EXPECT_LE(b.hi.y(), 360.5);
}
