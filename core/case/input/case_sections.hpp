// One parser per section of a CASE.toml. Each reads its table, validates every value, rejects unknown keys
// and returns its part of the CaseSpec. A new section ([structure], [coupling]) is one more function of
// this shape called from parse_case() (core/case/input/case_parser.cpp).
#pragma once

#include <filesystem>
#include <string_view>

#include "core/case/case_spec.hpp"
#include "core/case/input/toml_section.hpp"

namespace flapsim {

FlowSpec parse_flow_section(const TomlSection& flow);
WingSpec parse_wing_section(const TomlSection& wing, const std::filesystem::path& case_dir);
LatticeSpec parse_lattice_section(const TomlSection& lattice);
LoadsSpec parse_loads_section(const TomlSection& loads);
MotionSpec parse_motion_section(const TomlSection& motion, const std::filesystem::path& case_dir);
WakeSpec parse_wake_section(const TomlSection& wake);
TimeSpec parse_time_section(const TomlSection& time, const MotionSpec& motion);
RenderSpec parse_render_section(const TomlSection& render);

// A file named by `key`: "asset:<relative>" is a shipped asset (asset_path()), anything else is relative
// to `case_dir` (absolute paths stay). Throws InputError naming the key if the file does not exist.
std::filesystem::path resolve_input_path(const TomlSection& section, std::string_view key,
                                         const std::filesystem::path& case_dir);

}  // namespace flapsim
