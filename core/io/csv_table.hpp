// A small CSV reader for the model and kinematics files: a header row, '#' comment lines, optional
// double-quoted fields. Every value read names its file, line and column when it is not what was expected.
#pragma once

#include <climits>
#include <string>
#include <vector>

namespace flapsim {

class CsvTable {
 public:
  static constexpr std::size_t kMaxRows = 1'000'000;  // data rows of one table (docs/case-format.md, Limits)

  // Reads `path` (core/io/input_file.hpp); throws InputError if it cannot be read, has no header, has more
  // than kMaxRows data rows, or a row has the wrong number of fields.
  static CsvTable read(const std::string& path);
  // Parses CSV text as if it came from a file called `name` (for tests and in-memory data).
  static CsvTable parse(const std::string& text, const std::string& name);

  const std::string& name() const { return name_; }
  std::size_t rows() const { return rows_.size(); }
  int line(std::size_t row) const { return rows_[row].line; }  // 1-based line in the file
  bool has_column(const std::string& column) const;

  // Typed access; throws InputError "<file>:<line>: column '<c>': expected ..., got '<v>'".
  const std::string& text(std::size_t row, const std::string& column) const;
  double number(std::size_t row, const std::string& column) const;  // finite real number
  int integer(std::size_t row, const std::string& column, int minimum = INT_MIN, int maximum = INT_MAX) const;
  // Throws InputError at the header line unless every column is present.
  void require_columns(const std::vector<std::string>& columns) const;

 private:
  struct Row {
    int line;
    std::vector<std::string> fields;
  };
  std::size_t column_index(const std::string& column) const;

  std::string name_;
  int header_line_ = 0;
  std::vector<std::string> header_;
  std::vector<Row> rows_;
};

}  // namespace flapsim
