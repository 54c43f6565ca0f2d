// DIR/forces.csv: the header of ForceRow::kHeader, then one row a step, each flushed as it is written so
// that a run stopped by a numerical failure keeps every step before it.
#pragma once

#include <cstdio>
#include <filesystem>

#include "core/output/force_row.hpp"

namespace flapsim {

class ForcesCsvWriter {
 public:
  // Creates (truncates) `file` and writes the header; throws InputError naming the file if it cannot.
  explicit ForcesCsvWriter(const std::filesystem::path& file);
  ~ForcesCsvWriter();
  ForcesCsvWriter(const ForcesCsvWriter&) = delete;
  ForcesCsvWriter& operator=(const ForcesCsvWriter&) = delete;

  // step an integer, every other column a float in its shortest exact form (core/io/csv_number.hpp).
  void write(const ForceRow& row);

 private:
  std::filesystem::path file_;
  std::FILE* out_ = nullptr;
};

}  // namespace flapsim
