#include "core/io/csv_file.hpp"

#include <stdexcept>
#include <string>

#include "core/common/errors.hpp"
#include "core/io/csv_number.hpp"

namespace flapsim {

CsvFile::CsvFile(const std::filesystem::path& file, std::string_view header) : file_(file) {
  out_ = std::fopen(file.c_str(), "w");
  if (!out_) throw InputError(file.string(), 0, "cannot create file");
  field(header);
  end_row();
  flush();
}

CsvFile::~CsvFile() {
  if (out_) std::fclose(out_);
}

void CsvFile::separate() {
  if (row_started_) std::fputc(',', out_);
  row_started_ = true;
}

void CsvFile::field(std::string_view text) {
  separate();
  std::fwrite(text.data(), 1, text.size(), out_);
}

void CsvFile::field(long value) {
  separate();
  std::fprintf(out_, "%ld", value);
}

void CsvFile::field(double value) {
  separate();
  const std::string text = csv_float(value);
  std::fwrite(text.data(), 1, text.size(), out_);
}

void CsvFile::end_row() {
  std::fputc('\n', out_);
  row_started_ = false;
}

void CsvFile::flush() {
  if (std::fflush(out_) != 0 || std::ferror(out_)) throw std::runtime_error(file_.string() + ": cannot write");
}

}  // namespace flapsim
