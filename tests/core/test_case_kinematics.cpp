// The shipped Manduca kinematics in both forms (assets/kinematics/): the Fourier TOML and the 64-sample CSV
// made from it load through the case loaders and agree, the CSV's splines following the series' value,
// rate and acceleration.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/case/input/kinematics_file.hpp"
#include "core/io/shipped_data.hpp"

namespace flapsim {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(ShippedKinematics, TableFollowsTheFourierSeriesItSamples) {
  const KinematicsFile series = load_kinematics_toml(asset_path("kinematics/manduca_22hz.toml"));
  const KinematicsFile table = load_kinematics_csv(asset_path("kinematics/manduca_22hz.csv"), series.frequency_hz);
  EXPECT_EQ(series.name, "manduca_22hz");
  EXPECT_DOUBLE_EQ(series.frequency_hz, 22.2);
  ASSERT_TRUE(series.angles.twist && table.angles.twist);

  const double T = 1.0 / series.frequency_hz, w = 2 * M_PI * series.frequency_hz;
  const auto pairs = {std::pair{series.angles.psi, table.angles.psi}, std::pair{series.angles.theta, table.angles.theta},
                      std::pair{series.angles.phi, table.angles.phi}, std::pair{series.angles.twist, table.angles.twist}};
  for (const auto& [fourier, spline] : pairs) {
    double value = 0, rate = 0, accel = 0;
    for (int k = 0; k < 500; ++k) {
      const double t = T * (k + 0.37) / 500;
      const SignalValue a = fourier->at(t), b = spline->at(t);
      value = std::max(value, std::abs(a.value - b.value));
      rate = std::max(rate, std::abs(a.rate - b.rate));
      accel = std::max(accel, std::abs(a.accel - b.accel));
    }
    // Six harmonics on 64 samples, quintic splines: within 1e-5 deg, 5e-4 deg x w and 0.03 deg x w^2, a part
    // in 10^3 or better of the 50 deg flap amplitude's acceleration (the CSV rounds to 1e-6 deg).
    EXPECT_LT(value, 1e-5 * kDeg);
    EXPECT_LT(rate, 5e-4 * kDeg * w);
    EXPECT_LT(accel, 0.03 * kDeg * w * w);
  }
  // t = 0 is the top of the downstroke: phi at its maximum, 65 deg (assets/kinematics/README.md).
  EXPECT_NEAR(series.angles.phi->at(0.0).value, 65.0 * kDeg, 1e-4 * kDeg);
  EXPECT_NEAR(series.angles.phi->at(0.0).rate, 0.0, 1e-3 * kDeg * w);
}

}  // namespace
}  // namespace flapsim
