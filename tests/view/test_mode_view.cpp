// The session's mode-shape view without GL: the structure deflected by a natural mode, its amplitude
// following sin(2 pi phase), and the panel naming the mode and its frequency.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "app/view/mode_view.hpp"
#include "core/common/errors.hpp"
#include "tests/support/handmade_wing_model.hpp"

namespace flapsim {
namespace {

class ModeView : public ::testing::Test {
 protected:
  static const view::ModeSet& modes() {
    static const view::ModeSet set = view::find_modes(test_support::handmade_wing_model(), StructureOptions{});
    return set;
  }
  static double largest_z(const scene::Scene& s) {
    double z = 0;
    for (const scene::Point& p : s.points) z = std::max(z, std::abs(p.position.z()));
    return z;
  }
};

TEST_F(ModeView, TheModeShapeIsNormalisedToItsLargestDisplacement) {
  ASSERT_EQ(modes().modes.size(), 4u);
  const std::vector<double> w = view::normalised_w(modes().model, modes().modes[0]);
  ASSERT_EQ(w.size(), modes().model.wing.nodes.size());
  double largest = 0;
  for (std::size_t n = 0; n < w.size(); ++n) {
    largest = std::max(largest, std::abs(w[n]));
    if (modes().model.wing.nodes[n].clamped) {
      EXPECT_EQ(w[n], 0.0);
    }
  }
  EXPECT_DOUBLE_EQ(largest, 1.0);
}

TEST_F(ModeView, OscillatesWithThePhaseAndNamesTheMode) {
  view::UiState state;
  state.draw.mode = 1;
  state.draw.mode_scale = 0.2;
  const WingModel& wing = modes().model.wing;
  double span = 0;
  for (const StructNode& n : wing.nodes) span = std::max(span, n.xy.y());
  const scene::Scene rest = view::mode_view_scene(modes(), state, 0.0, 16.0 / 9);
  const scene::Scene peak = view::mode_view_scene(modes(), state, 0.25, 16.0 / 9);
  const scene::Scene half = view::mode_view_scene(modes(), state, 1.0 / 12, 16.0 / 9);  // sin = 1/2
  EXPECT_NEAR(largest_z(rest), 0.0, 1e-15);
  EXPECT_NEAR(largest_z(peak), 0.2 * span, 1e-12);  // 0.2 of the 50 mm span
  EXPECT_NEAR(largest_z(half), 0.1 * span, 1e-12);
  EXPECT_EQ(peak.points.size(), wing.nodes.size());
  const std::size_t beams = std::count_if(wing.elements.begin(), wing.elements.end(), [](const StructElement& e) { return e.is_beam(); });
  EXPECT_EQ(peak.segments.size(), beams);
  ASSERT_TRUE(peak.panel);
  EXPECT_EQ(peak.panel->title, "mode 2: " + modes().modes[1].label());
  char hz[32];
  std::snprintf(hz, sizeof hz, "%.2f Hz", modes().modes[1].frequency_hz);
  EXPECT_EQ(peak.panel->rows.front().second, hz);
  state.draw.mode = 4;
  EXPECT_THROW(view::mode_view_scene(modes(), state, 0.0, 16.0 / 9), InputError);
}

}  // namespace
}  // namespace flapsim
