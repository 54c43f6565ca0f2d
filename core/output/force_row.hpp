// One row of forces.csv: the loads on all wings together at one step (docs/outputs.md states the axes,
// the moment point and the signs).
#pragma once

#include <array>
#include <string_view>

#include "core/aero/loads.hpp"

namespace flapsim {

struct ForceRow {
  static constexpr std::size_t kColumns = 15;
  static constexpr std::array<std::string_view, kColumns> kHeader = {
      "step", "t", "Fx", "Fy", "Fz", "Mx", "My", "Mz", "L", "D", "Y", "CL", "CD", "CY", "power"};
  static constexpr std::array<std::string_view, kColumns> kUnits = {
      "1", "s", "N", "N", "N", "N m", "N m", "N m", "N", "N", "N", "1", "1", "1", "W"};

  int step = 0;
  double t = 0;       // s
  TotalLoads loads;   // force_i, N; moment_i about the {i} origin, N m; wind-axes lift, drag, side; power, W

  std::array<double, kColumns> columns() const;  // in header order
  bool finite() const;                           // every column a finite number
};

}  // namespace flapsim
