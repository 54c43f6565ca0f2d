// SWEEP.toml (docs/sweeps.md): a case file and the values of some of its dotted keys to run it with,
// every combination (mode = "grid") or the i-th values together (mode = "zip"). The values are case
// overrides (core/case/input/case_overrides.hpp), so each one obeys the case format's own rules.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/case/input/case_overrides.hpp"
#include "core/common/enum_names.hpp"

namespace flapsim {

// refine: one key's levels of one refinement, coarse to fine, and Richardson's order and extrapolation of
// the three finest (core/output/richardson.hpp).
enum class SweepMode { grid, zip, refine };
inline constexpr EnumNames<SweepMode, 3> kSweepModeNames{
    {{"grid", SweepMode::grid}, {"zip", SweepMode::zip}, {"refine", SweepMode::refine}}};

// The keys a refine sweep may refine: lattice counts (h = 1 / n) and the time step (h = dt).
inline constexpr std::array<std::string_view, 4> kRefinableKeys{"lattice.chordwise", "lattice.spanwise", "time.dt",
                                                                "time.steps_per_cycle"};

inline constexpr std::size_t kMaxSweepCases = 10'000;  // a bound on the cases of one sweep

struct SweepKey {
  std::string key;     // dotted case key: "flow.speed"
  toml::array values;  // (n) the values it takes, in the file's order
  int line = 0;        // of the key in the sweep file
};

struct SweepSpec {
  std::filesystem::path file;       // SWEEP.toml
  std::filesystem::path case_file;  // `case`, relative to the sweep file's directory
  SweepMode mode = SweepMode::grid;
  std::vector<SweepKey> vary;       // [vary], in the file's order; the first is the plot's x axis
  std::vector<std::string> plot;    // sweep.csv columns drawn against the first key (sweep.png)
  double refinement_ratio = 0;      // mode = "refine": r > 1, each level's h over the next one's
};

struct SweepCase {
  int index = 0;                    // 0-based: the case's row of sweep.csv and its directory cases/NNN
  CaseOverrides overrides;          // the varied keys' values for this case
  std::vector<std::string> values;  // (vary.size()) the same values as sweep.csv writes them
};

// Reads a sweep file (InputError "<file>:<line>: <key>: <problem>" for a bad one: no case, an unknown
// mode, an empty [vary], a key whose value is not a non-empty list, lists of unequal length in zip mode,
// more than kMaxSweepCases cases, an unknown key; in refine mode a second key, a key not in
// kRefinableKeys, fewer than 3 levels, levels not numbers or not refined by one ratio r > 1).
SweepSpec load_sweep(const std::filesystem::path& sweep_toml);
SweepSpec parse_sweep(std::string_view text, const std::filesystem::path& file);

// The cases in order: grid the last key fastest (as nested loops over the keys in order), zip the i-th
// value of every key.
std::vector<SweepCase> sweep_cases(const SweepSpec& spec);

// A varied value as one CSV field: a number in its shortest exact form, a string as it is, a boolean as
// true or false, anything else in TOML.
std::string sweep_value_text(const toml::node& value);

}  // namespace flapsim
