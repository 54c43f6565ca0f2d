// Numbers and steps in messages, one format each, so that every message reads alike.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace flapsim {

// "%g" of a number: "3.36", "1e-12", "0.078125".
std::string format_number(double value);
// The shortest text that reads back as the same double ("139.4", "1e-05", "0.1"), for files written to be
// read again (std::to_chars).
std::string exact_number(double value);

// "step 82 (t = 0.092342 s)": where in a run a message or a numerical failure belongs, the time to the
// microsecond with the trailing zeros dropped ("step 0 (t = 0 s)").
std::string step_label(int step, double t);

// "1.5 GiB", "320 MiB", "12 KiB", "100 bytes": binary units, three significant digits.
std::string format_bytes(std::uint64_t bytes);
// A size as an option gives it ("--max-memory 8G"): whole bytes with an optional K, M, G or T (binary:
// 8G = 8 GiB); std::nullopt for anything else, or past 2^62 bytes.
std::optional<std::uint64_t> parse_byte_size(const std::string& text);

// The names joined by ", ", for help texts and messages.
std::string name_list(const std::vector<std::string>& names);

}  // namespace flapsim
