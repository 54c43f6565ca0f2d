// DIR/wings.csv: every wing's own loads, one row per wing and step (long format; docs/outputs.md), the
// wings of a snapshot in order (the real wings, then the mirror images). Moments are about the origin of
// {i}, as forces.csv's, so that a step's wing rows add up to its row there. A wing with parts (the moth's
// fore and hind wings on one lattice) has a row per part instead, which add up to the wing.
#pragma once

#include <array>
#include <string_view>
#include <vector>

#include "core/aero/snapshot.hpp"
#include "core/io/csv_file.hpp"

namespace flapsim {

// One wing's columns of wings.csv after step, t and wing.
struct WingForceRow {
  static constexpr std::size_t kColumns = 10;
  static constexpr std::array<std::string_view, kColumns> kHeader = {"Fx", "Fy", "Fz", "Mx", "My", "Mz",
                                                                     "L",  "D",  "Y",  "power"};
  std::array<double, kColumns> values{};  // N, N m about the {i} origin, N (wind axes), W
};
WingForceRow wing_force_row(const WingLoads& loads, const WingPlacement& placement);

// One row of wings.csv at a step: a wing, or a part of one.
struct WingRow {
  std::string_view name;  // into the snapshot's names
  WingForceRow forces;
};
// The snapshot's rows: every wing in order, a wing with parts as its parts.
std::vector<WingRow> wing_rows(const AeroSnapshot& snapshot);

inline constexpr std::string_view kWingsCsvHeader = "step,t,wing,Fx,Fy,Fz,Mx,My,Mz,L,D,Y,power";

// The rows of one step, one per wing, flushed.
void write_wing_rows(CsvFile& csv, const AeroSnapshot& snapshot);

}  // namespace flapsim
