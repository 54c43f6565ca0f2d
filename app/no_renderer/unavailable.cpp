// A flapsim built without the renderer (FLAPSIM_WITH_RENDER=OFF): these stand in for what app/draw/ and
// app/view/ do with it. The commands stay; each says in one line what it lacks (exit 4, app/main.cpp).
#include <string>

#include "app/commands.hpp"
#include "app/draw/mode_animation.hpp"
#include "app/draw/modes_plot.hpp"
#include "app/draw/render_job.hpp"
#include "app/draw/sweep_plot.hpp"
#include "app/draw/wing_beat_plot.hpp"
#include "app/figure.hpp"
#include "app/view/view_command.hpp"

namespace flapsim::app {

[[noreturn]] static void unavailable(const std::string& what) {
  throw Unavailable(what + " need the renderer, and this flapsim was built without it (FLAPSIM_WITH_RENDER=OFF)");
}

int draw_figure(const FigureRequest&) { unavailable("figures"); }
int draw_figures(const FiguresRequest&) { unavailable("figures"); }
int render_case(const RenderRequest&) { unavailable("rendered frames"); }
void check_mode_animation(const ModeAnimation&, int) { unavailable("mode animations"); }
int animate_mode(const ModesResult&, const ModeAnimation&, const std::filesystem::path&) { unavailable("mode animations"); }
void write_modes_plot(const std::filesystem::path&, const ModesResult&, const ModesPlotOptions&) {
  unavailable("mode plots");
}
void write_wing_beat_plot(const std::filesystem::path&, const std::string&, double, const WingBeatPlotOptions&) {
  unavailable("wing-beat plots");
}
void write_sweep_plot(const std::filesystem::path&, const SweepResult&) { unavailable("sweep plots"); }

}  // namespace flapsim::app

namespace flapsim::view {

int run_view(const ViewRequest&) { app::unavailable("the interactive session and its demos"); }

}  // namespace flapsim::view
