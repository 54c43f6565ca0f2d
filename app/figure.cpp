#include "app/figure.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <stdexcept>
#include <string_view>

#include "app/commands.hpp"
#include "app/figure_wake.hpp"
#include "core/common/errors.hpp"
#include "core/geometry/lattice.hpp"
#include "core/io/staged_output.hpp"
#include "core/model/mass_properties.hpp"
#include "core/model/wing_model.hpp"
#include "core/scene/mesh_figure.hpp"
#if FLAPSIM_WITH_RENDER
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

// A figure's scene from the validated --lattice (NCxNS) option.
using SceneBuilder = scene::Scene (*)(Dimensions lattice_panels);

struct Figure {
  const char* name;
  SceneBuilder build;
};

scene::Scene mesh_figure(Dimensions lattice_panels) {
  const WingModel model = load_wing_model(asset_path("moth/model.toml"));
  const Lattice lattice = make_lattice(model.planform, {lattice_panels.first, lattice_panels.second});
  return scene::mesh_figure_scene(model, lattice, mass_properties(model).mass);
}

// The registry: one line per figure, its scene builder in app/figure_<name>.cpp or above.
const std::vector<Figure>& figures() {
  static const std::vector<Figure> list = {
      {"mesh", mesh_figure},
      {"wake", [](Dimensions) { return wake_figure(); }},
  };
  return list;
}

#if FLAPSIM_WITH_RENDER

int draw_scene_figure(const FigureRequest& request, Dimensions size, const Figure& figure, Dimensions lattice_panels) {
  render::check_image_size(size.first, size.second, "--size");
  const render::GlBackend backend = render::parse_gl_backend(request.gl, "--gl");
  StagedOutput output(request.output_dir);
  const scene::Scene scene = figure.build(lattice_panels);
  try {
    render::OffscreenRenderer renderer(backend, size.first, size.second);
    std::fprintf(stderr, "flapsim: OpenGL %s\n", renderer.context().description().c_str());
    const render::Image image = renderer.render(scene);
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

int draw_scene_figure(const FigureRequest&, Dimensions, const Figure&, Dimensions) {
  throw Unavailable("figures need the renderer, and this flapsim was built without it (FLAPSIM_WITH_RENDER=OFF)");
}

#endif

}  // namespace

Dimensions parse_dimensions(const std::string& text, const std::string& option, const std::string& form) {
  const std::size_t x = text.find('x');
  auto number = [&](std::string_view part) {
    int value = 0;
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
    return (ec == std::errc() && end == part.data() + part.size() && value > 0) ? value : 0;
  };
  const int a = x == std::string::npos ? 0 : number(std::string_view(text).substr(0, x));
  const int b = x == std::string::npos ? 0 : number(std::string_view(text).substr(x + 1));
  if (a <= 0 || b <= 0)
    throw InputError(option + ": expected " + form + " with two positive whole numbers, got '" + text + "'");
  return {a, b};
}

const std::vector<std::string>& figure_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Figure& f : figures()) n.emplace_back(f.name);
    return n;
  }();
  return names;
}

int draw_figure(const FigureRequest& request) {
  check_name(request.name);
  const Dimensions size = parse_dimensions(request.size, "--size", "WIDTHxHEIGHT (pixels, e.g. 1280x720)");
  const Dimensions panels = parse_dimensions(request.lattice, "--lattice", "NCxNS (chordwise x spanwise panels)");
  try {
    const auto& all = figures();
    const auto figure = std::find_if(all.begin(), all.end(), [&](const Figure& f) { return request.name == f.name; });
    return draw_scene_figure(request, size, *figure, panels);
  } catch (const Unavailable& e) {
    std::fprintf(stderr, "flapsim: unavailable: %s\n", e.what());
    return kExitUnavailable;
  }
}

}  // namespace flapsim::app
