// `flapsim modes [CASE_OR_MODEL.toml] -o DIR [-n N] [--animate K]`: natural frequencies and mode shapes of
// the wing, and (with the renderer) mode K oscillating as PNG frames and an MP4 beside the figure of the
// modes, modes.png (app/draw/mode_animation.hpp).
#include <cstdio>
#include <string>

#include "app/command_line.hpp"
#include "app/commands.hpp"
#include "app/draw/mode_animation.hpp"
#include "app/output_dir.hpp"
#include "core/case/modes_job.hpp"
#include "core/structure/modal_output.hpp"

namespace flapsim::app {

void register_modes_command(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand(
      "modes", "Natural modes of the wing structure into DIR/modes.csv and DIR/mode_shapes.csv");
  static ModesJob job;
  static std::filesystem::path out_dir;
  static int modes = 0;
  cmd->add_option("input", job.input, "A case file (its [structure] section), a model.toml, or 'moth'")
      ->capture_default_str()
      ->type_name("CASE|MODEL");
  add_output_option(cmd, out_dir, "out/<case name>, out/<model directory> or out/moth");
  cmd->add_option("-n,--modes", modes, "Number of modes (default: the case's, else 4)")
      ->check(integer_in(1, 1000))
      ->type_name("N");
  static ModeAnimation animation;
  static bool animate = false;
  cmd->add_option("--animate", animation.mode,
                  "Also draw mode K oscillating: DIR/mode_K/frames/*.png, DIR/mode_K.mp4, and DIR/modes.png")
      ->check(integer_at_least(1))
      ->type_name("K")
      ->each([](const std::string&) { animate = true; });
  cmd->add_option("--periods", animation.periods, "Animation: periods of the mode's oscillation drawn")
      ->check(integer_in(1, 100))
      ->capture_default_str()
      ->type_name("N");
  cmd->add_option("--frames-per-period", animation.frames_per_period, "Animation: frames per period")
      ->check(integer_in(4, 600))
      ->capture_default_str()
      ->type_name("N");
  add_size_option(cmd, animation.size, "Animation: image");
  add_gl_option(cmd, animation.gl);
  add_quiet_flag(cmd, animation.quiet);
  cmd->callback([&action] {
    action = [] {
      job.output_dir = output_dir(out_dir, modes_job_name(job), job.input);
      if (modes > 0) job.modes = modes;
      if (animate) check_mode_animation(animation, modes_job_options(job).modes);  // before any work
      const ModesResult result = run_modes_job(job, print_note);
      const std::string dir = job.output_dir.string();
      std::printf("%s: %d dof, stiffness factor %g\n%s", model_label(result.model.wing).c_str(),
                  result.model.dofs.size(), result.model.options.factor_for(result.model.wing),
                  modes_table(result.modes).c_str());
      std::printf("wrote %s/modes.csv and mode_shapes.csv\n", dir.c_str());
      if (animate) {
        const int frames = animate_mode(result, animation, job.output_dir);
        std::printf("wrote %s/modes.png, %s/mode_%d.mp4 and %d frames in %s/mode_%d/frames\n", dir.c_str(),
                    dir.c_str(), animation.mode, frames, dir.c_str(), animation.mode);
      }
      return kExitOk;
    };
  });
}

}  // namespace flapsim::app
