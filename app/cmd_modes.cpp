// `flapsim modes [MODEL_OR_CASE] -o DIR [-n N] [--skin S] [--factor F] [--dofs D] [--refine K]
// [--write-model DIR2] [--animate K]`: natural frequencies and mode shapes of the wing, the first four
// modes drawn into DIR/modes.png and (with --animate) mode K oscillating as PNG frames and an MP4
// (app/draw/). docs/structure.md, "Input and output".
#include <cstdio>
#include <string>

#include "app/commands.hpp"
#include "app/draw/mode_animation.hpp"
#include "app/draw/modes_plot.hpp"
#include "app/option_values.hpp"
#include "core/case/modes_job.hpp"
#include "core/common/errors.hpp"
#include "core/common/format.hpp"
#include "core/structure/modal_output.hpp"

namespace flapsim::app {

void register_modes_command(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand(
      "modes", "Natural modes of the wing structure into DIR/modes.csv, DIR/mode_shapes.csv and DIR/modes.png");
  static ModesJob job;
  static std::string out_dir = "flapsim-out";
  static int modes = 0;
  static std::string skin, dofs;
  static std::optional<double> factor;
  static bool plot = true;
  cmd->add_option("input", job.input, "A model.toml, a case file (its [structure] section), or 'moth'")
      ->capture_default_str();
  cmd->add_option("-o,--output", out_dir, "Output directory")->capture_default_str();
  cmd->add_option("-n,--modes", modes, "Number of modes (default: the case's, else 4)")->check(CLI::Range(1, 1000));
  cmd->add_option("--skin", skin, "membrane or plate (default: the case's, else the model's)");
  cmd->add_option("--factor", factor,
                  "Out-of-plane stiffness factor outside the zones that set their own (default: the case's, else "
                  "the model's out_of_plane_stiffness_factor)");
  cmd->add_option("--dofs", dofs, "paper (w, theta_x, theta_y) or full (all six per node)");
  cmd->add_option("--refine", job.refine, "Split every element edge into K before the analysis")
      ->check(CLI::Range(1, 64))->capture_default_str();
  cmd->add_option("--write-model", job.model_output, "Also write the (refined) model as files into this directory");
  cmd->add_flag("!--no-plot", plot, "Do not draw DIR/modes.png");
  static ModeAnimation animation;
  static bool animate = false;
  cmd->add_option("--animate", animation.mode, "Also draw mode K oscillating: DIR/mode_K/frames/*.png, DIR/mode_K.mp4")
      ->each([](const std::string&) { animate = true; });
  cmd->add_option("--cycles", animation.cycles, "Animation: oscillation periods drawn")->check(CLI::Range(1, 100))
      ->capture_default_str();
  cmd->add_option("--frames-per-cycle", animation.frames_per_cycle, "Animation: frames per period")
      ->check(CLI::Range(4, 600))->capture_default_str();
  cmd->add_option("--size", animation.size, "Animation: image size WIDTHxHEIGHT (even)")->capture_default_str();
  cmd->add_option("--gl", animation.gl, "Animation: OpenGL backend, osmesa, egl or auto")->capture_default_str();
  cmd->callback([&action] {
    action = [] {
      job.output_dir = out_dir;
      if (modes > 0) job.modes = modes;
      job.skin = optional_choice(skin, kSkinModelNames, "--skin");
      job.dofs = optional_choice(dofs, kDofSetNames, "--dofs");
      if (factor && !(*factor > 0)) throw InputError("--factor: expected a positive number, got " + format_number(*factor));
      job.stiffness_factor = factor;
      if (animate) check_mode_animation(animation, modes_job_options(job).modes);  // before any work
      bool plotted = false;
      const ModesResult result = run_modes_job(job, [&plotted](const ModesResult& r, const StagedOutput& out) {
        if (!plot) return;
        try {
          write_modes_plot(out.file("modes.png"), r);
          plotted = true;
        } catch (const Unavailable& e) {  // the numbers are what matters: say why there is no picture and go on
          std::fprintf(stderr, "flapsim: no modes.png: %s\n", e.what());
        }
      });
      const FeModel& fe = result.model;
      std::printf("%s: %d dof, %s dofs, %s skin, stiffness factor %g%s\n%s", model_label(fe.wing).c_str(),
                  fe.dofs.size(), name_of(kDofSetNames, fe.options.dofs), name_of(kSkinModelNames, fe.wing.skin),
                  fe.options.factor_for(fe.wing), fe.wing.stiffness_zones.empty() ? "" : " (outside the zones)",
                  modes_table(result.modes).c_str());
      std::printf("wrote %s/modes.csv, mode_shapes.csv%s\n", out_dir.c_str(), plotted ? " and modes.png" : "");
      if (!job.model_output.empty()) std::printf("wrote the model into %s/model.toml\n", job.model_output.c_str());
      if (animate) {
        const int frames = animate_mode(result, animation, out_dir);
        std::printf("wrote %s/mode_%d.mp4 and %d frames in %s/mode_%d/frames\n", out_dir.c_str(), animation.mode,
                    frames, out_dir.c_str(), animation.mode);
      }
      return kExitOk;
    };
  });
}

}  // namespace flapsim::app
