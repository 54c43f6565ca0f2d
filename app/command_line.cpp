#include "app/command_line.hpp"

#include <charconv>
#include <optional>
#include <cstdio>
#include <sstream>

#include "app/commands.hpp"

namespace flapsim::app {
namespace {

constexpr std::size_t kNameColumn = 30;  // where option descriptions start

std::string lines_joined(const std::string& text, const char* separator) {
  std::string out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out += (out.empty() ? "" : separator) + line;
  return out;
}

CLI::Validator integer_check(long long min, std::optional<long long> max) {
  const std::string range = max ? "in " + std::to_string(min) + " .. " + std::to_string(*max)
                                : ">= " + std::to_string(min);
  return CLI::Validator(
      [min, max, range](std::string& text) -> std::string {
        long long value = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (ec != std::errc() || end != text.data() + text.size() || value < min || (max && value > *max))
          return "expected an integer " + range + ", got '" + text + "'";
        return {};
      },
      "");  // no description: the help names the type ("N") and the option's text the range
}

}  // namespace

std::string wrap_text(const std::string& text, std::size_t width, std::size_t indent) {
  const std::size_t room = width > indent ? width - indent : 1;
  std::string out;
  std::istringstream paragraphs(text);
  bool first_line = true;
  for (std::string paragraph; std::getline(paragraphs, paragraph);) {
    std::istringstream words(paragraph);
    std::string line;
    const auto flush = [&] {
      out += (first_line ? "" : "\n" + std::string(indent, ' ')) + line;
      first_line = false;
      line.clear();
    };
    for (std::string word; words >> word;) {
      if (!line.empty() && line.size() + 1 + word.size() > room) flush();
      line += (line.empty() ? "" : " ") + word;
    }
    flush();  // an empty paragraph keeps its blank line
  }
  return out;
}

HelpFormatter::HelpFormatter() { column_width(kNameColumn); }

std::string HelpFormatter::make_option_name(const CLI::Option* opt, bool is_positional) const {
  if (is_positional) return opt->get_name(true, false);
  std::string names;
  for (const std::string& s : opt->get_snames()) names += (names.empty() ? "-" : ",-") + s;
  for (const std::string& l : opt->get_lnames()) names += (names.empty() ? "--" : ",--") + l;
  return names;
}

std::string HelpFormatter::make_option(const CLI::Option* opt, bool is_positional) const {
  std::string left = "  " + make_option_name(opt, is_positional) + make_option_opts(opt);
  const std::string description = make_option_desc(opt);
  if (description.empty()) return left + "\n";
  left += left.size() < kNameColumn ? std::string(kNameColumn - left.size(), ' ') : "\n" + std::string(kNameColumn, ' ');
  return left + wrap_text(description, kHelpColumns, kNameColumn) + "\n";
}

std::string HelpFormatter::make_description(const CLI::App* app) const {
  const std::string description = CLI::Formatter::make_description(app);
  return description.empty() ? description : wrap_text(description, kHelpColumns, 0) + "\n";
}

std::string HelpFormatter::make_subcommand(const CLI::App* sub) const {
  std::string left = "  " + sub->get_display_name(true);
  left += left.size() < kNameColumn ? std::string(kNameColumn - left.size(), ' ') : "\n" + std::string(kNameColumn, ' ');
  return left + wrap_text(sub->get_description(), kHelpColumns, kNameColumn) + "\n";
}

CLI::Validator integer_at_least(long long min) { return integer_check(min, std::nullopt); }
CLI::Validator integer_in(long long min, long long max) { return integer_check(min, max); }

CLI::Option* add_output_option(CLI::App* cmd, std::filesystem::path& dir, const std::string& default_dir) {
  return cmd->add_option("-o,--output", dir, "Output directory (default: " + default_dir + ")")->type_name("DIR");
}

CLI::Option* add_quiet_flag(CLI::App* cmd, bool& quiet) {
  return cmd->add_flag("-q,--quiet", quiet, "No progress bar or lines, no closing line");
}

CLI::Option* add_threads_option(CLI::App* cmd, int& threads) {
  return cmd->add_option("--threads", threads, "OpenMP threads of the solver (default: every core)")
      ->check(integer_in(1, 4096))
      ->type_name("N");
}

CLI::Option* add_size_option(CLI::App* cmd, std::string& size, const std::string& what) {
  return cmd->add_option("--size", size, what + " size WIDTHxHEIGHT in pixels")->capture_default_str()->type_name("WxH");
}

CLI::Option* add_gl_option(CLI::App* cmd, std::string& gl) {
  return cmd->add_option("--gl", gl, "OpenGL backend: osmesa, egl or auto (OSMesa, then EGL)")
      ->capture_default_str()
      ->type_name("API");
}

int report_parse_error(const CLI::App& app, const CLI::ParseError& error) {
  if (error.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(error);  // help, version
  std::string command = "flapsim";
  for (const CLI::App* sub = &app; !sub->get_subcommands().empty(); sub = sub->get_subcommands().back())
    command += " " + sub->get_subcommands().back()->get_name();
  std::fprintf(stderr, "flapsim: error: %s; see '%s --help'\n", lines_joined(error.what(), "; ").c_str(),
               command.c_str());
  return kExitInputError;
}

}  // namespace flapsim::app
