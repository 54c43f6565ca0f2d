// An output CSV file written row by row: its header when it is created, then fields and rows, flushed
// step by step so that a run stopped early (a numerical failure, Ctrl-C) keeps every row before it.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string_view>

namespace flapsim {

class CsvFile {
 public:
  // Creates (truncates) `file` and writes the `header` line; InputError naming the file if it cannot.
  CsvFile(const std::filesystem::path& file, std::string_view header);
  ~CsvFile();
  CsvFile(const CsvFile&) = delete;
  CsvFile& operator=(const CsvFile&) = delete;

  // The next field of the current row (a comma before all but the first).
  void field(std::string_view text);
  void field(long value);
  void field(double value);  // csv_float (core/io/csv_number.hpp): a float, read back to the same double
  void end_row();
  // Writes out the rows so far; std::runtime_error "<file>: cannot write" if that fails.
  void flush();

 private:
  void separate();

  std::filesystem::path file_;
  std::FILE* out_ = nullptr;
  bool row_started_ = false;
};

}  // namespace flapsim
