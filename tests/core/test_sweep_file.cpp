// The sweep file (core/case/input/sweep_file.hpp): the keys in the file's order, the cases of grid and
// zip mode, and the bad inputs of issue 17 (an empty [vary], a value that is no list, lists of unequal
// length in zip mode, an unknown key) named by file, line and key.
#include <gtest/gtest.h>

#include "core/case/input/sweep_file.hpp"
#include "tests/core/test_case_files.hpp"

namespace flapsim {
namespace {

using testing::input_error;

SweepSpec sweep(const std::string& text) { return parse_sweep(text, "/s/sweep.toml"); }

TEST(SweepFile, KeysKeepTheFilesOrderAndAGridRunsTheLastFastest) {
  const SweepSpec s = sweep("case = \"plate.toml\"\n[vary]\n\"lattice.spanwise\" = [2, 4]\nflow.speed = [3.0, 4.5, 5.0]\n");
  EXPECT_EQ(s.case_file, "/s/plate.toml");
  EXPECT_EQ(s.mode, SweepMode::grid);
  ASSERT_EQ(s.vary.size(), 2u);
  EXPECT_EQ(s.vary[0].key, "lattice.spanwise");  // a quoted key and a dotted one, in the file's order
  EXPECT_EQ(s.vary[1].key, "flow.speed");
  EXPECT_EQ(s.plot, (std::vector<std::string>{"mean_CL", "mean_CD"}));
  const std::vector<SweepCase> cases = sweep_cases(s);
  ASSERT_EQ(cases.size(), 6u);
  EXPECT_EQ(cases[1].values, (std::vector<std::string>{"2", "4.5"}));
  EXPECT_EQ(cases[3].values, (std::vector<std::string>{"4", "3"}));
  EXPECT_EQ(cases[5].index, 5);
  EXPECT_EQ(cases[5].overrides["lattice.spanwise"].value<int>(), 4);
  EXPECT_EQ(cases[5].overrides["flow.speed"].value<double>(), 5.0);
}

TEST(SweepFile, AZipRunsTheIthValuesTogether) {
  const SweepSpec s = sweep("case = \"plate.toml\"\nmode = \"zip\"\nplot = [\"mean_Fz\", \"work\"]\n[vary]\n"
                            "flow.speed = [3.0, 4.0]\nwake.model = [\"none\", \"free\"]\n");
  EXPECT_EQ(s.plot, (std::vector<std::string>{"mean_Fz", "work"}));
  const std::vector<SweepCase> cases = sweep_cases(s);
  ASSERT_EQ(cases.size(), 2u);
  EXPECT_EQ(cases[0].values, (std::vector<std::string>{"3", "none"}));
  EXPECT_EQ(cases[1].values, (std::vector<std::string>{"4", "free"}));
}

TEST(SweepFile, AValueIsWrittenAsTheFileGaveIt) {
  EXPECT_EQ(sweep_value_text(toml::value<double>(0.1)), "0.1");
  EXPECT_EQ(sweep_value_text(toml::value<std::int64_t>(12)), "12");
  EXPECT_EQ(sweep_value_text(toml::value<bool>(true)), "true");
  EXPECT_EQ(sweep_value_text(toml::value<std::string>("free")), "free");
  EXPECT_EQ(sweep_value_text(toml::array{50.0, 10.0}), "[ 50.0, 10.0 ]");
}

TEST(SweepFile, BadSweepsAreNamedByFileLineAndKey) {
  EXPECT_EQ(input_error([] { sweep("case = \"p.toml\"\n[vary]\n"); }),
            "/s/sweep.toml:2: [vary]: expected at least one dotted case key with a list of values, such as "
            "\"flow.speed\" = [3.0, 4.0]");
  EXPECT_EQ(input_error([] { sweep("case = \"p.toml\"\n[vary]\nflow.speed = 3.0\n"); }),
            "/s/sweep.toml:3: [vary] flow.speed: expected a non-empty list of the values the key takes, such as [3.0, 4.0]");
  EXPECT_EQ(input_error([] { sweep("case = \"p.toml\"\n[vary]\nflow.speed = []\n"); }),
            "/s/sweep.toml:3: [vary] flow.speed: expected a non-empty list of the values the key takes, such as [3.0, 4.0]");
  EXPECT_EQ(input_error([] { sweep("case = \"p.toml\"\nmode = \"zip\"\n[vary]\nflow.speed = [3.0, 4.0]\n"
                                   "lattice.spanwise = [2, 4, 6]\n"); }),
            "/s/sweep.toml:5: [vary] lattice.spanwise: 3 values, but flow.speed has 2 (mode = \"zip\" runs the i-th "
            "values together)");
  EXPECT_EQ(input_error([] { sweep("case = \"p.toml\"\nmdoe = \"zip\"\n[vary]\nflow.speed = [3.0]\n"); }),
            "/s/sweep.toml:2: unknown key 'mdoe' (did you mean 'mode'?)");
  EXPECT_EQ(input_error([] { sweep("case = \"p.toml\"\n"); }), "/s/sweep.toml: [vary]: missing required section");
  const std::string no_case = input_error([] { sweep("[vary]\nflow.speed = [3.0]\n"); });
  EXPECT_NE(no_case.find("case: missing required key"), std::string::npos) << no_case;
  const std::string mode = input_error([] { sweep("case = \"p.toml\"\nmode = \"cross\"\n[vary]\nflow.speed = [3.0]\n"); });
  EXPECT_EQ(mode.rfind("/s/sweep.toml:2: mode: expected one of", 0), 0u) << mode;
  const std::string plot = input_error([] { sweep("case = \"p.toml\"\nplot = [\"lift\"]\n[vary]\nflow.speed = [3.0]\n"); });
  EXPECT_EQ(plot.rfind("/s/sweep.toml:2: plot: expected names of sweep.csv's output columns", 0), 0u) << plot;
  EXPECT_NE(plot.find("got \"lift\""), std::string::npos) << plot;
}

TEST(SweepFile, AGridOfTooManyCasesIsRefused) {
  std::string values = "[0";
  for (int v = 1; v <= 100; ++v) values += ", " + std::to_string(v);
  values += "]";  // 101 values
  EXPECT_EQ(input_error([&] { sweep("case = \"p.toml\"\n[vary]\nflow.speed = " + values + "\ntime.steps = " + values + "\n"); }),
            "/s/sweep.toml:4: [vary] time.steps: expected at most 10000 cases in the sweep, got 10201");
}

// mode = "refine" (docs/sweeps.md): one refinable key, at least 3 levels, coarse to fine by one ratio.
TEST(SweepFile, ARefineSweepHasOneRatioAndRefusesWhatCannotBeRefined) {
  EXPECT_EQ(sweep("case = \"p.toml\"\nmode = \"refine\"\n[vary]\nlattice.chordwise = [2, 4, 8]\n").refinement_ratio, 2.0);
  EXPECT_DOUBLE_EQ(sweep("case = \"p.toml\"\nmode = \"refine\"\n[vary]\ntime.dt = [0.009, 0.003, 0.001]\n").refinement_ratio,
                   3.0);
  const std::string head = "case = \"p.toml\"\nmode = \"refine\"\n[vary]\n";
  EXPECT_EQ(input_error([&] { sweep(head + "lattice.chordwise = [2, 4, 8]\nlattice.spanwise = [2, 4, 8]\n"); }),
            "/s/sweep.toml:5: [vary] lattice.spanwise: mode = \"refine\" refines one key, and lattice.chordwise is that key");
  EXPECT_EQ(input_error([&] { sweep(head + "lattice.chordwise = [2, 4]\n"); }),
            "/s/sweep.toml:4: [vary] lattice.chordwise: expected at least 3 levels, coarse to fine, for Richardson's "
            "order and extrapolation, got 2");
  EXPECT_EQ(input_error([&] { sweep(head + "flow.speed = [2.0, 4.0, 8.0]\n"); }),
            "/s/sweep.toml:4: [vary] flow.speed: mode = \"refine\" refines lattice.chordwise, lattice.spanwise, "
            "time.dt or time.steps_per_cycle, not this key");
  EXPECT_EQ(input_error([&] { sweep(head + "lattice.spanwise = [2, 4, 12]\n"); }),
            "/s/sweep.toml:4: [vary] lattice.spanwise: expected levels refined by one ratio, got 2 then 3");
  EXPECT_EQ(input_error([&] { sweep(head + "time.dt = [0.001, 0.002, 0.004]\n"); }),
            "/s/sweep.toml:4: [vary] time.dt: expected the levels coarse to fine (dt shrinking), got a ratio of 0.5");
}

}  // namespace
}  // namespace flapsim
