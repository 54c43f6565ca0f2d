// `flapsim modes [CASE_OR_MODEL.toml] -o DIR [-n N] [--animate K]`: natural frequencies and mode shapes of
// the wing, and (with the renderer) mode K oscillating as PNG frames and an MP4 (app/draw/mode_animation.hpp).
#include <cstdio>
#include <string>

#include "app/commands.hpp"
#include "app/draw/mode_animation.hpp"
#include "core/case/modes_job.hpp"
#include "core/structure/modal_output.hpp"

namespace flapsim::app {

void register_modes_command(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand(
      "modes", "Natural modes of the wing structure into DIR/modes.csv and DIR/mode_shapes.csv");
  static ModesJob job;
  static std::string out_dir = "flapsim-out";
  static int modes = 0;
  cmd->add_option("input", job.input, "A case file (its [structure] section), a model.toml, or 'moth'")
      ->capture_default_str();
  cmd->add_option("-o,--output", out_dir, "Output directory")->capture_default_str();
  cmd->add_option("-n,--modes", modes, "Number of modes (default: the case's, else 4)")->check(CLI::Range(1, 1000));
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
      if (animate) check_mode_animation(animation, modes_job_options(job).modes);  // before any work
      const ModesResult result = run_modes_job(job);
      std::printf("%s: %d dof, stiffness factor %g\n%s", model_label(result.model.wing).c_str(),
                  result.model.dofs.size(), result.model.options.factor_for(result.model.wing),
                  modes_table(result.modes).c_str());
      std::printf("wrote %s/modes.csv and mode_shapes.csv\n", out_dir.c_str());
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
