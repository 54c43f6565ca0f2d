#include "core/output/wings_csv.hpp"

namespace flapsim {

WingForceRow wing_force_row(const WingSnapshot& wing) {
  const WingLoads& l = wing.loads;
  // An image's placement carries the reflection: origin x force and its moment_i both change sense.
  const Vec3 moment = wing.placement.origin.cross(l.force_i) + l.moment_i;
  return {{l.force_i.x(), l.force_i.y(), l.force_i.z(), moment.x(), moment.y(), moment.z(), l.lift, l.drag, l.side,
           l.power}};
}

void write_wing_rows(CsvFile& csv, const AeroSnapshot& snapshot) {
  for (const WingSnapshot& w : snapshot.wings) {
    csv.field(static_cast<long>(snapshot.step));
    csv.field(snapshot.time);
    csv.field(w.name);
    for (double v : wing_force_row(w).values) csv.field(v);
    csv.end_row();
  }
  csv.flush();
}

}  // namespace flapsim
