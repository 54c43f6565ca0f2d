#include "core/output/sweep_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

#include "core/common/errors.hpp"
#include "core/io/csv_number.hpp"
#include "core/output/force_row.hpp"
#include "core/output/richardson.hpp"

namespace flapsim {
namespace {

// A field of the CSV: quoted when it holds a comma, a quote or a line break (RFC 4180).
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

}  // namespace

std::vector<std::string> sweep_output_columns() {
  std::vector<std::string> columns{"speed", "frequency", "reduced_frequency"};
  for (const char* statistic : {"mean_", "rms_"})
    for (std::size_t c = 2; c < ForceRow::kColumns; ++c) columns.push_back(statistic + std::string(ForceRow::kHeader[c]));
  columns.push_back("work");
  return columns;
}

std::string sweep_case_name(int index) {
  char name[16];
  std::snprintf(name, sizeof name, "%03d", index);
  return name;
}

SweepRow sweep_row(const nlohmann::json& summary, const std::string& file) {
  const auto number = [](const nlohmann::json& v) {
    return v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN();
  };
  SweepRow row;
  try {
    row.status = summary.at("status").get<std::string>();
    for (const char* field : {"speed", "frequency", "reduced_frequency"}) row.outputs.push_back(number(summary.at(field)));
    for (const char* statistic : {"mean", "rms"})
      for (std::size_t c = 2; c < ForceRow::kColumns; ++c)
        row.outputs.push_back(number(summary.at(statistic).value(std::string(ForceRow::kHeader[c]), nlohmann::json())));
    const auto beat = summary.find("wing_beat");
    row.outputs.push_back(beat != summary.end() ? number(beat->at("work")) : std::numeric_limits<double>::quiet_NaN());
  } catch (const nlohmann::json::exception&) {
    throw InputError(file, 0, "expected the summary.json of a flapsim run (status, speed, mean, rms)");
  }
  return row;
}

std::vector<SweepRow> richardson_rows(const std::vector<SweepRow>& levels, double ratio) {
  const std::vector<std::string> columns = sweep_output_columns();
  const double none = std::numeric_limits<double>::quiet_NaN();
  SweepRow order{0, {""}, "richardson", std::vector<double>(columns.size(), none), "order"};
  SweepRow extrapolated{0, {""}, "richardson", std::vector<double>(columns.size(), none), "extrapolated"};
  const std::size_t n = levels.size();
  if (n >= 3 && std::all_of(levels.end() - 3, levels.end(), [](const SweepRow& r) { return r.status == "ok"; }))
    for (std::size_t c = 0; c < columns.size(); ++c) {
      if (!columns[c].starts_with("mean_")) continue;
      const Richardson r = richardson(levels[n - 1].outputs[c], levels[n - 2].outputs[c], levels[n - 3].outputs[c], ratio);
      order.outputs[c] = r.order;
      extrapolated.outputs[c] = r.extrapolated;
    }
  return {order, extrapolated};
}

void write_sweep_csv(const std::filesystem::path& file, const std::vector<std::string>& keys,
                     const std::vector<SweepRow>& rows) {
  std::ofstream out(file);
  out << "case";
  for (const std::string& key : keys) out << ',' << csv_field(key);
  out << ",status";
  for (const std::string& column : sweep_output_columns()) out << ',' << column;
  out << '\n';
  for (const SweepRow& row : rows) {
    out << (row.label.empty() ? sweep_case_name(row.index) : row.label);
    for (const std::string& value : row.values) out << ',' << csv_field(value);
    out << ',' << row.status;
    for (const double v : row.outputs) out << ',' << (std::isnan(v) ? "" : csv_float(v));
    out << '\n';
  }
  if (!out.flush()) throw InputError(file.string(), 0, "cannot write");
}

}  // namespace flapsim
