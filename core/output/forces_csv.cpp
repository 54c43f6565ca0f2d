#include "core/output/forces_csv.hpp"

#include <string>

namespace flapsim {
namespace {

std::string header() {
  std::string h;
  for (std::string_view c : ForceRow::kHeader) h += (h.empty() ? "" : ",") + std::string(c);
  return h;
}

}  // namespace

ForcesCsvWriter::ForcesCsvWriter(const std::filesystem::path& file) : csv_(file, header()) {}

void ForcesCsvWriter::write(const ForceRow& row) {
  const auto v = row.columns();
  csv_.field(static_cast<long>(row.step));
  for (std::size_t c = 1; c < v.size(); ++c) csv_.field(v[c]);
  csv_.end_row();
  csv_.flush();
}

}  // namespace flapsim
