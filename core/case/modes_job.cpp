#include "core/case/modes_job.hpp"

#include "core/case/input/case_sections.hpp"
#include "core/case/input/structure_section.hpp"
#include "core/case/input/wing_model_file.hpp"
#include "core/common/errors.hpp"
#include "core/io/shipped_data.hpp"
#include "core/io/staged_output.hpp"
#include "core/output/wing_model_files.hpp"
#include "core/structure/mesh_refinement.hpp"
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
  if (job.skin) options.skin = job.skin;
  if (job.stiffness_factor) options.stiffness_factor = job.stiffness_factor;
  if (job.dofs) options.dofs = *job.dofs;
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

std::string modes_job_name(const ModesJob& job) {
  if (job.input == "moth") return "moth";
  const std::filesystem::path file(job.input);
  const toml::table root = parse_toml_file(file.string());
  const TomlSection top(root, file.string(), "");
  if (top.has("nodes")) return std::filesystem::absolute(file).parent_path().filename().string();
  return top.optional_string("name").value_or(file.stem().string());
}

ModesResult find_modes(const ModesJob& job) {
  if (job.refine < 1) throw InputError("--refine: expected a whole number >= 1, got " + std::to_string(job.refine));
  return find_modes(modes_job_options(job), job.refine);
}

ModesResult find_modes(const StructureOptions& options, int refine) {
  WingModel wing = load_wing_model(options.model);
  if (refine > 1) wing = refine_wing_model(wing, refine);
  // The model as analysed, so that its files (model_output) give these modes with no options.
  wing.skin = options.skin_for(wing);
  wing.out_of_plane_stiffness_factor = options.factor_for(wing);
  ModesResult result{assemble_fe_model(wing, options), {}};
  result.modes = modal_analysis(result.model, {.modes = options.modes});
  return result;
}

ModesResult run_modes_job(const ModesJob& job, const ModesExtraOutput& extra, const StagedOutput::Note& note) {
  StagedOutput out(job.output_dir, note);
  std::optional<StagedOutput> model_out;
  if (!job.model_output.empty()) model_out.emplace(job.model_output, note);
  const ModesResult result = find_modes(job);
  write_modes_csv(out.file("modes.csv"), result.modes);
  write_mode_shapes_csv(out.file("mode_shapes.csv"), result.model, result.modes);
  if (extra) extra(result, out);
  if (model_out) write_wing_model(result.model.wing, *model_out);
  out.commit();
  if (model_out) model_out->commit();
  return result;
}

}  // namespace flapsim
