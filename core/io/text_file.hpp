// Writing a whole text file at once, for output files built in memory.
#pragma once

#include <filesystem>
#include <string>

namespace flapsim {

// Writes `text` to `path` (replacing it); InputError "<path>: cannot write file" if that fails.
void write_text_file(const std::filesystem::path& path, const std::string& text);

}  // namespace flapsim
