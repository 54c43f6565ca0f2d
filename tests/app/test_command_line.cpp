// The command line's own logic, without running the program: help text wrapping, option checks, and the
// default output directory a case's name makes (app/command_line.hpp, app/output_dir.hpp).
#include <gtest/gtest.h>

#include <string>

#include "app/command_line.hpp"
#include "app/output_dir.hpp"
#include "core/common/errors.hpp"

namespace flapsim::app {
namespace {

TEST(CommandLine, WrapsAtTheWidthAndIndentsTheFollowingLines) {
  const std::string text = "one two three four five six";
  EXPECT_EQ(wrap_text(text, 14, 0), "one two three\nfour five six");
  EXPECT_EQ(wrap_text(text, 14, 4), "one two\n    three four\n    five six");  // 10 columns after the indent
  EXPECT_EQ(wrap_text("a-very-long-word x", 6, 0), "a-very-long-word\nx");     // a word is never cut
  EXPECT_EQ(wrap_text("first\nsecond", 80, 2), "first\n  second");
}

// An integer option's check, as CLI11 runs it: its message, and a number outside int that CLI11 never sees.
std::string check(const CLI::Validator& v, std::string value) { return v(value); }

TEST(CommandLine, IntegerOptionsSayWhatTheyExpect) {
  EXPECT_EQ(check(integer_at_least(1), "3"), "");
  EXPECT_EQ(check(integer_at_least(1), "0"), "expected an integer >= 1, got '0'");
  EXPECT_EQ(check(integer_at_least(1), "2.5"), "expected an integer >= 1, got '2.5'");
  EXPECT_EQ(check(integer_in(0, 65535), "70000"), "expected an integer in 0 .. 65535, got '70000'");
  EXPECT_EQ(check(integer_in(0, 65535), "-1"), "expected an integer in 0 .. 65535, got '-1'");
  EXPECT_EQ(check(integer_in(0, 65535), "99999999999999999999"), "expected an integer in 0 .. 65535, got "
                                                                  "'99999999999999999999'");
}

TEST(OutputDir, ANameIsOneSafeFileNameUnderOut) {
  EXPECT_EQ(safe_file_name("manduca_forced"), "manduca_forced");
  EXPECT_EQ(safe_file_name("../../x"), "x");              // no way out of out/
  EXPECT_EQ(safe_file_name("/etc/cron.d/job"), "etc_cron.d_job");  // nor anywhere else
  EXPECT_EQ(safe_file_name(std::string("a\0b", 3)), "a_b");  // TOML allows "\u0000"
  EXPECT_EQ(safe_file_name("Manduca sexta, 3.36 m/s"), "Manduca_sexta_3.36_m_s");
  EXPECT_EQ(safe_file_name(".hidden"), "hidden");
  EXPECT_EQ(safe_file_name("Sphinx \xc3\xa9t\xc3\xa9"), "Sphinx_t_");  // UTF-8 bytes are not kept
  EXPECT_EQ(safe_file_name(std::string(300, 'a')).size(), 100u);
  for (const char* nothing : {"", ".", "..", "/", "../..", "..."}) EXPECT_EQ(safe_file_name(nothing), "") << nothing;
}

TEST(OutputDir, OutputOptionWinsAndAnEmptyNameIsRefused) {
  EXPECT_EQ(output_dir("mine", "", "case.toml"), "mine");
  EXPECT_EQ(output_dir("", "tiny", "case.toml"), std::filesystem::path("out/tiny"));
  try {
    output_dir("", "", "case.toml");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "case.toml: name: \"\" makes no directory name under out/; give it a name of "
                                     "letters and digits, or give -o DIR");
  }
  EXPECT_EQ(output_dir("", std::string("\0", 1), "case.toml"), std::filesystem::path("out/_"));
}

}  // namespace
}  // namespace flapsim::app
