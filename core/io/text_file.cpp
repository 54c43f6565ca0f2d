#include "core/io/text_file.hpp"

#include <fstream>

#include "core/common/errors.hpp"

namespace flapsim {

void write_text_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  out.close();
  if (!out) throw InputError(path.string(), 0, "cannot write file");
}

}  // namespace flapsim
