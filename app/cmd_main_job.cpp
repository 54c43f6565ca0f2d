// `flapsim` with no command: the main job on the built-in moth. The paper's figure set and its contact
// sheet into ./flapsim-out/ (`flapsim figures`), then two wing beats of the forced moth pair and its wake
// drawn into flapsim-out/wake/ as PNG frames and flapsim-out/wake/manduca_forced.mp4 (`flapsim render
// --video`).
#include <cstdio>

#include "app/commands.hpp"
#include "app/figure.hpp"
#include "core/io/staged_output.hpp"
#if FLAPSIM_WITH_RENDER
#include "app/render_job.hpp"
#endif

namespace flapsim::app {
namespace {

int main_job() {
#if FLAPSIM_WITH_RENDER
  try {
    if (const int status = draw_figures(FiguresRequest{}); status != kExitOk) return status;
  } catch (const Unavailable& e) {
    std::fprintf(stderr, "flapsim: unavailable: %s\n", e.what());
    return kExitUnavailable;
  }
  RenderRequest wake;
  wake.case_file = asset_path("cases/manduca_forced.toml").string();
  wake.output_dir = "flapsim-out/wake";
  wake.cycles = 2;
  wake.video = true;
  return render_case(wake);
#else
  std::fprintf(stderr, "flapsim: unavailable: the main job draws figures and a video, and this flapsim was built "
                       "without the renderer (FLAPSIM_WITH_RENDER=OFF)\n");
  return kExitUnavailable;
#endif
}

}  // namespace

void register_main_job(CLI::App& app, Action& action) {
  app.callback([&app, &action] {
    if (!app.get_subcommands().empty()) return;
    action = main_job;
  });
}

}  // namespace flapsim::app
