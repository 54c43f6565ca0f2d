// Text contrast by WCAG 2.1's measure (core/scene/colour_contrast.hpp): the ratio's known values and the
// readable colour the overlay draws a label in.
#include <gtest/gtest.h>

#include "core/scene/colour_contrast.hpp"

using namespace flapsim::scene;

namespace {

constexpr Colour rgb(int r, int g, int b) { return {r / 255.0f, g / 255.0f, b / 255.0f, 1.0f}; }
constexpr Colour kWhite{1, 1, 1, 1}, kBlack{0, 0, 0, 1};
constexpr Colour kDark = {0.08f, 0.09f, 0.11f, 1};  // the particle wake test's dark background

}  // namespace

// WCAG 2.1, definition of contrast ratio: 21:1 for black on white, 1:1 for a colour on itself. #767676 is
// the lightest grey that passes 4.5:1 on white (4.54:1) and #777777 the first that fails (4.48:1), as
// WebAIM's contrast checker gives them.
TEST(ColourContrast, RatiosOfKnownPairs) {
  EXPECT_NEAR(contrast_ratio(kBlack, kWhite), 21.0, 1e-9);
  EXPECT_NEAR(contrast_ratio(kWhite, kBlack), 21.0, 1e-9);
  EXPECT_NEAR(contrast_ratio(rgb(40, 90, 160), rgb(40, 90, 160)), 1.0, 1e-12);
  EXPECT_NEAR(contrast_ratio(rgb(118, 118, 118), kWhite), 4.54, 0.005);
  EXPECT_NEAR(contrast_ratio(rgb(119, 119, 119), kWhite), 4.48, 0.005);
  EXPECT_NEAR(relative_luminance(rgb(255, 0, 0)), 0.2126, 1e-6);  // the coefficients of R, G, B
  EXPECT_NEAR(relative_luminance(rgb(0, 255, 0)), 0.7152, 1e-6);
}

TEST(ColourContrast, AReadableColourIsLeftAlone) {
  const Colour blue{0.0f, 0.45f, 0.70f, 1.0f};  // the freestream label's, 5.5:1 on white
  EXPECT_EQ(readable_on(blue, kWhite), blue);
  EXPECT_EQ(readable_on(kWhite, kDark), kWhite);
}

// On the dark background a dark grey turns light and the blue lighter, each just past 4.5:1 (the least
// mix to 1/256 that reaches it), with its alpha; on white a light yellow darkens.
TEST(ColourContrast, AnUnreadableColourMovesAwayFromTheBackground) {
  const Colour grey{0.15f, 0.15f, 0.15f, 0.8f}, blue{0.0f, 0.45f, 0.70f, 1.0f}, yellow{0.99f, 0.91f, 0.15f, 1.0f};
  ASSERT_LT(contrast_ratio(grey, kDark), kMinTextContrast);
  ASSERT_LT(contrast_ratio(blue, kDark), kMinTextContrast);
  ASSERT_LT(contrast_ratio(yellow, kWhite), kMinTextContrast);
  for (const auto& [text, background] : {std::pair{grey, kDark}, std::pair{blue, kDark}, std::pair{yellow, kWhite}}) {
    const Colour readable = readable_on(text, background);
    EXPECT_GE(contrast_ratio(readable, background), kMinTextContrast);
    EXPECT_LT(contrast_ratio(readable, background), kMinTextContrast + 0.1);
    EXPECT_FLOAT_EQ(readable.a, text.a);
  }
  EXPECT_GT(readable_on(grey, kDark).r, 0.5f);  // towards white
  EXPECT_GT(readable_on(blue, kDark).b, blue.b);
  EXPECT_LT(readable_on(yellow, kWhite).g, yellow.g);  // towards black
  // The hue stays: a mix towards white keeps the blue bluer than it is red.
  const Colour lighter = readable_on(blue, kDark);
  EXPECT_GT(lighter.b - lighter.r, 0.2f);
}

// A mid grey background that neither black nor white reaches 7:1 against (4.62:1 at best, black): all the
// way to black.
TEST(ColourContrast, WhenNothingReachesTheRatioTheTextGoesAllTheWay) {
  const Colour mid = rgb(118, 118, 118);
  const Colour text = readable_on(rgb(120, 118, 118), mid, 7.0);
  EXPECT_EQ(text, kBlack);
}
