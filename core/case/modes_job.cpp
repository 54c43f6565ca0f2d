#include "core/case/modes_job.hpp"

#include "core/case/input/case_sections.hpp"
#include "core/case/input/structure_section.hpp"
#include "core/case/input/wing_model_file.hpp"
#include "core/common/errors.hpp"
#include "core/io/shipped_data.hpp"
#include "core/io/staged_output.hpp"
#include "core/structure/modal_output.hpp"

namespace flapsim {

StructureOptions modes_job_options(const ModesJob& job) {
  StructureOptions options;
  if (job.input == "moth") {
    options.model = asset_path("moth/model.toml");
  } else {
    const std::filesystem::path file(job.input);
    const toml::table root = parse_toml_file(file.string());
    const TomlSection top(root, file.string(), "");
    if (top.has("nodes")) {
      options.model = file;
    } else {
      if (const auto structure = top.optional_table("structure"))
        options = parse_structure_section(*structure, file.parent_path());
      if (options.model.empty()) {
        const auto wing = top.optional_table("wing");
        if (wing) options.model = parse_wing_section(*wing, file.parent_path()).model;
        if (options.model.empty())
          throw InputError(file.string(), 0,
                           "no wing model: give [structure] model, or [wing] planform = \"moth\" (or pass a "
                           "model.toml)");
      }
    }
  }
  if (job.modes) options.modes = *job.modes;
  return options;
}

StructureOptions case_structure_options(const CaseSpec& spec) {
  StructureOptions options;
  if (spec.structure) {
    options = *spec.structure;
    options.model = options.model_or_moth();
  } else if (!spec.wing.model.empty()) {
    options.model = spec.wing.model;
  } else {
    throw InputError(spec.file.string(), 0, "no wing model: give [structure] model, or [wing] planform = \"moth\"");
  }
  return options;
}

ModesResult find_modes(const StructureOptions& options) {
  ModesResult result{assemble_fe_model(load_wing_model(options.model), options), {}};
  result.modes = modal_analysis(result.model, {.modes = options.modes});
  return result;
}

ModesResult run_modes_job(const ModesJob& job) {
  const StructureOptions options = modes_job_options(job);
  StagedOutput out(job.output_dir);
  const ModesResult result = find_modes(options);
  write_modes_csv(out.file("modes.csv"), result.modes);
  write_mode_shapes_csv(out.file("mode_shapes.csv"), result.model, result.modes);
  out.commit();
  return result;
}

}  // namespace flapsim
