#include "core/output/forces_csv.hpp"

#include <stdexcept>
#include <string>

#include "core/common/errors.hpp"
#include "core/io/csv_number.hpp"

namespace flapsim {

ForcesCsvWriter::ForcesCsvWriter(const std::filesystem::path& file) : file_(file) {
  out_ = std::fopen(file.c_str(), "w");
  if (!out_) throw InputError(file.string(), 0, "cannot create file");
  for (std::size_t c = 0; c < ForceRow::kColumns; ++c)
    std::fprintf(out_, "%s%.*s", c ? "," : "", static_cast<int>(ForceRow::kHeader[c].size()), ForceRow::kHeader[c].data());
  std::fputc('\n', out_);
  std::fflush(out_);
}

ForcesCsvWriter::~ForcesCsvWriter() {
  if (out_) std::fclose(out_);
}

void ForcesCsvWriter::write(const ForceRow& row) {
  const auto v = row.columns();
  std::string line = std::to_string(row.step);
  for (std::size_t c = 1; c < v.size(); ++c) line += "," + csv_float(v[c]);
  line += '\n';
  std::fputs(line.c_str(), out_);
  if (std::fflush(out_) != 0 || std::ferror(out_)) throw std::runtime_error(file_.string() + ": cannot write");
}

}  // namespace flapsim
