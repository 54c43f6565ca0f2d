// `flapsim calibrate` without the program: the shipped span-zoned moth fitted to Smith's four modes, the
// files written (the calibrated model loadable and giving the fit's modes), a fit stopped early, bad input.
#include <gtest/gtest.h>

#include <random>

#include "core/case/calibrate_job.hpp"
#include "core/case/input/wing_model_file.hpp"
#include "core/common/errors.hpp"
#include "core/io/csv_table.hpp"
#include "core/io/shipped_data.hpp"
#include "core/structure/fe_model.hpp"
#include "core/structure/modal_analysis.hpp"

using namespace flapsim;
namespace fs = std::filesystem;

namespace {

class CalibrateJobTest : public ::testing::Test {
 protected:
  CalibrateJobTest() {
    std::random_device rd;
    dir_ = fs::temp_directory_path() / ("flapsim-calibrate-" + std::to_string(rd()) + std::to_string(rd()));
    fs::create_directories(dir_);
  }
  ~CalibrateJobTest() override { fs::remove_all(dir_); }

  // The span-thirds moth on the plate skin to Smith's (1996) Fig. 3 frequencies, modes 1-2 labelled.
  CalibrateJob span_thirds_job() const {
    CalibrateJob job;
    job.input = asset_path("moth/span_thirds.toml").string();
    job.output_dir = dir_ / "out";
    job.targets_hz = {144, 474, 731, 961};
    job.labels = {"1st bending", "1st torsion"};
    job.skin = SkinModel::Plate;
    return job;
  }
  std::string error_of(const CalibrateJob& job) const {
    try {
      run_calibrate_job(job);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no InputError";
  }
  fs::path dir_;
};

}  // namespace

// The fit converges (docs/structure.md, "Calibrating the moth": within 3.1 %); the written model, read
// back, has the skin and the fitted factors and gives the fit's modes; the tables hold a row per target,
// parameter, mode and step, and agree with the result.
TEST_F(CalibrateJobTest, FitsTheSpanThirdsAndWritesAModelThatGivesItsModes) {
  const CalibrateOutcome outcome = run_calibrate_job(span_thirds_job());
  ASSERT_EQ(outcome.fit.status, CalibrationStatus::Converged) << outcome.fit.message;
  EXPECT_LT(outcome.fit.max_relative_error(outcome.targets), 0.10);
  const WingModel calibrated = load_wing_model(dir_ / "out" / "model.toml");
  EXPECT_EQ(calibrated.skin, SkinModel::Plate);
  ASSERT_EQ(calibrated.stiffness_zones.size(), 3u);
  for (std::size_t z = 0; z < 3; ++z)
    for (StiffnessTerm term : {StiffnessTerm::BeamBending, StiffnessTerm::BeamTorsion, StiffnessTerm::PlateBending})
      EXPECT_EQ(calibrated.stiffness_zones[z].factor(term), outcome.fit.parameters[static_cast<Eigen::Index>(z)])
          << calibrated.stiffness_zones[z].name;
  const auto modes = modal_analysis(assemble_fe_model(calibrated, {}), {.modes = 4});
  for (std::size_t k = 0; k < 4; ++k)
    EXPECT_NEAR(modes[k].frequency_hz, outcome.fit.modes[outcome.fit.tracked[k]].frequency_hz,
                1e-9 * modes[k].frequency_hz);

  const CsvTable targets = CsvTable::read((dir_ / "out" / "targets.csv").string());
  ASSERT_EQ(targets.rows(), 4u);
  EXPECT_EQ(targets.text(0, "label"), "1st bending");
  EXPECT_EQ(targets.text(1, "kind"), "1st torsion");
  EXPECT_EQ(targets.text(2, "label"), "");
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(targets.number(k, "frequency_hz"), modes[k].frequency_hz, 1e-7 * modes[k].frequency_hz);
    EXPECT_NEAR(targets.number(k, "error_percent"), 100 * (modes[k].frequency_hz / targets.number(k, "target_hz") - 1),
                1e-6);
  }
  const CsvTable parameters = CsvTable::read((dir_ / "out" / "parameters.csv").string());
  ASSERT_EQ(parameters.rows(), 3u);
  EXPECT_EQ(parameters.text(0, "parameter"), "inner_third");
  EXPECT_EQ(parameters.number(0, "start"), 300.0);
  EXPECT_EQ(parameters.number(0, "lower"), 10.0);
  EXPECT_EQ(parameters.number(0, "upper"), 3000.0);
  const CsvTable mac = CsvTable::read((dir_ / "out" / "mac.csv").string());
  EXPECT_EQ(mac.rows(), outcome.fit.modes.size());
  mac.require_columns({"mode", "frequency_hz", "kind", "start_1", "start_10"});
  const CsvTable history = CsvTable::read((dir_ / "out" / "history.csv").string());
  ASSERT_EQ(history.rows(), outcome.fit.history.size());
  EXPECT_NEAR(history.number(history.rows() - 1, "middle_third"), outcome.fit.parameters[1], 1e-7 * outcome.fit.parameters[1]);
  EXPECT_EQ(CsvTable::read((dir_ / "out" / "modes.csv").string()).rows(), outcome.fit.modes.size());
}

// One step allowed: the fit stops at the iteration limit and its best point so far is what is written.
TEST_F(CalibrateJobTest, AFitStoppedEarlyWritesItsBestPoint) {
  CalibrateJob job = span_thirds_job();
  job.settings.max_iterations = 1;
  const CalibrateOutcome outcome = run_calibrate_job(job);
  EXPECT_EQ(outcome.fit.status, CalibrationStatus::IterationLimit);
  EXPECT_EQ(outcome.fit.history.size(), 2u);
  const WingModel written = load_wing_model(dir_ / "out" / "model.toml");
  EXPECT_EQ(written.stiffness_zones[2].factor(StiffnessTerm::BeamBending), outcome.fit.parameters[2]);
  EXPECT_NE(outcome.fit.parameters[2], 300.0);
}

// Bad input: one line naming the option, nothing written.
TEST_F(CalibrateJobTest, BadInputWritesNothing) {
  CalibrateJob job = span_thirds_job();
  job.bounds.factor_lower = 500;
  job.bounds.factor_upper = 100;
  EXPECT_EQ(error_of(job), "--factor-bounds: expected LOWER,UPPER with 0 < LOWER <= UPPER, got 500,100");
  job = span_thirds_job();
  job.parameters = {"inner_third", "tip"};
  EXPECT_EQ(error_of(job), "--parameters: no stiffness zone 'tip' in " + asset_path("moth/span_thirds.toml").string() +
                               " (its zones: inner_third, middle_third, outer_third)");
  job.parameters = {"inner_third.shear"};
  EXPECT_EQ(error_of(job), "--parameters: 'inner_third.shear': unknown term 'shear' (expected beam_bending, "
                           "beam_torsion, plate_bending)");
  job.parameters = {"root_springs"};
  EXPECT_NE(error_of(job).find("--parameters: root_springs: no node of"), std::string::npos);
  job = span_thirds_job();
  job.labels = {"1st flapping"};
  EXPECT_NE(error_of(job).find("--labels: '1st flapping' names no mode"), std::string::npos);
  job = span_thirds_job();
  job.targets_hz.assign(200, 100.0);
  EXPECT_NE(error_of(job).find("200 target frequencies, but the model has 155 modes"), std::string::npos) << error_of(job);
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}
