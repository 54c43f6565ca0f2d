// Richardson extrapolation (core/output/richardson.hpp) on sequences of known order: f(h) = f0 + C h^p
// sampled at h, h / r, h / r^2 gives back p and f0 exactly but for rounding (Roache 1998, sec. 5.4).
#include <gtest/gtest.h>

#include <cmath>

#include "core/output/richardson.hpp"

namespace flapsim {
namespace {

// f(h) = f0 + C h^p at h0, h0 / r and h0 / r^2: {finest, middle, coarsest}.
struct Levels {
  double finest, middle, coarsest;
};
Levels sample(double f0, double c, double p, double h0, double r) {
  const auto f = [&](double h) { return f0 + c * std::pow(h, p); };
  return {f(h0 / (r * r)), f(h0 / r), f(h0)};
}

TEST(Richardson, ASecondOrderSequenceGivesOrderTwoAndItsLimit) {
  const Levels l = sample(0.7, 3.0, 2.0, 0.1, 2.0);
  const Richardson r = richardson(l.finest, l.middle, l.coarsest, 2.0);
  EXPECT_NEAR(r.order, 2.0, 1e-12);
  EXPECT_NEAR(r.extrapolated, 0.7, 1e-12);
}

TEST(Richardson, AFirstOrderSequenceByThreeFromBelow) {
  const Levels l = sample(-1.25, -0.4, 1.0, 0.9, 3.0);
  const Richardson r = richardson(l.finest, l.middle, l.coarsest, 3.0);
  EXPECT_NEAR(r.order, 1.0, 1e-12);
  EXPECT_NEAR(r.extrapolated, -1.25, 1e-12);
}

TEST(Richardson, ASequenceThatIsNotMonotoneHasNoOrder) {
  const Richardson r = richardson(1.0, 1.1, 1.05, 2.0);  // up, then down
  EXPECT_TRUE(std::isnan(r.order));
  EXPECT_TRUE(std::isnan(r.extrapolated));
  EXPECT_TRUE(std::isnan(richardson(1.0, 1.0, 1.0, 2.0).order));  // converged to the last bit
}

}  // namespace
}  // namespace flapsim
