#include "core/io/csv_table.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/common/errors.hpp"
#include "core/io/input_file.hpp"

namespace flapsim {
namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

// Splits one CSV line; a quoted field may hold commas and doubled quotes.
std::vector<std::string> split_fields(const std::string& line, const std::string& name, int line_no) {
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.push_back(trim(field));
      field.clear();
    } else {
      field += c;
    }
  }
  if (quoted) throw InputError(name, line_no, "unterminated quoted field");
  fields.push_back(trim(field));
  return fields;
}

}  // namespace

CsvTable CsvTable::read(const std::string& path) { return parse(read_input_file(path), path); }

CsvTable CsvTable::parse(const std::string& text, const std::string& name) {
  CsvTable table;
  table.name_ = name;
  std::istringstream in(text);
  std::string raw;
  int line_no = 0;
  while (std::getline(in, raw)) {
    ++line_no;
    const std::string line = trim(raw);
    if (line.empty() || line[0] == '#') continue;
    auto fields = split_fields(line, name, line_no);
    if (table.header_.empty()) {
      table.header_ = std::move(fields);
      table.header_line_ = line_no;
      continue;
    }
    if (fields.size() != table.header_.size())
      throw InputError(name, line_no,
                       "expected " + std::to_string(table.header_.size()) + " fields as in the header, got " +
                           std::to_string(fields.size()));
    if (table.rows_.size() == kMaxRows)
      throw InputError(name, line_no, "more than " + std::to_string(kMaxRows) + " data rows (the most a table may have)");
    table.rows_.push_back({line_no, std::move(fields)});
  }
  if (table.header_.empty()) throw InputError(name, 0, "no header row");
  return table;
}

bool CsvTable::has_column(const std::string& column) const {
  for (const auto& h : header_)
    if (h == column) return true;
  return false;
}

void CsvTable::require_columns(const std::vector<std::string>& columns) const {
  for (const auto& c : columns)
    if (!has_column(c)) throw InputError(name_, header_line_, "missing column '" + c + "'");
}

std::size_t CsvTable::column_index(const std::string& column) const {
  for (std::size_t i = 0; i < header_.size(); ++i)
    if (header_[i] == column) return i;
  throw InputError(name_, header_line_, "missing column '" + column + "'");
}

const std::string& CsvTable::text(std::size_t row, const std::string& column) const {
  return rows_.at(row).fields[column_index(column)];
}

double CsvTable::number(std::size_t row, const std::string& column) const {
  const std::string& v = text(row, column);
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(value))
    throw InputError(name_, line(row), "column '" + column + "': expected a number, got '" + v + "'");
  return value;
}

int CsvTable::integer(std::size_t row, const std::string& column, int minimum, int maximum) const {
  const std::string& v = text(row, column);
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0' || errno == ERANGE || value < minimum || value > maximum)
    throw InputError(name_, line(row), "column '" + column + "': expected an integer in [" + std::to_string(minimum) +
                                           ", " + std::to_string(maximum) + "], got '" + v + "'");
  return static_cast<int>(value);
}

}  // namespace flapsim
