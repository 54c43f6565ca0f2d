// How flapsim's command line reads and fails, the same for every command: help texts wrapped at 100
// columns, option values checked with one-line messages, and any bad command line reported in one line
// with exit status 2 (CLI11's own exit codes never reach the shell).
#pragma once

#include <filesystem>
#include <string>

#include <CLI/CLI.hpp>

namespace flapsim::app {

inline constexpr std::size_t kHelpColumns = 100;

// `text` broken at spaces into lines of at most `width` characters (a longer word stays whole on its own
// line); the lines after the first start with `indent` spaces, which count towards the width. Newlines
// in `text` are kept.
std::string wrap_text(const std::string& text, std::size_t width, std::size_t indent);

// CLI11's help with every description wrapped at kHelpColumns and option names without CLI11's flag
// defaults ("--no-snapshots", not "--no-snapshots{false}").
class HelpFormatter : public CLI::Formatter {
 public:
  HelpFormatter();
  std::string make_option(const CLI::Option* opt, bool is_positional) const override;
  std::string make_option_name(const CLI::Option* opt, bool is_positional) const override;
  std::string make_description(const CLI::App* app) const override;
  std::string make_subcommand(const CLI::App* sub) const override;
};

// An integer option's check: "expected an integer >= min, got '0'" (or "in min .. max"), before CLI11
// converts the value, so a non-number gets the same message. `max` defaults to no upper bound.
CLI::Validator integer_at_least(long long min);
CLI::Validator integer_in(long long min, long long max);

// The options several commands share, defined once so that each reads and means the same everywhere.
// -o,--output DIR; the help names `default_dir` (app/output_dir.hpp).
CLI::Option* add_output_option(CLI::App* cmd, std::filesystem::path& dir, const std::string& default_dir);
CLI::Option* add_quiet_flag(CLI::App* cmd, bool& quiet);      // -q,--quiet: no progress, no closing line
CLI::Option* add_threads_option(CLI::App* cmd, int& threads);  // --threads N, OpenMP's, default every core
CLI::Option* add_size_option(CLI::App* cmd, std::string& size, const std::string& what);  // --size WxH
CLI::Option* add_gl_option(CLI::App* cmd, std::string& gl);    // --gl osmesa|egl|auto

// After a CLI::ParseError: help and --version print as CLI11 prints them (exit 0); anything else prints
// "flapsim: error: <what>; see 'flapsim [COMMAND] --help'" as one line on stderr and returns 2.
int report_parse_error(const CLI::App& app, const CLI::ParseError& error);

}  // namespace flapsim::app
