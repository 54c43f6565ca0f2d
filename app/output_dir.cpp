#include "app/output_dir.hpp"

#include <cstdio>

#include "core/common/errors.hpp"

namespace flapsim::app {
namespace {

constexpr std::size_t kMaxNameBytes = 100;

bool safe_byte(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '+' || c == '-' ||
         c == '.' || c == '_';
}

// "x" for "\"x\"", with a NUL and other control bytes shown as \xNN.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (static_cast<unsigned char>(c) < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", static_cast<unsigned char>(c));
      out += escaped;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

}  // namespace

std::string safe_file_name(const std::string& name) {
  std::string joined;
  std::size_t start = 0;
  while (start <= name.size()) {
    const std::size_t slash = std::min(name.find('/', start), name.size());
    const std::string part = name.substr(start, slash - start);
    if (!part.empty() && part != "." && part != "..") joined += (joined.empty() ? "" : "_") + part;
    start = slash + 1;
  }
  std::string safe;
  for (const char c : joined) {
    const char kept = safe_byte(c) ? c : '_';
    if (kept == '_' && !safe.empty() && safe.back() == '_') continue;
    if (kept == '.' && safe.empty()) continue;  // no hidden directory, no ".."
    safe += kept;
  }
  return safe.substr(0, kMaxNameBytes);
}

std::filesystem::path output_dir(const std::filesystem::path& output, const std::string& name,
                                 const std::string& source) {
  if (!output.empty()) return output;
  const std::string safe = safe_file_name(name);
  if (safe.empty())
    throw InputError(source, 0,
                     "name: " + quoted(name) + " makes no directory name under out/; give it a name of letters "
                     "and digits, or give -o DIR");
  const std::filesystem::path dir = std::filesystem::path("out") / safe;
  if (safe != name) print_note("the name " + quoted(name) + " is not a safe file name: writing into " + dir.string());
  return dir;
}

void print_note(const std::string& message) { std::fprintf(stderr, "flapsim: note: %s\n", message.c_str()); }

}  // namespace flapsim::app
