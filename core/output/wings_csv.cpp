#include "core/output/wings_csv.hpp"

namespace flapsim {

WingForceRow wing_force_row(const WingLoads& l, const WingPlacement& placement) {
  // An image's placement carries the reflection: origin x force and its moment_i both change sense.
  const Vec3 moment = placement.origin.cross(l.force_i) + l.moment_i;
  return {{l.force_i.x(), l.force_i.y(), l.force_i.z(), moment.x(), moment.y(), moment.z(), l.lift, l.drag, l.side,
           l.power}};
}

std::vector<WingRow> wing_rows(const AeroSnapshot& snapshot) {
  std::vector<WingRow> rows;
  for (const WingSnapshot& w : snapshot.wings) {
    if (w.part_names.empty()) rows.push_back({w.name, wing_force_row(w.loads, w.placement)});
    for (std::size_t k = 0; k < w.part_names.size(); ++k)
      rows.push_back({w.part_names[k], wing_force_row(w.part_loads[k], w.placement)});
  }
  return rows;
}

void write_wing_rows(CsvFile& csv, const AeroSnapshot& snapshot) {
  for (const WingRow& row : wing_rows(snapshot)) {
    csv.field(static_cast<long>(snapshot.step));
    csv.field(snapshot.time);
    csv.field(row.name);
    for (double v : row.forces.values) csv.field(v);
    csv.end_row();
  }
  csv.flush();
}

}  // namespace flapsim
