// Colour maps: end points, the diverging map's white centre, clamping and the colour bar's stops.
#include <gtest/gtest.h>

#include <cmath>

#include "core/scene/colour_map.hpp"

using namespace flapsim::scene;

namespace {

constexpr Colour rgb(int r, int g, int b) { return {r / 255.0f, g / 255.0f, b / 255.0f, 1.0f}; }

void expect_colour(const Colour& c, const Colour& expected) {
  EXPECT_NEAR(c.r, expected.r, 1e-6);
  EXPECT_NEAR(c.g, expected.g, 1e-6);
  EXPECT_NEAR(c.b, expected.b, 1e-6);
  EXPECT_FLOAT_EQ(c.a, 1.0f);
}

}  // namespace

// ColorBrewer RdBu (5 classes): #2166ac ... #f7f7f7 ... #b2182b.
TEST(ColourMap, DivergingIsBlueWhiteRedSymmetricAboutZero) {
  const ColourMap m = ColourMap::diverging(2.0);
  EXPECT_DOUBLE_EQ(m.range().lo, -2.0);
  EXPECT_DOUBLE_EQ(m.range().hi, 2.0);
  expect_colour(m(-2.0), rgb(33, 102, 172));
  expect_colour(m(0.0), rgb(247, 247, 247));
  expect_colour(m(2.0), rgb(178, 24, 43));
  // halfway between the stops at 0 and 1 (the 4th and 5th of 5)
  const Colour c = m(1.5);
  EXPECT_NEAR(c.r, 0.5f * (239 + 178) / 255.0f, 1e-6);
  EXPECT_NEAR(c.g, 0.5f * (138 + 24) / 255.0f, 1e-6);
}

TEST(ColourMap, ValuesOutsideTheRangeAreClamped) {
  const ColourMap m = ColourMap::diverging(1.0);
  expect_colour(m(-50.0), m(-1.0));
  expect_colour(m(1e9), m(1.0));
  const ColourMap s = ColourMap::sequential(2.0, 4.0);
  expect_colour(s(-1.0), rgb(68, 1, 84));  // viridis at 0
  expect_colour(s(7.0), rgb(253, 231, 37));  // viridis at 1
  expect_colour(s(3.0), rgb(33, 145, 140));  // viridis at 1/2
}

TEST(ColourMap, RangeChoosesTheMap) {
  const ColourMap mixed = ColourMap::for_range({-1.0, 3.0});
  EXPECT_DOUBLE_EQ(mixed.range().lo, -3.0);
  EXPECT_DOUBLE_EQ(mixed.range().hi, 3.0);
  const ColourMap positive = ColourMap::for_range({0.5, 3.0});
  EXPECT_DOUBLE_EQ(positive.range().lo, 0.5);
  expect_colour(positive(0.5), rgb(68, 1, 84));
  EXPECT_DOUBLE_EQ(ColourMap::diverging(0.0).range().hi, 1.0);  // an all-zero field still maps
  EXPECT_THROW(ColourMap::sequential(1.0, 1.0), std::invalid_argument);
}

TEST(ColourMap, BarCarriesTheRangeAndStops) {
  const ColourBar bar = ColourMap::diverging(0.25).bar("circulation (m^2/s)");
  EXPECT_EQ(bar.title, "circulation (m^2/s)");
  EXPECT_DOUBLE_EQ(bar.min, -0.25);
  EXPECT_DOUBLE_EQ(bar.max, 0.25);
  ASSERT_EQ(bar.stops.size(), 5u);
  expect_colour(bar.stops[2], rgb(247, 247, 247));
}
