// DIR/forces.csv: the header of ForceRow::kHeader, then one row a step, each flushed as it is written so
// that a run stopped by a numerical failure keeps every step before it.
#pragma once

#include <filesystem>

#include "core/io/csv_file.hpp"
#include "core/output/force_row.hpp"

namespace flapsim {

class ForcesCsvWriter {
 public:
  // Creates (truncates) `file` and writes the header; throws InputError naming the file if it cannot.
  explicit ForcesCsvWriter(const std::filesystem::path& file);

  // step an integer, every other column a float in its shortest exact form (core/io/csv_number.hpp).
  void write(const ForceRow& row);

 private:
  CsvFile csv_;
};

}  // namespace flapsim
