// The work of `flapsim modes`: natural modes of a wing structure, written to an output directory.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/io/staged_output.hpp"
#include "core/structure/fe_model.hpp"
#include "core/structure/modal_analysis.hpp"
#include "core/structure/structure_options.hpp"

namespace flapsim {

struct ModesJob {
  // "moth" (the shipped model), a model.toml (a top-level `nodes` key), or a case file: its [structure]
  // section gives the options and the model, else its moth [wing] gives the model.
  std::string input = "moth";
  std::filesystem::path output_dir;
  std::optional<int> modes;  // overrides the options' number of modes
};

struct ModesResult {
  FeModel model;
  std::vector<Mode> modes;
};

// What `job.input` asks for: the options, with `model` set to the model.toml to load.
StructureOptions modes_job_options(const ModesJob& job);

// What `job.input` names, for its default output directory: "moth"; a case's name (its `name` key, else
// the file's stem); a model.toml's directory's name (a model is its own directory of files).
std::string modes_job_name(const ModesJob& job);

// Loads the model, finds the modes and writes output_dir/modes.csv and output_dir/mode_shapes.csv
// (modal_output.hpp) through a StagedOutput (`note`: its stale staging directories removed): nothing is
// written unless all of it is.
ModesResult run_modes_job(const ModesJob& job, const StagedOutput::Note& note = {});

}  // namespace flapsim
