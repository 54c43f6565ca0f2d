// `flapsim modes` without the program: input resolution, the files written, bad input.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <random>

#include "core/case/modes_job.hpp"
#include "core/common/errors.hpp"
#include "core/io/csv_table.hpp"
#include "core/io/shipped_data.hpp"

using namespace flapsim;
namespace fs = std::filesystem;

namespace {

// A 2-cell strip 10 mm x 20 mm: root nodes 1, 2 clamped; veins along both long edges and across; two
// quads of skin.
const std::map<std::string, std::string> kStrip = {
    {"model.toml",
     "name = \"strip\"\nnodes = \"nodes.csv\"\nelements = \"elements.csv\"\nsections = \"sections.toml\"\n"
     "materials = \"materials.toml\"\noutline = \"outline.csv\"\n"},
    {"materials.toml", "[film]\nE1_Pa = 2e9\nE2_Pa = 2e9\nnu12 = 0.35\nG12_Pa = 0.74e9\ndensity_kg_m3 = 1000\n"},
    {"sections.toml",
     "[beam.rod]\nmaterial = \"film\"\nvein_type = 2\ninner_radius_m = 0.1e-3\nouter_radius_m = 0.2e-3\n"
     "[skin.sheet]\nmaterial = \"film\"\nthickness_root_m = 40e-6\nthickness_tip_m = 20e-6\n"},
    {"nodes.csv", "id,x_m,y_m,clamped\n1,0,0,1\n2,0.01,0,1\n3,0,0.01,0\n4,0.01,0.01,0\n5,0,0.02,0\n6,0.01,0.02,0\n"},
    {"elements.csv",
     "id,shape,n1,n2,n3,n4,section\n1,beam,1,3,,,rod\n2,beam,3,5,,,rod\n3,beam,2,4,,,rod\n4,beam,4,6,,,rod\n"
     "5,beam,3,4,,,rod\n6,beam,5,6,,,rod\n7,quad,1,2,4,3,sheet\n8,quad,3,4,6,5,sheet\n"},
    {"outline.csv", "x_m,y_m\n0,0\n0.01,0\n0.01,0.02\n0,0.02\n"},
};

ModesJob job_of(const std::string& input, const fs::path& output_dir, std::optional<int> modes) {
  ModesJob job;
  job.input = input;
  job.output_dir = output_dir;
  job.modes = modes;
  return job;
}

class ModesJobTest : public ::testing::Test {
 protected:
  ModesJobTest() {
    std::random_device rd;
    dir_ = fs::temp_directory_path() / ("flapsim-modes-" + std::to_string(rd()));
    fs::create_directories(dir_ / "strip");
    for (const auto& [name, text] : kStrip) write("strip/" + name, text);
  }
  ~ModesJobTest() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  std::string error_of(const ModesJob& job) const {
    try {
      run_modes_job(job);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no InputError";
  }
  fs::path dir_;
};

}  // namespace

// A model.toml runs with default options (membrane skin, paper dofs, the model's factor 1); the files
// hold one row per mode and one per node and mode, shapes scaled to max |w| = 1, the same frequencies as
// a direct modal analysis.
TEST_F(ModesJobTest, WritesModesAndShapes) {
  const ModesJob job = job_of((dir_ / "strip" / "model.toml").string(), dir_ / "out", 3);
  const ModesResult result = run_modes_job(job);
  const auto direct = modal_analysis(result.model, {.modes = 3});
  const CsvTable modes = CsvTable::read((dir_ / "out" / "modes.csv").string());
  ASSERT_EQ(modes.rows(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(modes.integer(k, "mode"), static_cast<long>(k + 1));
    EXPECT_NEAR(modes.number(k, "frequency_hz"), direct[k].frequency_hz, 1e-7 * direct[k].frequency_hz);
    EXPECT_EQ(modes.text(k, "kind"), direct[k].label());
  }
  const CsvTable shapes = CsvTable::read((dir_ / "out" / "mode_shapes.csv").string());
  shapes.require_columns({"mode", "node", "x", "y", "w", "thx", "thy"});
  ASSERT_EQ(shapes.rows(), 3u * 6u);
  for (long mode = 1; mode <= 3; ++mode) {
    double largest = 0.0;
    for (std::size_t r = 0; r < shapes.rows(); ++r)
      if (shapes.integer(r, "mode") == mode) largest = std::max(largest, std::abs(shapes.number(r, "w")));
    EXPECT_NEAR(largest, 1.0, 1e-9) << "mode " << mode;
  }
  EXPECT_EQ(shapes.number(0, "w"), 0.0);  // node 1 is clamped
}

// A case file: [structure] gives the options and the model (relative to the case file); -n overrides
// its mode count.
TEST_F(ModesJobTest, CaseFileStructureSection) {
  const fs::path case_file = write("case.toml",
                                   "name = \"c\"\n[structure]\nmodel = \"strip/model.toml\"\nskin = \"plate\"\n"
                                   "dofs = \"full\"\nstiffness_factor = 2\nmodes = 5\n");
  const StructureOptions o = modes_job_options(job_of(case_file.string(), dir_ / "out", std::nullopt));
  EXPECT_EQ(o.model, dir_ / "strip" / "model.toml");
  EXPECT_EQ(o.skin, SkinModel::Plate);
  EXPECT_EQ(o.dofs, DofSet::Full);
  EXPECT_EQ(o.stiffness_factor, 2.0);
  EXPECT_EQ(o.modes, 5);
  EXPECT_EQ(modes_job_options(job_of(case_file.string(), dir_ / "out", 2)).modes, 2);
  EXPECT_EQ(modes_job_options(job_of("moth", dir_ / "out", std::nullopt)).model, asset_path("moth/model.toml"));
  const fs::path moth_case = write("moth_case.toml", "[wing]\nplanform = \"moth\"\n");
  EXPECT_EQ(modes_job_options(job_of(moth_case.string(), dir_ / "out", std::nullopt)).model, asset_path("moth/model.toml"));
}

// Bad input stops with one line naming the file and the problem, and leaves no output directory: the
// model's checks (here a model without a clamped node), the [structure] parser's, and a case without a model.
TEST_F(ModesJobTest, BadInputWritesNothing) {
  write("strip/nodes.csv", "id,x_m,y_m,clamped\n1,0,0,0\n2,0.01,0,0\n3,0,0.01,0\n4,0.01,0.01,0\n5,0,0.02,0\n6,0.01,0.02,0\n");
  EXPECT_EQ(error_of(job_of((dir_ / "strip" / "model.toml").string(), dir_ / "out", 3)),
            (dir_ / "strip" / "model.toml").string() +
                ": stiffness matrix is singular: the model can translate in z, rotate about x and rotate about y "
                "(no clamped node?)");
  const fs::path bad = write("bad.toml", "[structure]\nmodel = \"strip/model.toml\"\nskin = \"shell\"\n");
  EXPECT_EQ(error_of(job_of(bad.string(), dir_ / "out", 3)),
            bad.string() + ":3: [structure] skin: expected one of 'membrane', 'plate', got \"shell\"");
  const fs::path none = write("none.toml", "[wing]\nspan = 1.0\nchord = 0.2\n");
  EXPECT_EQ(error_of(job_of(none.string(), dir_ / "out", 3)),
            none.string() + ": no wing model: give [structure] model, or [wing] planform = \"moth\" (or pass a model.toml)");
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

// The job's --skin, --factor and --dofs override a case's [structure] (and a model's own).
TEST_F(ModesJobTest, OptionsOverrideTheCase) {
  const fs::path case_file = write("case.toml", "[structure]\nmodel = \"strip/model.toml\"\nskin = \"plate\"\n"
                                                "stiffness_factor = 2\n");
  ModesJob job = job_of(case_file.string(), dir_ / "out", std::nullopt);
  job.skin = SkinModel::Membrane;
  job.stiffness_factor = 5.0;
  job.dofs = DofSet::Full;
  const StructureOptions o = modes_job_options(job);
  EXPECT_EQ(o.skin, SkinModel::Membrane);
  EXPECT_EQ(o.stiffness_factor, 5.0);
  EXPECT_EQ(o.dofs, DofSet::Full);
  job.refine = 0;
  EXPECT_EQ(error_of(job), "--refine: expected a whole number >= 1, got 0");
}

// --refine K --write-model DIR: the refined model as analysed (its zones, root spring, skin and factor)
// written as files; reading them back gives the same K and M bit for bit, and so the same modes, with no
// options.
TEST_F(ModesJobTest, RefinedModelWrittenAndReadBack) {
  write("strip/nodes.csv", "id,x_m,y_m,clamped,root_spring_N_m_per_rad\n1,0,0,1,0.003\n2,0.01,0,1,\n3,0,0.01,0,\n"
                           "4,0.01,0.01,0,\n5,0,0.02,0,\n6,0.01,0.02,0,\n");
  std::ofstream(dir_ / "strip" / "model.toml", std::ios::app)
      << "[zones.tip]\nelements = [2, 4, 8]\nbeam_bending_factor = 3.5\nplate_bending_factor = 0.7\n";
  ModesJob job = job_of((dir_ / "strip" / "model.toml").string(), dir_ / "out", 4);
  job.skin = SkinModel::Plate;
  job.stiffness_factor = 1.3;
  job.refine = 3;
  job.model_output = dir_ / "fine";
  const ModesResult refined = run_modes_job(job);
  const ModesResult read_back = run_modes_job(job_of((dir_ / "fine" / "model.toml").string(), dir_ / "out2", 4));
  EXPECT_EQ(read_back.model.wing.skin, SkinModel::Plate);
  EXPECT_EQ(read_back.model.wing.out_of_plane_stiffness_factor, 1.3);
  ASSERT_EQ(read_back.model.wing.stiffness_zones.size(), 1u);
  EXPECT_EQ(read_back.model.wing.stiffness_zones[0].factor(StiffnessTerm::BeamBending), 3.5);
  EXPECT_EQ(read_back.model.wing.elements.size(), refined.model.wing.elements.size());  // 6 x 3 beams, 2 x 9 quads
  EXPECT_EQ(read_back.model.wing.elements.size(), 36u);
  EXPECT_EQ(read_back.model.wing.nodes[0].root_spring, 0.003);
  EXPECT_EQ((read_back.model.K - refined.model.K).norm(), 0.0);
  EXPECT_EQ((read_back.model.M - refined.model.M).norm(), 0.0);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(read_back.modes[k].frequency_hz, refined.modes[k].frequency_hz);
}
