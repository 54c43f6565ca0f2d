// The panel rows of a case and its force-history plot: one row per amplitude (so that values fit a narrow
// column), the units in the values, the forces in mN with the series named by their axes.
#include <gtest/gtest.h>

#include "core/case/case_panel.hpp"
#include "core/case/case_spec.hpp"
#include "core/io/shipped_data.hpp"
#include "core/scene/force_history.hpp"

using namespace flapsim;
using namespace flapsim::scene;

namespace {

std::vector<std::string> names(const std::vector<std::pair<std::string, std::string>>& rows) {
  std::vector<std::string> n;
  for (const auto& r : rows) n.push_back(r.first);
  return n;
}

}  // namespace

TEST(CasePanel, RootAngleMotionGetsOneRowPerAmplitude) {
  const CaseSpec spec = load_case(asset_path("cases/manduca_forced.toml"));
  const auto rows = case_panel_rows(spec);
  EXPECT_EQ(names(rows), (std::vector<std::string>{"case", "frequency", "flap amplitude", "pitch amplitude",
                                                   "lead-lag amplitude", "speed", "stiffness factor", "wake model",
                                                   "wing"}));
  EXPECT_EQ(rows[0].second, "manduca_forced");
  EXPECT_EQ(rows[1].second, "22.2 Hz");   // assets/kinematics/manduca_22hz.toml
  EXPECT_EQ(rows[5].second, "3.36 m/s");  // the case's [flow] speed
  for (int k = 2; k <= 4; ++k) EXPECT_NE(rows[k].second.find(" deg"), std::string::npos) << rows[k].second;
}

TEST(CasePanel, HeaveAmplitudeIsInMillimetres) {
  CaseSpec spec = load_case(asset_path("cases/manduca_forced.toml"));
  spec.motion.kind = MotionKind::Heave;
  spec.motion.amplitude = 0.002;  // m
  const auto rows = case_panel_rows(spec);
  ASSERT_EQ(rows[2].first, "heave amplitude");
  EXPECT_EQ(rows[2].second, "2 mm");
  EXPECT_EQ(rows[3].first, "speed");
}

TEST(CasePanel, ForceHistoryIsInMillinewtonsAgainstTime) {
  ForceRow a, b;
  a.t = 0.0, b.t = 0.01;
  a.loads.force_i = Vec3(-0.002, 0.0, 0.005);  // N
  b.loads.force_i = Vec3(0.001, 0.0, -0.003);
  const Plot p = force_history_plot({a, b});
  ASSERT_EQ(p.series.size(), 2u);
  EXPECT_EQ(p.series[0].name, "F_z up");
  EXPECT_EQ(p.series[1].name, "F_x aft");
  EXPECT_EQ(p.series[0].x, (std::vector<double>{0.0, 0.01}));
  EXPECT_DOUBLE_EQ(p.series[0].y[0], 5.0);
  EXPECT_DOUBLE_EQ(p.series[0].y[1], -3.0);
  EXPECT_DOUBLE_EQ(p.series[1].y[0], -2.0);
  EXPECT_DOUBLE_EQ(p.series[1].y[1], 1.0);
  EXPECT_FALSE(p.cursor_x);
}
