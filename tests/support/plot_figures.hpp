// Plot figures for the plot tests: the roots figure of the shipped kinematics (`flapsim figure roots`) and
// the forces figure's layout on three synthetic runs (closed-form curves, no solver, so the tests are fast;
// `flapsim figures` draws it from the shipped cases, tests/render/test_figure_command.cpp).
#pragma once

#include <cmath>
#include <numbers>
#include <vector>

#include "core/case/input/kinematics_file.hpp"
#include "core/io/shipped_data.hpp"
#include "core/scene/forces_figure.hpp"
#include "core/scene/roots_figure.hpp"

namespace flapsim::test_support {

inline scene::PlotFigure roots_test_figure() {
  const KinematicsFile k = load_kinematics_toml(asset_path("kinematics/manduca_22hz.toml"));
  return scene::roots_plot(k.name, k.angles, k.frequency_hz);
}

// Run r: vertical (8 - 2r) sin(2 pi s) + 4 mN, horizontal (3 + r) cos(2 pi s) mN over s = t/T in [0, 1],
// 41 points; the downstroke s < 0.55.
inline scene::PlotFigure synthetic_forces_figure() {
  std::vector<scene::ForceHistory> runs;
  const char* names[] = {"forced", "free", "no wake"};
  for (int r = 0; r < 3; ++r) {
    scene::ForceHistory h{names[r], {}, {}, {}, {}, {}, {{0.0, 0.55}}};
    for (int k = 0; k <= 40; ++k) {
      const double s = k / 40.0, w = 2 * std::numbers::pi * s;
      h.t_over_T.push_back(s);
      h.vertical.push_back((8.0 - 2.0 * r) * 1e-3 * std::sin(w) + 4e-3);
      h.horizontal.push_back((3.0 + r) * 1e-3 * std::cos(w));
      h.magnitude.push_back(std::hypot(h.vertical.back(), h.horizontal.back()));
      h.direction_deg.push_back(std::atan2(h.vertical.back(), -h.horizontal.back()) * 180.0 / std::numbers::pi);
    }
    runs.push_back(h);
  }
  return scene::forces_plot("Synthetic forces", runs);
}

}  // namespace flapsim::test_support
