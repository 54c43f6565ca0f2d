#include "app/draw/modes_plot.hpp"

#include "app/commands.hpp"
#include "core/scene/modes_figure.hpp"
#include "render/offscreen_renderer.hpp"

namespace flapsim::app {

void write_modes_plot(const std::filesystem::path& png, const ModesResult& result, const ModesPlotOptions& options) {
  const scene::Scene scene = scene::modes_figure_scene(result.model, result.modes);
  const render::GlBackend backend = render::parse_gl_backend(options.gl, "--gl");
  try {
    render::OffscreenRenderer renderer(backend, options.width, options.height);
    render::write_png(renderer.render(scene), png);
  } catch (const render::GlUnavailable& e) {
    throw Unavailable(e.what());
  }
}

}  // namespace flapsim::app
