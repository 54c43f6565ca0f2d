// The work of `flapsim modes`: natural modes of a wing structure, written to an output directory.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/case/case_spec.hpp"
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
// The same for a case already read: its [structure], else its moth [wing] model; InputError naming the
// case file if it has neither.
StructureOptions case_structure_options(const CaseSpec& spec);

// Loads options.model and finds its options.modes lowest modes; writes nothing.
ModesResult find_modes(const StructureOptions& options);

// Loads the model, finds the modes and writes output_dir/modes.csv and output_dir/mode_shapes.csv
// (modal_output.hpp) through a StagedOutput: nothing is written unless all of it is.
ModesResult run_modes_job(const ModesJob& job);

}  // namespace flapsim
