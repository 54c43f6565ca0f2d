// `flapsim check` and `flapsim run` as a user meets them: exit statuses, the one-line error, the output
// directory and its files (docs/case-format.md, docs/outputs.md).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/output/snapshot_file.hpp"
#include "tests/render/command_test.hpp"

namespace fs = std::filesystem;

namespace {

std::string read_all(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

using flapsim::test_support::lines_of;

struct Result {
  int status = -1;
  std::string out, err;
};

// A scratch directory for one test, removed at the end.
class Cli : public ::testing::Test {
 protected:
  Cli() {
    std::random_device rd;
    dir_ = fs::temp_directory_path() / ("flapsim-cli-" + std::to_string(rd()) + std::to_string(rd()));
    fs::create_directories(dir_);
  }
  ~Cli() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  const fs::path& dir() const { return dir_; }
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }

  // Runs `flapsim <args>` in the scratch directory with stdout and stderr captured; stdin and stderr are
  // not terminals. `environment`: NAME=VALUE words to set for it.
  Result flapsim(const std::string& args, const std::string& environment = "") const {
    const fs::path out = dir_ / ".stdout", err = dir_ / ".stderr";
    const std::string command = "cd '" + dir_.string() + "' && env " + environment + " '" + FLAPSIM_BINARY + "' " +
                                args + " </dev/null >'" +
                                out.string() + "' 2>'" + err.string() + "'";
    const int raw = std::system(command.c_str());
    Result r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = read_all(out);
    r.err = read_all(err);
    fs::remove(out);
    fs::remove(err);
    return r;
  }

  // Nothing but the captured-output files and `keep` may be in `dir` (the scratch directory unless said:
  // no output or staging directory left behind).
  void expect_no_output_besides(const std::vector<std::string>& keep, fs::path dir = {}) const {
    for (const auto& entry : fs::directory_iterator(dir.empty() ? dir_ : dir)) {
      const std::string name = entry.path().filename().string();
      EXPECT_TRUE(std::find(keep.begin(), keep.end(), name) != keep.end()) << "left behind: " << name;
    }
  }

 private:
  fs::path dir_;
};

// A case that runs in well under a second: a heaving wing pair of 2 x 3 panels with a free wake.
const std::string kTiny = R"(name = "tiny"
[flow]
speed = 5.0
alpha_deg = 4.0
[wing]
span = 0.4
chord = 0.1
symmetric = true
[lattice]
chordwise = 2
spanwise = 3
[motion]
kind = "heave"
frequency_hz = 8.0
amplitude = 0.01
[wake]
model = "free"
[time]
steps_per_cycle = 8
steps = 12
)";

TEST_F(Cli, CheckAcceptsEveryShippedCase) {
  int cases = 0;
  for (const auto& entry : fs::directory_iterator(FLAPSIM_CASES_DIR)) {
    if (entry.path().extension() != ".toml") continue;
    ++cases;
    const Result r = flapsim("check '" + entry.path().string() + "'");
    EXPECT_EQ(r.status, 0) << entry.path() << ": " << r.err;
    for (const std::string& line : lines_of(r.err))  // what the run would warn of before step 0, if anything
      EXPECT_EQ(line.rfind("flapsim: warning: ", 0), 0u) << entry.path() << ": " << line;
    EXPECT_NE(r.out.find("planform  "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("time      dt "), std::string::npos) << r.out;
  }
  EXPECT_GE(cases, 8);  // peer_flap, fixed_rectangle, heave, pitch, flap_table, manduca_{forced,free,nowake}
}

TEST_F(Cli, CheckPrintsWhatThePeerCaseDescribes) {
  const Result r = flapsim(std::string("check '") + FLAPSIM_CASES_DIR + "/peer_flap.toml'");
  ASSERT_EQ(r.status, 0) << r.err;
  // 2 x 0.0484 m x 0.0184 m; 6 x 12 panels on each of two wings; 149 steps of 9.127e-4 s.
  EXPECT_NE(r.out.find("span 0.0484 m per wing, root chord 0.0184 m, area 0.00178112 m^2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("6 x 12 panels per wing (uniform x uniform), 144 in all"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("dt 0.0009127 s, 149 steps"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("wake      free"), std::string::npos) << r.out;
}

TEST_F(Cli, CheckCountsThePanelsOfEachPart) {
  // manduca_forehind_free.toml: the combined wing's 6 x 12 panels split between forewing and hindwing.
  const Result r = flapsim(std::string("check '") + FLAPSIM_CASES_DIR + "/manduca_forehind_free.toml'");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string key = "parts     right: forewing ";
  const auto at = r.out.find(key);
  ASSERT_NE(at, std::string::npos) << r.out;
  int fore = 0, hind = 0;
  ASSERT_EQ(std::sscanf(r.out.c_str() + at + key.size(), "%d panels, hindwing %d panels", &fore, &hind), 2) << r.out;
  EXPECT_EQ(fore + hind, 72);
  EXPECT_GT(hind, 0);
  EXPECT_GT(fore, hind);  // 72 % of the area
}

// One bad-input kind: the case (and any file beside it), and what the error line must say after
// "flapsim: error: <file>:<line>: ".
struct BadInput {
  const char* kind;
  std::string from, to;       // kTiny with `from` replaced by `to`
  std::string csv;            // written as k.csv beside the case if not empty
  std::string kinematics;     // written as k.toml beside the case if not empty
  const char* error_file;     // "case" or "k.csv"
  std::string message;        // the rest of the line, after "<file>:<line>: " ("<case>": the case file)
};

std::vector<BadInput> bad_inputs() {
  const std::string root_angles_csv = "kind = \"root_angles\"\nfrequency_hz = 8.0\ncsv = \"k.csv\"";
  // kTiny's wing pair as two [[wing]] tables, named `a` and `b`, at the same place; kTiny's motion is b's.
  const auto two_wings = [](const std::string& a, const std::string& b) {
    return "[lattice]\nchordwise = 2\nspanwise = 3\n[[wing]]\nname = \"" + a +
           "\"\nspan = 0.4\nchord = 0.1\nsymmetric = true\nmotion = {kind = \"heave\", frequency_hz = 8.0, "
           "amplitude = 0.01}\n[[wing]]\nname = \"" + b + "\"\nspan = 0.4\nchord = 0.1\nsymmetric = true\n[wing.motion]";
  };
  const std::string wing_and_motion = "[wing]\nspan = 0.4\nchord = 0.1\nsymmetric = true\n[lattice]\nchordwise = 2\nspanwise = 3\n[motion]";
  return {
      {"wing_names", wing_and_motion, two_wings("a", "a"), "", "", "case",
       "[wing[2]] name: \"a\" is already the name of a wing (<case>:9: [wing[1]] name)"},
      {"wings_overlap", wing_and_motion, two_wings("a", "b"), "", "", "case",
       // Coincident: wing 2's first control point (3/4 of the first 0.05 m panel, mid-span of the first 0.2 / 3
       // m strip) lies on wing 1's first panel.
       "[wing[2]] name: wing 1 'a' and wing 2 'b' overlap at t = 0 s: panel (chordwise 1, spanwise 1) of the first "
       "meets panel (chordwise 1, spanwise 1) of the second near (0.0375, 0.0333333, 0) m"},
      {"wing_tables_and_motion", "[wing]\n", "[[wing]]\nname = \"a\"\n", "", "", "case",
       "motion: with [[wing]] tables each wing has its own [wing.motion]; remove [motion]"},
      {"unknown_key", "alpha_deg", "alpah_deg", "", "", "case", "[flow] unknown key 'alpah_deg' (did you mean 'alpha_deg'?)"},
      {"missing_key", "chord = 0.1\n", "", "", "", "case", "[wing] chord: missing required key (expected a number in [1e-06, 1000], m)"},
      {"wrong_type", "speed = 5.0", "speed = \"fast\"", "", "", "case", "[flow] speed: expected a number, got the string \"fast\""},
      {"speed", "speed = 5.0", "speed = -1", "", "", "case", "[flow] speed: expected a number in [0, 10000] (m/s; 0: hover), got -1"},
      {"sections_order", "span = 0.4\nchord = 0.1",
       "sections = [{y = 0.0, chord = 0.1}, {y = 0.2, chord = 0.05}, {y = 0.1, chord = 0.05}]", "", "", "case",
       "[wing] sections: section 3: y = 0.1 is not above the previous section's y = 0.2: y increases strictly from the root"},
      {"section_chord", "span = 0.4\nchord = 0.1", "sections = [{y = 0.0, chord = 0.1}, {y = 0.2, chord = 0}]", "", "",
       "case", "[wing.sections[2]] chord: expected a number in [1e-06, 1000] (m), got 0"},
      {"section_panels", "span = 0.4\nchord = 0.1\nsymmetric = true\n[lattice]\nchordwise = 2\nspanwise = 3",
       "sections = [{y = 0.0, chord = 0.1}, {y = 0.1, chord = 0.08}, {y = 0.2, chord = 0.05}]\n[lattice]\n"
       "chordwise = 2\nspanwise = 1001", "", "", "case", "[lattice] spanwise: expected an integer in [1, 1000], got 1001"},
      {"parts_one", "symmetric = true", "symmetric = true\nparts = [{ name = \"fore\", planform = \"moth_forewing\" }]", "",
       "", "case", "[wing] parts: expected two or more parts (one part is the wing itself)"},
      {"parts_planform", "symmetric = true",
       "symmetric = true\nparts = [{ name = \"a\", planform = \"rectangle\" }, { name = \"b\", planform = \"moth_hindwing\" }]",
       "", "", "case", "[wing.parts[1]] planform: expected a planform with an outline of its own: moth_forewing or moth_hindwing"},
      {"parts_name", "symmetric = true",
       "symmetric = true\nparts = [{ name = \"a b\", planform = \"moth_forewing\" }, { name = \"b\", planform = \"moth_hindwing\" }]",
       "", "", "case",
       "[wing.parts[1]] name: expected 1 to 64 letters, digits, '_' or '-' (it names the part in wings.csv), got \"a b\""},
      {"parts_twice", "symmetric = true",
       "symmetric = true\nparts = [{ name = \"a\", planform = \"moth_forewing\" }, { name = \"a\", planform = \"moth_hindwing\" }]",
       "", "", "case", "[wing.parts[2]] name: a part named \"a\" is given twice"},
      {"parts_cover", "symmetric = true",
       "symmetric = true\nparts = [{ name = \"a\", planform = \"moth_forewing\" }, { name = \"b\", planform = \"moth_hindwing\" }]",
       // The moth's parts on the 0.2 m x 0.1 m rectangle: the first panel's centre, (0.025, 0.033) m, lies behind the
       // moth's trailing edge (x = 0.015 m at that station).
       "", "", "case", "[wing] parts: panel (chordwise 1, spanwise 1) lies in none of the parts; expected parts that cover the wing"},
      {"parts_wing_name", wing_and_motion,
       two_wings("a", "b").replace(two_wings("a", "b").find("name = \"a\"\n") + 11, 0,
                                   "parts = [{ name = \"b\", planform = \"moth_forewing\" }, { name = \"c\", planform = \"moth_hindwing\" }]\n"),
       "", "", "case", "[wing[2]] name: \"b\" is already the name of a part of a wing (<case>:9: [wing[1]] name)"},
      {"camber_name", "symmetric = true", "symmetric = true\ncamber = \"naca24x2\"", "", "", "case",
       "[wing] camber: unknown camber 'naca24x2': expected a NACA 4-digit name such as \"naca2412\" or a table of (x/c, z/c)"},
      {"camber_table", "symmetric = true",
       "symmetric = true\ncamber = {x_c = [0.0, 0.6, 0.5, 1.0], z_c = [0.0, 0.02, 0.02, 0.0]}", "", "", "case",
       "[wing] camber: camber point 3 (0.5, 0.02): x/c must increase strictly along the table (previous x/c 0.6)"},
      {"density", "alpha_deg = 4.0", "density = -1.2", "", "", "case", "[flow] density: expected a number in [1e-06, 10000] (kg/m^3), got -1.2"},
      {"dt", "steps_per_cycle = 8", "dt = -0.001", "", "", "case", "[time] dt: expected a number in [1e-09, 1e+06] (s), got -0.001"},
      {"steps", "steps = 12", "steps = 0", "", "", "case", "[time] steps: expected an integer in [1, 10000000], got 0"},
      {"chordwise", "chordwise = 2", "chordwise = 0", "", "", "case", "[lattice] chordwise: expected an integer in [1, 1000], got 0"},
      {"spanwise", "spanwise = 3", "spanwise = 0", "", "", "case", "[lattice] spanwise: expected an integer in [1, 1000], got 0"},
      {"viscosity", "model = \"free\"", "model = \"particles\"\nviscosity = -1e-5", "", "", "case",
       "[wake] viscosity: expected a number in [0, 1] (kinematic viscosity, m^2/s), got -1e-05"},
      {"tree_theta", "model = \"free\"", "model = \"particles\"\ntree_theta = 1.5", "", "", "case",
       "[wake] tree_theta: expected an opening angle in (0, 1], got 1.5"},
      {"lattice_rows", "model = \"free\"", "model = \"particles\"\nlattice_rows = 0", "", "", "case",
       "[wake] lattice_rows: expected an integer in [1, 10000000], got 0"},
      {"dt_and_steps_per_cycle", "steps_per_cycle = 8", "steps_per_cycle = 8\ndt = 0.01", "", "", "case",
       "[time] steps_per_cycle: give either dt or steps_per_cycle, not both"},
      {"csv_time_back", "kind = \"heave\"\nfrequency_hz = 8.0\namplitude = 0.01", root_angles_csv,
       "t_over_T,psi_deg,theta_deg,phi_deg\n0,0,0,0\n0.1,0,0,1\n0.2,0,0,2\n0.15,0,0,3\n", "", "k.csv",
       "t_over_T: expected strictly increasing values, got 0.15 after 0.2"},
      {"csv_gap", "kind = \"heave\"\nfrequency_hz = 8.0\namplitude = 0.01", root_angles_csv,
       "t_over_T,psi_deg,theta_deg,phi_deg\n0,0,0,0\n0.1,0,0,1\n0.4,0,0,2\n", "", "k.csv",
       "t_over_T: gap of 0.3 of the period before this row (at most 1/8 allowed)"},
      {"period_mismatch", "kind = \"heave\"\nfrequency_hz = 8.0\namplitude = 0.01",
       "kind = \"root_angles\"\nfrequency_hz = 8.0\nfile = \"k.toml\"", "", "frequency_hz = 22.2\n[phi_deg]\nsin = [50]\n",
       "case", "[motion] frequency_hz: expected the kinematics file's 22.2 Hz (k.toml), got 8; leave the key out to use the file's"},
  };
}

TEST_F(Cli, EveryBadInputKindExitsTwoWithOneLineAndNoOutput) {
  for (const BadInput& bad : bad_inputs()) {
    SCOPED_TRACE(bad.kind);
    std::string text = kTiny;
    const auto at = text.find(bad.from);
    ASSERT_NE(at, std::string::npos) << bad.from;
    text.replace(at, bad.from.size(), bad.to);
    const fs::path case_file = write("case.toml", text);
    std::vector<std::string> inputs = {"case.toml"};
    if (!bad.csv.empty()) write("k.csv", bad.csv), inputs.push_back("k.csv");
    if (!bad.kinematics.empty()) write("k.toml", bad.kinematics), inputs.push_back("k.toml");
    const std::string error_file = std::string(bad.error_file) == "case" ? case_file.string() : (dir() / bad.error_file).string();

    for (const std::string command : {"check", "run"}) {
      SCOPED_TRACE(command);
      const std::string args = command + " '" + case_file.string() + "'" +
                               (command == "run" ? " -o '" + (dir() / "out").string() + "'" : "");
      const Result r = flapsim(args);
      EXPECT_EQ(r.status, 2);
      EXPECT_EQ(r.out, "");
      const auto lines = lines_of(r.err);
      ASSERT_EQ(lines.size(), 1u) << r.err;
      const std::string prefix = "flapsim: error: " + error_file + ":";
      EXPECT_EQ(lines[0].rfind(prefix, 0), 0u) << lines[0];
      const std::string tail = lines[0].substr(std::min(lines[0].size(), lines[0].find(": ", prefix.size()) + 2));
      std::string message = bad.message;
      if (const auto at = message.find("<case>"); at != std::string::npos) message.replace(at, 6, case_file.string());
      EXPECT_EQ(tail, message) << lines[0];
      expect_no_output_besides(inputs);  // no out/, no staging directory
    }
    for (const auto& f : inputs) fs::remove(dir() / f);
  }
}

TEST_F(Cli, RunWritesForcesSnapshotsAndSummary) {
  const fs::path case_file = write("tiny.toml", kTiny), out = dir() / "result";
  const Result r = flapsim("run '" + case_file.string() + "' -o '" + out.string() + "' --threads 1");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");  // stderr is not a terminal: no progress bar
  EXPECT_EQ(r.out.rfind("tiny: 12 steps in ", 0), 0u) << r.out;

  const auto rows = lines_of(read_all(out / "forces.csv"));
  ASSERT_EQ(rows.size(), 13u);  // the header and steps 0..11
  EXPECT_EQ(rows[0], "step,t,Fx,Fy,Fz,Mx,My,Mz,L,D,Y,CL,CD,CY,power");
  EXPECT_EQ(rows[1].rfind("0,0.0,", 0), 0u) << rows[1];  // step an integer, t a float
  EXPECT_EQ(rows[12].rfind("11,0.171875,", 0), 0u) << rows[12];  // t = 11 / (8 Hz x 8 steps a cycle)
  for (const auto& row : rows) EXPECT_EQ(std::count(row.begin(), row.end(), ','), 14) << row;

  const auto j = nlohmann::json::parse(read_all(out / "summary.json"));
  EXPECT_EQ(j["case"]["name"], "tiny");
  EXPECT_EQ(j["case"]["file"], case_file.string());
  EXPECT_EQ(j["flapsim_version"], FLAPSIM_VERSION);
  EXPECT_EQ(j["status"], "ok");
  EXPECT_GT(j["wall_time_s"].get<double>(), 0.0);
  EXPECT_EQ(j["threads"], 1);
  EXPECT_EQ(j["steps"], 12);
  EXPECT_EQ(j["steps_completed"], 12);
  EXPECT_DOUBLE_EQ(j["dt"].get<double>(), 1.0 / 64);
  EXPECT_EQ(j["window"]["first_step"], 4);  // the last cycle: 8 steps
  EXPECT_EQ(j["window"]["last_step"], 11);
  for (const char* column : {"Fx", "Fy", "Fz", "Mx", "My", "Mz", "L", "D", "Y", "CL", "CD", "CY", "power"}) {
    EXPECT_TRUE(j["mean"][column].is_number()) << column;
    EXPECT_TRUE(j["rms"][column].is_number()) << column;
  }
  EXPECT_EQ(j["warnings"]["count"], 0);
  EXPECT_GT(j["mean"]["L"].get<double>(), 0.0);  // 4 degrees incidence: the pair lifts on average

  const flapsim::SnapshotReader frames(out / "snapshots.bin");
  ASSERT_EQ(frames.frames(), 12u);
  EXPECT_EQ(frames.metadata()["wings"].size(), 2u);  // the right wing and its mirror image
  const auto last = frames.frame(11);
  EXPECT_EQ(last.step, 11);
  ASSERT_NE(last.find("wing0.wake_nodes"), nullptr);
  EXPECT_EQ(last.find("wing0.wake_nodes")->dims, (std::vector<std::uint32_t>{12, 4, 3}));  // 11 rows + shed row
}

TEST_F(Cli, SameCaseAndThreadsGiveTheSameForces) {
  const fs::path case_file = write("tiny.toml", kTiny);
  for (const char* out : {"a", "b"})
    ASSERT_EQ(flapsim("run '" + case_file.string() + "' -q --threads 2 -o '" + (dir() / out).string() + "'").status, 0);
  EXPECT_EQ(read_all(dir() / "a" / "forces.csv"), read_all(dir() / "b" / "forces.csv"));
}

TEST_F(Cli, StepsOptionOverridesTheCaseAndQuietPrintsNothing) {
  const fs::path case_file = write("tiny.toml", kTiny), out = dir() / "short";
  const Result r = flapsim("run '" + case_file.string() + "' --quiet --no-snapshots --steps 3 -o '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "flapsim: warning: the run is shorter than one cycle: the statistics cover every step\n");  // quiet
                                                                                                        // or not
  EXPECT_EQ(lines_of(read_all(out / "forces.csv")).size(), 4u);
  EXPECT_FALSE(fs::exists(out / "snapshots.bin"));
  const auto j = nlohmann::json::parse(read_all(out / "summary.json"));
  EXPECT_EQ(j["steps"], 3);
  EXPECT_EQ(j["warnings"]["count"], 1);  // shorter than a cycle
}

TEST_F(Cli, StructureSectionIsCheckedAndAHeaveRunSaysItIgnoresIt) {
  const fs::path case_file = write("tiny.toml", kTiny + "[structure]\nmodel = \"moth\"\nmodes = 3\n");
  const Result check = flapsim("check '" + case_file.string() + "'");
  ASSERT_EQ(check.status, 0) << check.err;
  EXPECT_NE(check.out.find("paper dofs, membrane skin, 3 modes"), std::string::npos) << check.out;
  const fs::path out = dir() / "rigid";
  ASSERT_EQ(flapsim("run '" + case_file.string() + "' -q --steps 8 -o '" + out.string() + "'").status, 0);
  const auto j = nlohmann::json::parse(read_all(out / "summary.json"));
  ASSERT_EQ(j["warnings"]["count"], 1);
  EXPECT_EQ(j["warnings"]["messages"][0], "[structure] is used by root-angle motions only (inertial force, free wing): this run ignores it");
}

// A free moth pair, coarse and short, with the given [coupling] keys.
std::string free_wing(const std::string& coupling_keys) {
  return "name = \"free\"\n[flow]\nspeed = 3.36\n[wing]\nplanform = \"moth\"\nsymmetric = true\n[lattice]\n"
         "chordwise = 2\nspanwise = 4\n[motion]\nkind = \"root_angles\"\nfile = \"asset:kinematics/manduca_22hz.toml\"\n"
         "[time]\nsteps_per_cycle = 10\ncycles = 0.5\n[structure]\nmodel = \"moth\"\n[coupling]\nwing = \"free\"\n" +
         coupling_keys + "\n";
}

TEST_F(Cli, FreeWingStepThatDoesNotConvergeContinuesWithAWarning) {
  const fs::path case_file = write("free.toml", free_wing("max_iterations = 2\ntolerance = 1e-12")), out = dir() / "free";
  const Result r = flapsim("run '" + case_file.string() + "' -q -o '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(read_all(out / "summary.json"));
  EXPECT_EQ(j["wing_beat"]["coupling"]["nonconverged_steps"], 6);  // every one of the 6 steps
  bool warned = false;
  for (const auto& m : j["warnings"]["messages"])
    warned = warned || m.get<std::string>().rfind("6 steps did not converge; the first: step 0 ", 0) == 0;
  EXPECT_TRUE(warned) << j["warnings"];
  const auto rows = lines_of(read_all(out / "wing_beat.csv"));
  ASSERT_EQ(rows.size(), 7u);
  EXPECT_EQ(rows[1].substr(rows[1].size() - 4), ",2,0");  // iterations 2, not converged
}

TEST_F(Cli, FreeWingStepThatDoesNotConvergeCanStopTheRun) {
  const fs::path case_file = write("free.toml", free_wing("max_iterations = 2\ntolerance = 1e-12\non_nonconvergence = \"stop\"")),
                 out = dir() / "free";
  const Result r = flapsim("run '" + case_file.string() + "' -q -o '" + out.string() + "'");
  EXPECT_EQ(r.status, 3);
  const auto err = lines_of(r.err);
  ASSERT_EQ(err.size(), 3u) << r.err;  // the warnings before step 0 (the twist, half a beat), then the error
  EXPECT_EQ(err[0].rfind("flapsim: warning: [coupling] wing = \"free\": the prescribed twist", 0), 0u) << err[0];
  EXPECT_NE(err[2].find("step 0 (t = 0 s): the free-wing iteration did not converge in 2 iterations (tolerance 1e-12); "
                        "force increments "), std::string::npos) << err[2];
  const auto j = nlohmann::json::parse(read_all(out / "summary.json"));
  EXPECT_EQ(j["status"], "numerical_error");
  EXPECT_EQ(j["steps_completed"], 0);
  EXPECT_EQ(lines_of(read_all(out / "forces.csv")).size(), 1u);  // the header: nothing half-computed
}

// A wing a thousand times too soft, iterated without relaxation, diverges: the run stops (exit 3) naming
// the step and the iteration, and no file holds a NaN.
TEST_F(Cli, DivergingFreeWingIterationStopsWithoutNaNOutput) {
  std::string text = free_wing("relaxation = 1.0\nmax_iterations = 50");
  const std::string model = "model = \"moth\"\n";
  text.replace(text.find(model), model.size(), model + "stiffness_factor = 0.001\n");
  const fs::path case_file = write("soft.toml", text), out = dir() / "soft";
  const Result r = flapsim("run '" + case_file.string() + "' -q -o '" + out.string() + "'");
  EXPECT_EQ(r.status, 3);
  EXPECT_NE(r.err.find("flapsim: numerical error: step 0, free-wing iteration "), std::string::npos) << r.err;
  for (const char* f : {"forces.csv", "wing_beat.csv", "summary.json"}) {
    const std::string content = read_all(out / f);
    EXPECT_EQ(content.find("nan"), std::string::npos) << f;
    EXPECT_EQ(content.find("inf"), std::string::npos) << f;
  }
}

TEST_F(Cli, StructureThatDoesNotCoverThePlanformIsABadCase) {
  std::string text = free_wing("");
  text.replace(text.find("planform = \"moth\""), 17, "span = 0.3\nchord = 0.05");
  const fs::path case_file = write("cover.toml", text), out = dir() / "cover";
  const Result r = flapsim("run '" + case_file.string() + "' -q -o '" + out.string() + "'");
  EXPECT_EQ(r.status, 2);
  const auto err = lines_of(r.err);
  ASSERT_EQ(err.size(), 1u) << r.err;
  EXPECT_NE(err[0].find("cover.toml: [coupling] spline: aerodynamic point"), std::string::npos) << err[0];
  EXPECT_NE(err[0].find("the structural model does not cover the aerodynamic planform"), std::string::npos) << err[0];
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(Cli, NumericalFailureExitsThreeAndKeepsTheStepsBeforeIt) {
  const fs::path case_file = write("tiny.toml", kTiny), out = dir() / "failed";
  const Result r = flapsim("run '" + case_file.string() + "' --fault-step 5 -o '" + out.string() + "'");
  EXPECT_EQ(r.status, 3);
  const auto err = lines_of(r.err);
  ASSERT_EQ(err.size(), 1u) << r.err;
  EXPECT_EQ(err[0].rfind("flapsim: numerical error: step 5 (t = 0.078125 s): the loads are not finite; the 5 steps "
                         "before it are in ", 0), 0u) << err[0];
  const auto rows = lines_of(read_all(out / "forces.csv"));
  ASSERT_EQ(rows.size(), 6u);  // the header and steps 0..4
  EXPECT_EQ(rows[5].rfind("4,", 0), 0u);
  const auto j = nlohmann::json::parse(read_all(out / "summary.json"));
  EXPECT_EQ(j["status"], "numerical_error");
  EXPECT_EQ(j["steps_completed"], 5);
  EXPECT_EQ(flapsim::SnapshotReader(out / "snapshots.bin").frames(), 5u);
  expect_no_output_besides({"tiny.toml", "failed"});  // committed, no staging directory left
}

TEST_F(Cli, RunVtkWritesAFramePerStepWithTheRun) {
  const fs::path case_file = write("tiny.toml", kTiny), out = dir() / "vtk_run";
  const Result r = flapsim("run '" + case_file.string() + "' -q --steps 4 --vtk -o '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* file : {"run.pvd", "frame_00000.vtp", "frame_00003.vtp", "wake_00003.vtp"})
    EXPECT_TRUE(fs::exists(out / "vtk" / file)) << file;
  EXPECT_FALSE(fs::exists(out / "vtk" / "frame_00004.vtp"));
  EXPECT_FALSE(fs::exists(out / "vtk" / "structure.vtp"));  // a rectangle has no structural model
  const std::string pvd = read_all(out / "vtk" / "run.pvd");
  EXPECT_EQ(std::count(pvd.begin(), pvd.end(), '\n'), 5 + 2 * 4) << pvd;  // 5 lines of XML around 2 per step
  EXPECT_NE(read_all(out / "vtk" / "frame_00003.vtp").find("<AppendedData encoding=\"raw\">"), std::string::npos);
}

TEST_F(Cli, RunVtkAsciiWritesTheFramesAsText) {
  const fs::path case_file = write("tiny.toml", kTiny), out = dir() / "ascii_run";
  const Result r = flapsim("run '" + case_file.string() + "' -q --steps 2 --vtk-ascii -o '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* file : {"frame_00001.vtp", "wake_00001.vtp"}) {
    const std::string vtp = read_all(out / "vtk" / file);
    EXPECT_EQ(vtp.find("AppendedData"), std::string::npos) << file;
    EXPECT_NE(vtp.find("format=\"ascii\""), std::string::npos) << file;
  }
}

// `flapsim sweep` (docs/sweeps.md): the table, the cases and the plot, a run again that runs nothing, and a bad
// sweep refused in one line with nothing written.
TEST_F(Cli, SweepWritesATableTheCasesAndAPlotAndRunsNothingTwice) {
  write("tiny.toml", kTiny);
  write("sweep.toml", "case = \"tiny.toml\"\nplot = [\"mean_Fz\", \"reduced_frequency\"]\n[vary]\n"
                      "flow.speed = [4.0, 5.0, 6.0]\nmotion.frequency_hz = [8.0, 10.0]\n");
  const Result r = flapsim("sweep sweep.toml -o swept --jobs 2");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "sweep.toml: 6 cases (6 run now, 0 finished before), 0 failed -> swept\n");
  EXPECT_EQ(lines_of(r.err).size(), FLAPSIM_HAS_RENDER ? 6u : 7u) << r.err;  // a line a case (and no sweep.png)
  const auto rows = lines_of(read_all(dir() / "swept" / "sweep.csv"));
  ASSERT_EQ(rows.size(), 7u);
  EXPECT_EQ(rows[0].rfind("case,flow.speed,motion.frequency_hz,status,speed,frequency,reduced_frequency,", 0), 0u);
  EXPECT_EQ(rows[4].rfind("003,5,10,ok,5.0,10.0,", 0), 0u) << rows[4];
  for (const char* file : {"sweep.json", "cases/005/forces.csv", "cases/005/summary.json"})
    EXPECT_TRUE(fs::exists(dir() / "swept" / file)) << file;
  EXPECT_EQ(fs::exists(dir() / "swept" / "sweep.png"), bool(FLAPSIM_HAS_RENDER));  // drawn with Cairo
  EXPECT_FALSE(fs::exists(dir() / "swept" / "cases" / "005" / "snapshots.bin"));
  const Result again = flapsim("sweep sweep.toml -o swept -q");
  EXPECT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(again.out, "");
  EXPECT_EQ(lines_of(again.err).size(), FLAPSIM_HAS_RENDER ? 0u : 1u) << again.err;  // (why there is no sweep.png)
  EXPECT_EQ(lines_of(read_all(dir() / "swept" / "sweep.csv")), rows);
}

// The shared objects a command loads, as the dynamic loader reports them (LD_DEBUG=files: a line
// "file=NAME [0];  needed by ..." or "...  dynamically loaded by ..." for each).
std::string loaded_objects(const std::string& loader_report) {
  std::string names;
  for (const std::string& line : lines_of(loader_report))
    if (const auto at = line.find("file="); at != std::string::npos && line.find("[0]") != std::string::npos)
      names += fs::path(line.substr(at + 5, line.find(' ', at) - at - 5)).filename().string() + "\n";
  return names;
}

// Issue 17 item 6: run, check and sweep load no GL, ImGui or FFmpeg library (the renderer's libraries are
// opened by the commands that draw, app/plugins.hpp); run and check load no Cairo either.
TEST_F(Cli, OnlyTheCommandsThatDrawLoadTheRenderersLibraries) {
  write("tiny.toml", kTiny);
  write("sweep.toml", "case = \"tiny.toml\"\n[vary]\nflow.speed = [4.0, 5.0]\n");
  const auto objects = [this](const std::string& args) {
    const Result r = flapsim(args, "LD_DEBUG=files");
    EXPECT_NE(r.status, -1);
    return loaded_objects(r.err);
  };
  const char* drawing[] = {"libflapsim_app_draw.so", "libavcodec.so", "libOSMesa.so", "libEGL.so", "libGL"};
  for (const char* args : {"--version", "check tiny.toml", "run tiny.toml -o ran -q", "sweep sweep.toml -o swept -q"}) {
    const std::string loaded = objects(args);
    EXPECT_NE(loaded.find("libflapsim_core.so"), std::string::npos) << args << ":\n" << loaded;  // the report is read
    for (const char* library : drawing) EXPECT_EQ(loaded.find(library), std::string::npos) << args << ": " << library;
    EXPECT_EQ(loaded.find("libmpi.so"), std::string::npos) << args;  // not started by mpirun
  }
  EXPECT_EQ(objects("check tiny.toml").find("libcairo.so"), std::string::npos);
  EXPECT_EQ(objects("run tiny.toml -o ran2 -q").find("libcairo.so"), std::string::npos);  // a heave: no wing_beat.png
  if (FLAPSIM_HAS_RENDER) {
    EXPECT_NE(objects("sweep sweep.toml -o swept2 -q").find("libcairo.so"), std::string::npos);  // sweep.png
    const std::string render = objects("render tiny.toml --size 0x0");  // opens the renderer, then refuses the size
    for (const char* library : {"libflapsim_app_draw.so", "libavcodec.so"})
      EXPECT_NE(render.find(library), std::string::npos) << library << " in:\n" << render;
  }
}

TEST_F(Cli, ABadSweepExitsTwoInOneLineWritingNothing) {
  write("tiny.toml", kTiny);
  for (const std::string& vary : {std::string("[vary]\n"), std::string("[vary]\nflow.speed = [4.0, -1.0]\n"),
                                  std::string("mode = \"zip\"\n[vary]\nflow.speed = [4.0]\nlattice.spanwise = [2, 3]\n"),
                                  std::string("[vary]\nflow.sped = [4.0]\n")}) {
    SCOPED_TRACE(vary);
    write("sweep.toml", "case = \"tiny.toml\"\n" + vary);
    const Result r = flapsim("sweep sweep.toml -o swept");
    EXPECT_EQ(r.status, 2);
    const auto err = lines_of(r.err);
    ASSERT_EQ(err.size(), 1u) << r.err;
    EXPECT_EQ(err[0].rfind("flapsim: error: sweep.toml:", 0), 0u) << err[0];
    expect_no_output_besides({"tiny.toml", "sweep.toml"});
  }
}

// kTiny with the particle wake: one lattice row, so the rows shed from step 2 on are particles.
std::string tiny_particles(const std::string& more_keys = "") {
  std::string text = kTiny;
  const std::string from = "model = \"free\"";
  return text.replace(text.find(from), from.size(), "model = \"particles\"\nlattice_rows = 1\n" + more_keys);
}

TEST_F(Cli, ParticleWakeRunReportsItsParticlesInTheSnapshotsSummaryAndVtk) {
  const fs::path case_file = write("tiny.toml", tiny_particles()), out = dir() / "particles";
  const Result r = flapsim("run '" + case_file.string() + "' -q --vtk -o '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const flapsim::SnapshotReader frames(out / "snapshots.bin");
  ASSERT_EQ(frames.frames(), 12u);
  const auto last = frames.frame(11);
  ASSERT_NE(last.find("particles.sigma"), nullptr);
  const std::size_t n = last.find("particles.sigma")->values.size();
  EXPECT_GT(n, 0u);
  EXPECT_EQ(last.find("wing0.wake_nodes")->dims, (std::vector<std::uint32_t>{2, 4, 3}));  // the shed row + 1 row
  const auto j = nlohmann::json::parse(read_all(out / "summary.json"));
  const auto& p = j["particle_wake"];
  EXPECT_EQ(p["lattice_rows"], 1);
  EXPECT_EQ(p["tree_theta"], 0.5);
  EXPECT_EQ(p["viscosity"], 1.5e-5);
  EXPECT_GE(p["particles"].get<std::size_t>(), n);  // the last step's commit converts one row more
  EXPECT_EQ(p["impulse_change"]["first_step"], 4);  // the statistics window: the last cycle
  EXPECT_EQ(p["impulse_change"]["last_step"], 11);
  for (const char* v : {"total_vorticity", "vorticity_drift", "linear_impulse"}) EXPECT_EQ(p[v].size(), 3u) << v;
  EXPECT_GT(p["pair_evaluations"].get<double>(), 0.0);
  EXPECT_EQ(j["speed"], 5.0);  // the case's fields and units beside the particle wake's
  EXPECT_EQ(j["units"]["linear_impulse"], "m^4/s");
  const std::string particles = read_all(out / "vtk" / "particles_00011.vtp");
  EXPECT_NE(particles.find("<AppendedData encoding=\"raw\">"), std::string::npos);  // binary, as the other files
  EXPECT_NE(particles.find("Name=\"TimeValue\""), std::string::npos);
  EXPECT_FALSE(fs::exists(out / "vtk" / "particles_00000.vtp"));  // no particles yet at the start
}

// A wind of 5 cm/s past a wing heaving at 0.5 m/s piles the shed rows up a millimetre apart, and particles
// of a hundredth of a millimetre's core there induce speeds far above 100 U: the particle wake blows up.
TEST_F(Cli, ParticleBlowUpExitsThreeNamingTheStepAndKeepsTheStepsBeforeIt) {
  std::string text = tiny_particles("particle_core = 1e-5\nviscosity = 0\n");
  text.replace(text.find("speed = 5.0"), 11, "speed = 0.05");
  const fs::path case_file = write("tiny.toml", text), out = dir() / "blown";
  const Result r = flapsim("run '" + case_file.string() + "' -q -o '" + out.string() + "'");
  EXPECT_EQ(r.status, 3);
  const auto err = lines_of(r.err);
  ASSERT_EQ(err.size(), 1u) << r.err;
  EXPECT_EQ(err[0].rfind("flapsim: numerical error: step ", 0), 0u) << err[0];
  EXPECT_NE(err[0].find("particle wake blow-up"), std::string::npos) << err[0];
  const auto j = nlohmann::json::parse(read_all(out / "summary.json"));
  EXPECT_EQ(j["status"], "numerical_error");
  const int done = j["steps_completed"].get<int>();
  EXPECT_NE(err[0].find("step " + std::to_string(done) + " ("), std::string::npos) << err[0];  // the step that failed
  EXPECT_EQ(lines_of(read_all(out / "forces.csv")).size(), static_cast<std::size_t>(done) + 1);
  EXPECT_EQ(flapsim::SnapshotReader(out / "snapshots.bin").frames(), static_cast<std::size_t>(done));
}

TEST_F(Cli, RunVtkWithoutSnapshotsExitsTwoBeforeAnyWork) {
  const fs::path case_file = write("tiny.toml", kTiny);
  const Result r = flapsim("run '" + case_file.string() + "' --vtk --no-snapshots -o '" + (dir() / "x").string() + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "flapsim: error: --vtk: the VTK files are made from snapshots.bin, which --no-snapshots turns off\n");
  expect_no_output_besides({"tiny.toml"});
}

}  // namespace

// `flapsim modes` and `flapsim calibrate` (docs/structure.md, "Input and output" and "flapsim calibrate").

const std::string kSpanThirdsMoth = std::string(FLAPSIM_CASES_DIR) + "/../moth/span_thirds.toml";

// --skin, --factor and --dofs change the analysis and are echoed; --refine K --write-model writes the
// refined model, which `flapsim modes` reads back to the same table with no options.
TEST_F(Cli, ModesOptionsAndTheWrittenModel) {
  const Result plate = flapsim("modes moth --skin plate --factor 150 --dofs full -n 2 --no-plot --refine 2 --write-model '" +
                               (dir() / "fine").string() + "' -o '" + (dir() / "a").string() + "'");
  ASSERT_EQ(plate.status, 0) << plate.err;
  EXPECT_NE(plate.out.find("full dofs, plate skin, stiffness factor 150"), std::string::npos) << plate.out;
  EXPECT_EQ(lines_of(read_all(dir() / "a" / "modes.csv")).size(), 3u);  // header and two modes
  EXPECT_FALSE(fs::exists(dir() / "a" / "modes.png"));
  const Result again = flapsim("modes '" + (dir() / "fine" / "model.toml").string() + "' --dofs full -n 2 --no-plot -o '" +
                               (dir() / "b").string() + "'");
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(read_all(dir() / "b" / "modes.csv"), read_all(dir() / "a" / "modes.csv"));
  const Result membrane = flapsim("modes moth -n 2 --no-plot -o '" + (dir() / "c").string() + "'");
  ASSERT_EQ(membrane.status, 0) << membrane.err;
  EXPECT_NE(membrane.out.find("paper dofs, membrane skin, stiffness factor 300"), std::string::npos) << membrane.out;
  EXPECT_NE(read_all(dir() / "c" / "modes.csv"), read_all(dir() / "a" / "modes.csv"));
}

TEST_F(Cli, ModesBadOptionsExitTwoWithNothingWritten) {
  const std::string out = " -o '" + (dir() / "out").string() + "'";
  const std::pair<const char*, const char*> cases[] = {
      {"--skin shell", "flapsim: error: --skin: expected membrane or plate, got 'shell'"},
      {"--dofs some", "flapsim: error: --dofs: expected paper or full, got 'some'"},
      {"--factor -2", "flapsim: error: --factor: expected a positive number, got -2"},
  };
  for (const auto& [args, message] : cases) {
    const Result r = flapsim(std::string("modes moth ") + args + out);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(r.err, std::string(message) + "\n");
    expect_no_output_besides({});
  }
}

// The span-zoned moth fitted to Smith's modes: a line per step, the table, the files; the calibrated
// model runs in `flapsim modes` as written.
TEST_F(Cli, CalibrateWritesAModelThatModesReads) {
  const fs::path out = dir() / "cal";
  const Result r = flapsim("calibrate '" + kSpanThirdsMoth + "' --target 144,474,731,961 --labels '1st bending,1st torsion' "
                           "--skin plate -o '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("step 1: cost ", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("converged after "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("inner_third "), std::string::npos) << r.out;
  for (const char* name : {"model.toml", "nodes.csv", "elements.csv", "sections.toml", "materials.toml", "outline.csv",
                           "modes.csv", "targets.csv", "parameters.csv", "mac.csv", "history.csv"})
    EXPECT_TRUE(fs::exists(out / name)) << name;
  const Result modes = flapsim("modes '" + (out / "model.toml").string() + "' --no-plot -o '" + (dir() / "m").string() + "'");
  ASSERT_EQ(modes.status, 0) << modes.err;
  EXPECT_NE(modes.out.find("plate skin"), std::string::npos) << modes.out;
  // mode,frequency_hz,kind: the same modes (to the eigensolver's tolerance) and kinds.
  const auto calibrated = lines_of(read_all(out / "modes.csv")), analysed = lines_of(read_all(dir() / "m" / "modes.csv"));
  ASSERT_EQ(analysed.size(), 5u);
  for (std::size_t k = 1; k < 5; ++k) {
    const std::string& a = analysed[k];
    const std::string& c = calibrated[k];
    EXPECT_NEAR(std::stod(a.substr(a.find(',') + 1)), std::stod(c.substr(c.find(',') + 1)), 1e-6 * std::stod(c.substr(2)));
    EXPECT_EQ(a.substr(a.rfind(',')), c.substr(c.rfind(',')));
  }
}

// A fit that does not converge exits 3 with its best point written; bad input exits 2 with nothing.
TEST_F(Cli, CalibrateExitStatuses) {
  const std::string base = "calibrate '" + kSpanThirdsMoth + "' --skin plate -o '" + (dir() / "out").string() + "' ";
  const std::string smith = "--target 144,474,731,961 ";
  const Result stopped = flapsim(base + smith + "--max-iterations 1 -q");
  EXPECT_EQ(stopped.status, 3);
  EXPECT_EQ(stopped.err.rfind("flapsim: numerical error: the fit did not converge (iteration limit", 0), 0u) << stopped.err;
  EXPECT_TRUE(fs::exists(dir() / "out" / "model.toml"));
  EXPECT_EQ(lines_of(read_all(dir() / "out" / "history.csv")).size(), 3u);  // header, start, one step
  fs::remove_all(dir() / "out");

  std::string many = "--target 100";
  for (int k = 0; k < 160; ++k) many += ",100";
  const std::pair<std::string, std::string> cases[] = {
      {smith + "--factor-bounds 3000,10", "--factor-bounds: expected LOWER,UPPER with 0 < LOWER <= UPPER, got 3000,10"},
      {smith + "--spring-bounds 1", "--spring-bounds: expected LOWER,UPPER (two positive numbers), got '1'"},
      {smith + "--parameters tip", "--parameters: no stiffness zone 'tip' in " + kSpanThirdsMoth +
                                       " (its zones: inner_third, middle_third, outer_third)"},
      {smith + "--labels '1st bending,2nd flapping'", "--labels: '2nd flapping' names no mode"},
      {many, "161 target frequencies, but the model has 155 modes"},
      {"--target 144,-5", "--target: expected positive numbers separated by commas, got '144,-5'"},
  };
  for (const auto& [args, message] : cases) {
    const Result r = flapsim(base + args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(r.out, "") << args;
    ASSERT_EQ(lines_of(r.err).size(), 1u) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    expect_no_output_besides({});
  }
}
