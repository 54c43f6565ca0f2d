#include "core/scene/roots_figure.hpp"

#include <cmath>
#include <cstdio>

#include "core/common/errors.hpp"
#include "core/common/units.hpp"

namespace flapsim::scene {
namespace {

// Okabe & Ito's colour-blind-safe palette.
constexpr Colour vermillion{0.84f, 0.37f, 0.00f, 1.0f};
constexpr Colour blue{0.00f, 0.45f, 0.70f, 1.0f};
constexpr Colour bluish_green{0.00f, 0.62f, 0.45f, 1.0f};
constexpr Colour reddish_purple{0.80f, 0.47f, 0.65f, 1.0f};

LineSeries sampled(const std::string& name, const PeriodicSignal& signal, double period, int samples,
                   const Colour& colour, LineStyle style) {
  LineSeries s{name, {}, {}, colour, style};
  for (int k = 0; k <= samples; ++k) {
    const double t_over_T = static_cast<double>(k) / samples;
    s.x.push_back(t_over_T);
    s.y.push_back(signal.at(t_over_T * period).value * kDegPerRad);
  }
  return s;
}

}  // namespace

std::vector<AxisRange> downstroke_bands(const PeriodicSignal& phi, int samples) {
  const double period = phi.period();
  std::vector<AxisRange> bands;
  double previous_rate = phi.at(0.0).rate;
  if (previous_rate < 0) bands.push_back({0.0, 1.0});
  for (int k = 1; k <= samples; ++k) {
    const double s = static_cast<double>(k) / samples;
    const double rate = phi.at(s * period).rate;
    if ((rate < 0) != (previous_rate < 0)) {
      const double crossing = s - 1.0 / samples * rate / (rate - previous_rate);
      if (rate < 0)
        bands.push_back({crossing, 1.0});
      else if (!bands.empty())
        bands.back().max = crossing;
    }
    previous_rate = rate;
  }
  return bands;
}

PlotFigure roots_plot(const std::string& name, const RootAngleSignals& angles, double frequency_hz, int samples) {
  if (!angles.phi || !angles.theta || !angles.psi)
    throw InputError("kinematics '" + name + "': the root-angle figure needs phi, theta and psi");
  const double period = 1.0 / frequency_hz;
  PlotSpec plot{"",
                "t/T   (t = 0: top of the downstroke; shaded: downstroke)",
                "angle (°)",
                {},
                AxisRange{0, 1},
                {},
                downstroke_bands(*angles.phi)};
  plot.series.push_back(sampled("φ (flap)", *angles.phi, period, samples, vermillion, LineStyle::Solid));
  plot.series.push_back(sampled("θ (pitch)", *angles.theta, period, samples, blue, LineStyle::Dashed));
  plot.series.push_back(sampled("ψ (lead-lag)", *angles.psi, period, samples, bluish_green, LineStyle::Solid));
  if (angles.twist)
    plot.series.push_back(
        sampled("twist (tip − root)", *angles.twist, period, samples, reddish_purple, LineStyle::Dotted));
  char title[160];
  std::snprintf(title, sizeof title, "Root angles over one wing beat: %s, %.1f Hz (cf. Fig. 4)", name.c_str(),
                frequency_hz);
  return PlotFigure{title, {plot}, true};
}

}  // namespace flapsim::scene
