// The work of `flapsim modes`: natural modes of a wing structure, written to an output directory, and the
// (refined) model written as files on request.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/case/case_spec.hpp"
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
  // Override the input's options (the command line's --skin, --factor, --dofs).
  std::optional<SkinModel> skin;
  std::optional<double> stiffness_factor;
  std::optional<DofSet> dofs;
  int refine = 1;                       // every element edge split into this many (mesh_refinement.hpp)
  std::filesystem::path model_output;   // if set: the (refined) model written here as files
};

struct ModesResult {
  FeModel model;
  std::vector<Mode> modes;
};

// What `job.input` asks for, with the job's overrides: the options, `model` set to the model.toml to load.
StructureOptions modes_job_options(const ModesJob& job);
// The same for a case already read: its [structure], else its moth [wing] model; InputError naming the
// case file if it has neither.
StructureOptions case_structure_options(const CaseSpec& spec);

// What `job.input` names, for its default output directory: "moth"; a case's name (its `name` key, else
// the file's stem); a model.toml's directory's name (a model is its own directory of files).
std::string modes_job_name(const ModesJob& job);

// The job's model (loaded, refined, holding the skin and wing-wide factor it is analysed with) and its
// modes; nothing written. Throws InputError for refine < 1.
ModesResult find_modes(const ModesJob& job);
// The same for options.model with every element edge split into `refine` (>= 1).
ModesResult find_modes(const StructureOptions& options, int refine = 1);

// Files the caller adds to the job's output directory before it is committed (`flapsim modes`: modes.png).
using ModesExtraOutput = std::function<void(const ModesResult&, const StagedOutput&)>;

// find_modes, then output_dir/modes.csv and output_dir/mode_shapes.csv (modal_output.hpp) and what
// `extra` adds, through a StagedOutput (nothing is written unless all of it is), and with model_output the
// model's files (core/output/wing_model_files.hpp) through another (`note`: each one's stale staging
// directories removed).
ModesResult run_modes_job(const ModesJob& job, const ModesExtraOutput& extra = {},
                          const StagedOutput::Note& note = {});

}  // namespace flapsim
