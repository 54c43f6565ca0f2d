#include "app/figure.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <stdexcept>
#include <string_view>

#include "app/commands.hpp"
#include "app/dimensions.hpp"
#include "core/common/errors.hpp"

#if FLAPSIM_WITH_RENDER
#include "core/geometry/lattice.hpp"
#include "core/io/staged_output.hpp"
#include "core/model/mass_properties.hpp"
#include "core/model/wing_model.hpp"
#include "core/scene/mesh_figure.hpp"
#include "render/offscreen_renderer.hpp"
#endif

namespace flapsim::app {
namespace {

void check_name(const std::string& name) {
  const auto& names = figure_names();
  if (std::find(names.begin(), names.end(), name) != names.end()) return;
  std::string valid;
  for (const auto& n : names) valid += (valid.empty() ? "" : ", ") + n;
  throw InputError("figure '" + name + "': no such figure; valid names: " + valid);
}

// A capability this build or machine lacks: the app says why and exits with kExitUnavailable.
struct Unavailable : std::runtime_error {
  using std::runtime_error::runtime_error;
};

#if FLAPSIM_WITH_RENDER

int draw_mesh_figure(const FigureRequest& request, Dimensions size, Dimensions lattice_panels) {
  render::check_image_size(size.first, size.second, "--size");
  const render::GlBackend backend = render::parse_gl_backend(request.gl, "--gl");
  StagedOutput output(request.output_dir);
  const WingModel model = load_wing_model(asset_path("moth/model.toml"));
  const double mass = mass_properties(model).mass;
  const Lattice lattice = make_lattice(model.planform, {lattice_panels.first, lattice_panels.second});
  try {
    render::OffscreenRenderer renderer(backend, size.first, size.second);
    std::fprintf(stderr, "flapsim: OpenGL %s\n", renderer.context().description().c_str());
    const render::Image image = renderer.render(scene::mesh_figure_scene(model, lattice, mass));
    const std::string file = request.name + ".png";
    render::write_png(image, output.file(file));
    output.commit();
    std::printf("%s\n", (request.output_dir / file).string().c_str());
    return kExitOk;
  } catch (const render::GlUnavailable& e) {
    throw Unavailable(e.what());
  }
}

#else

int draw_mesh_figure(const FigureRequest&, Dimensions, Dimensions) {
  throw Unavailable("figures need the renderer, and this flapsim was built without it (FLAPSIM_WITH_RENDER=OFF)");
}

#endif

}  // namespace

const std::vector<std::string>& figure_names() {
  static const std::vector<std::string> names = {"mesh"};
  return names;
}

int draw_figure(const FigureRequest& request) {
  check_name(request.name);
  const Dimensions size = parse_dimensions(request.size, "--size", "WIDTHxHEIGHT (pixels, e.g. 1280x720)");
  const Dimensions panels = parse_dimensions(request.lattice, "--lattice", "NCxNS (chordwise x spanwise panels)");
  try {
    return draw_mesh_figure(request, size, panels);
  } catch (const Unavailable& e) {
    std::fprintf(stderr, "flapsim: unavailable: %s\n", e.what());
    return kExitUnavailable;
  }
}

}  // namespace flapsim::app
