// Reading a whole input file (case, kinematics, wing model, CSV table) with the checks every input shares:
// it must be a regular file (a directory, a device or a pipe is named as such) of at most kMaxInputFileBytes.
#pragma once

#include <cstdint>
#include <string>

namespace flapsim {

// 64 MiB: ten times the largest input the project ships, and a bound on what any table or array read
// from a file can hold (docs/case-format.md, Limits).
inline constexpr std::uintmax_t kMaxInputFileBytes = 64u << 20;

// The whole of `path`; InputError "<path>: <why>" if it is missing, not a regular file, unreadable or
// larger than kMaxInputFileBytes.
std::string read_input_file(const std::string& path);

}  // namespace flapsim
