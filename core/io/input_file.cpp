#include "core/io/input_file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/common/errors.hpp"

namespace flapsim {
namespace {

namespace fs = std::filesystem;

// What a path that is not a regular file is, for the message.
std::string kind_of(fs::file_type type) {
  switch (type) {
    case fs::file_type::directory: return "a directory";
    case fs::file_type::character: return "a character device";
    case fs::file_type::block: return "a block device";
    case fs::file_type::fifo: return "a pipe";
    case fs::file_type::socket: return "a socket";
    default: return "not a regular file";
  }
}

}  // namespace

std::string read_input_file(const std::string& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (status.type() == fs::file_type::not_found) throw InputError(path, 0, "no such file");
  if (status.type() != fs::file_type::regular)
    throw InputError(path, 0, kind_of(status.type()) + ", not a file (expected a text file)");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > kMaxInputFileBytes)
    throw InputError(path, 0, "file of " + std::to_string(size) + " bytes; expected at most " +
                                  std::to_string(kMaxInputFileBytes) + " (64 MiB)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open file (no read permission?)");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace flapsim
