// DIR/suction.csv: the leading-edge suction of every chordwise strip of every wing, one row a strip and step
// (long format), written when the loads compute it ([loads] model = "vortex", or a leading edge other than
// "none"; docs/outputs.md).
#pragma once

#include <string_view>

#include "core/aero/snapshot.hpp"
#include "core/io/csv_file.hpp"

namespace flapsim {

inline constexpr std::string_view kSuctionCsvHeader = "step,t,wing,strip,y,Sx,Sy,Sz";

// The rows of one step, flushed: every wing of the snapshot (images too), strip j from 1 at the root, y the
// mid-span station of its leading edge in the wing's own axes {a} (m), the attached-flow suction (N) in {i}.
void write_suction_rows(CsvFile& csv, const AeroSnapshot& snapshot);

}  // namespace flapsim
