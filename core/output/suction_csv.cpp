#include "core/output/suction_csv.hpp"

namespace flapsim {

void write_suction_rows(CsvFile& csv, const AeroSnapshot& snapshot) {
  for (const WingSnapshot& w : snapshot.wings)
    for (std::size_t j = 0; j < w.strip_suction.size(); ++j) {
      // The placement is orthogonal (an image's includes the reflection): its transpose is its inverse.
      const Vec3 mid_i = 0.5 * (w.corners[j] + w.corners[j + 1]);  // on the leading-edge row, i = 0
      const Vec3& s = w.strip_suction[j];
      csv.field(static_cast<long>(snapshot.step));
      csv.field(snapshot.time);
      csv.field(w.name);
      csv.field(static_cast<long>(j + 1));
      for (double v : {(w.placement.T_ia.transpose() * (mid_i - w.placement.origin)).y(), s.x(), s.y(), s.z()})
        csv.field(v);
      csv.end_row();
    }
  csv.flush();
}

}  // namespace flapsim
