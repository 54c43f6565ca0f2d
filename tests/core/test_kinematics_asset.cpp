// The default kinematics asset, assets/kinematics/manduca_22hz.{toml,csv}: the Fourier file follows the
// schema, the CSV samples the same series, and the motion has the properties its README documents.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <toml++/toml.h>
#include <vector>

#include "core/io/csv_table.hpp"
#include "core/io/shipped_data.hpp"
#include "core/kinematics/periodic_signal.hpp"

using flapsim::asset_path;
using flapsim::CsvTable;
using flapsim::FourierSignal;

namespace {

// Values the README documents for this asset.
constexpr double kFrequencyHz = 22.2;        // Smith (1996): Wilkin & Williams' tethered moth
constexpr double kDownstrokeFraction = 0.55;  // modelling choice
constexpr double kFlapPeakToPeakDeg = 110.0;  // modelling choice
constexpr double kFlapMeanDeg = 10.0;         // modelling choice
const std::vector<std::string> kAngles = {"psi_deg", "theta_deg", "phi_deg", "twist_deg"};

const toml::table& asset() {
  static const toml::table file = toml::parse_file(asset_path("kinematics/manduca_22hz.toml").string());
  return file;
}

std::vector<double> numbers(const toml::node_view<const toml::node>& node) {
  std::vector<double> out;
  if (const auto* array = node.as_array())
    for (const auto& element : *array) out.push_back(element.value<double>().value());
  return out;
}

FourierSignal angle(const std::string& key) {
  const auto table = asset()[key];
  return FourierSignal(asset()["frequency_hz"].value<double>().value(), table["mean"].value<double>().value(),
                       numbers(table["cos"]), numbers(table["sin"]));
}

double at_fraction(const FourierSignal& s, double t_over_T) { return s.at(t_over_T / kFrequencyHz).value; }
double rate_at_fraction(const FourierSignal& s, double t_over_T) { return s.at(t_over_T / kFrequencyHz).rate; }

}  // namespace

TEST(KinematicsAsset, FourierFileFollowsTheSchema) {
  EXPECT_EQ(asset()["name"].value<std::string>(), "manduca_22hz");
  EXPECT_DOUBLE_EQ(asset()["frequency_hz"].value<double>().value_or(0.0), kFrequencyHz);
  const auto source = asset()["source"].value<std::string>();
  ASSERT_TRUE(source.has_value());
  EXPECT_TRUE(std::filesystem::exists(asset_path(source->substr(std::string("assets/").size()))));
  for (const auto& key : kAngles) {
    SCOPED_TRACE(key);
    ASSERT_TRUE(asset()[key].is_table());
    EXPECT_TRUE(asset()[key]["mean"].value<double>().has_value());
    const auto a = numbers(asset()[key]["cos"]), b = numbers(asset()[key]["sin"]);
    EXPECT_GE(a.size(), 3u);
    EXPECT_EQ(a.size(), b.size());
  }
}

TEST(KinematicsAsset, CsvSamplesTheFourierSeries) {
  const auto csv = CsvTable::read(asset_path("kinematics/manduca_22hz.csv").string());
  csv.require_columns({"t_over_T", "psi_deg", "theta_deg", "phi_deg", "twist_deg"});
  ASSERT_EQ(csv.rows(), 64u);
  EXPECT_EQ(csv.number(0, "t_over_T"), 0.0);
  double previous = -1.0;
  for (std::size_t row = 0; row < csv.rows(); ++row) {
    const double t = csv.number(row, "t_over_T");
    EXPECT_GT(t, previous);
    EXPECT_LT(t, 1.0);
    EXPECT_LE(t - std::max(previous, 0.0), 1.0 / 8.0);
    previous = t;
    for (const auto& key : kAngles)  // both written from the same 6-decimal coefficients
      EXPECT_NEAR(csv.number(row, key), at_fraction(angle(key), t), 2e-6) << key << " at t/T = " << t;
  }
}

TEST(KinematicsAsset, FlapTopsAtTimeZeroWithTheDocumentedStroke) {
  const auto phi = angle("phi_deg");
  double lowest = 1e9, lowest_at = -1.0, highest = -1e9, highest_at = -1.0;
  for (int i = 0; i < 2000; ++i) {
    const double f = i / 2000.0, v = at_fraction(phi, f);
    if (v < lowest) lowest = v, lowest_at = f;
    if (v > highest) highest = v, highest_at = f;
  }
  EXPECT_EQ(highest_at, 0.0);
  EXPECT_NEAR(lowest_at, kDownstrokeFraction, 1e-3);
  EXPECT_NEAR(highest - lowest, kFlapPeakToPeakDeg, 0.01);
  EXPECT_NEAR(0.5 * (highest + lowest), kFlapMeanDeg, 0.01);
  // Downstroke = phi decreasing; upstroke increasing, away from the reversals.
  for (double f = 0.05; f < kDownstrokeFraction - 0.05; f += 0.01) EXPECT_LT(rate_at_fraction(phi, f), 0.0) << f;
  for (double f = kDownstrokeFraction + 0.05; f < 0.95; f += 0.01) EXPECT_GT(rate_at_fraction(phi, f), 0.0) << f;
}

TEST(KinematicsAsset, TipSweepsForwardOnTheDownstroke) {
  const auto psi = angle("psi_deg");
  EXPECT_GT(rate_at_fraction(psi, 0.5 * kDownstrokeFraction), 0.0);        // protraction going down
  EXPECT_LT(rate_at_fraction(psi, 0.5 * (1.0 + kDownstrokeFraction)), 0.0);  // retraction going up
  EXPECT_LT(at_fraction(psi, 0.0), 0.0);                                     // tip aft at the top
  EXPECT_GT(at_fraction(psi, kDownstrokeFraction), 0.0);                     // forward at the bottom
}

TEST(KinematicsAsset, PronatedDownstrokeSupinatedUpstrokeAndTwistReverses) {
  const double mid_down = 0.5 * kDownstrokeFraction, mid_up = 0.5 * (1.0 + kDownstrokeFraction);
  const auto theta = angle("theta_deg"), twist = angle("twist_deg");
  EXPECT_GT(at_fraction(theta, mid_up) - at_fraction(theta, mid_down), 10.0);
  EXPECT_LT(at_fraction(twist, mid_down), 0.0);  // tip nose-down relative to the root going down
  EXPECT_GT(at_fraction(twist, mid_up), 0.0);    // tip nose-up relative to the root going up
  // The rotations happen at the reversals: the root pitch is nearly level through each half-stroke.
  for (double f = mid_down - 0.15; f <= mid_down + 0.15; f += 0.01)
    EXPECT_NEAR(at_fraction(theta, f), at_fraction(theta, mid_down), 0.5) << f;
}
