// Case overrides (core/case/input/case_overrides.hpp): dotted keys set over a case file's values before
// any section is read, so the case format's own rules check them, and a message names the override.
#include <gtest/gtest.h>

#include "core/case/input/case_overrides.hpp"
#include "tests/core/test_case_files.hpp"

namespace flapsim {
namespace {

using testing::input_error;

const char* kCase = R"(name = "plate"
[flow]
speed = 3.0
[wing]
span = 0.6
chord = 0.1
[time]
dt = 0.001
steps = 4
)";

CaseSpec with(const CaseOverrides& overrides) { return parse_case(kCase, "/cases/plate.toml", overrides); }

TEST(CaseOverrides, SetAFileValueOrAKeyTheFileLeftOut) {
  const CaseSpec c = with(toml::table{{"flow.speed", 4.5}, {"flow.density", 1.0}, {"time.steps", 7}});
  EXPECT_EQ(c.flow.speed, 4.5);
  EXPECT_EQ(c.flow.density, 1.0);
  EXPECT_EQ(c.time.steps, 7);
  EXPECT_EQ(c.wing.chord, 0.1);  // untouched
}

TEST(CaseOverrides, MakeTheSectionsOnTheirPath) {
  const CaseSpec c = with(toml::table{{"lattice.spanwise", 3}, {"wake.model", "none"}});
  EXPECT_EQ(c.lattice.n_span, 3);
  EXPECT_EQ(c.wake.model, WakeModel::none);
}

TEST(CaseOverrides, TheCaseRulesNameTheOverride) {
  EXPECT_EQ(input_error([] { with(toml::table{{"flow.speed", -1.0}}); }),
            "/cases/plate.toml: override flow.speed: expected a number in [0, 10000] (m/s; 0: hover), got -1");
  EXPECT_EQ(input_error([] { with(toml::table{{"flow.speed", "fast"}}); }),
            "/cases/plate.toml: override flow.speed: expected a number, got the string \"fast\"");
  EXPECT_EQ(input_error([] { with(toml::table{{"lattice.spanwise", 2.5}}); }),
            "/cases/plate.toml: override lattice.spanwise: expected an integer, got the number 2.5");
}

// The case format's limits (case_spec.hpp, lattice.hpp) bound an override as they bound the file's value:
// the same problem, the override named in place of the file's line.
TEST(CaseOverrides, TheCaseLimitsBoundAnOverride) {
  const auto file_error = [](const std::string& from, const std::string& to) {  // the value in the file instead
    std::string text(kCase);
    text.replace(text.find(from), from.size(), to);
    return input_error([&] { parse_case(text, "/cases/plate.toml"); });
  };
  EXPECT_EQ(input_error([] { with(toml::table{{"time.steps", 20'000'000}}); }),
            "/cases/plate.toml: override time.steps: expected an integer in [1, 10000000], got 20000000");
  EXPECT_EQ(file_error("steps = 4", "steps = 20000000"),
            "/cases/plate.toml:9: [time] steps: expected an integer in [1, 10000000], got 20000000");
  EXPECT_EQ(input_error([] { with(toml::table{{"flow.speed", 1e5}}); }),
            "/cases/plate.toml: override flow.speed: expected a number in [0, 10000] (m/s; 0: hover), got 100000");
  EXPECT_EQ(file_error("speed = 3.0", "speed = 1e5"),
            "/cases/plate.toml:3: [flow] speed: expected a number in [0, 10000] (m/s; 0: hover), got 100000");
  EXPECT_EQ(input_error([] { with(toml::table{{"lattice.spanwise", 5000}}); }),
            "/cases/plate.toml: override lattice.spanwise: expected an integer in [1, 1000], got 5000");
  EXPECT_EQ(input_error([] { with(toml::table{{"wake.model", "particles"}, {"wake.viscosity", 2.0}}); }),
            "/cases/plate.toml: override wake.viscosity: expected a number in [0, 1] (kinematic viscosity, m^2/s), got 2");
}

TEST(CaseOverrides, AnUnknownKeyOrSectionIsNamedWithTheNearestValidOne) {
  EXPECT_EQ(input_error([] { with(toml::table{{"flow.sped", 4.0}}); }),
            "/cases/plate.toml: override flow.sped: unknown key 'sped' (did you mean 'speed'?)");
  EXPECT_EQ(input_error([] { with(toml::table{{"flwo.speed", 4.0}}); }),
            "/cases/plate.toml: override flwo.speed: [flwo]: unknown section (did you mean [flow]?)");
}

TEST(CaseOverrides, AKeyMustBeADottedPathThroughSections) {
  EXPECT_EQ(input_error([] { with(toml::table{{"flow.speed.x", 1.0}}); }),
            "/cases/plate.toml: override flow.speed.x: 'flow.speed' is a value in the case, not a section");
  EXPECT_EQ(input_error([] { with(toml::table{{"flow..speed", 1.0}}); }),
            "/cases/plate.toml: override flow..speed: expected a dotted case key such as \"flow.speed\"");
}

// The file's own mistakes keep their file:line, overrides or not.
TEST(CaseOverrides, TheFilesOwnErrorsKeepTheirLine) {
  const std::string bad = std::string(kCase) + "[lattice]\nspanwise = 0\n";
  EXPECT_EQ(input_error([&] { parse_case(bad, "/cases/plate.toml", toml::table{{"flow.speed", 4.0}}); }),
            "/cases/plate.toml:11: [lattice] spanwise: expected an integer in [1, 1000], got 0");
}

}  // namespace
}  // namespace flapsim
