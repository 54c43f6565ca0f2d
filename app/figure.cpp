#include "app/figure.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <string_view>

#include "app/commands.hpp"
#include "app/figure_scenes.hpp"
#include "core/common/errors.hpp"

#if FLAPSIM_WITH_RENDER
#include "core/io/staged_output.hpp"
#include "render/offscreen_renderer.hpp"
#endif

namespace flapsim::app {

const std::vector<FigureEntry>& figure_registry() {
  static const std::vector<FigureEntry> entries = {
      {"mesh", "Fig. 2: the structural model and the aerodynamic lattice", mesh_figure},
      {"modes", "Fig. 3: the first four natural modes with their frequencies", modes_figure},
      {"roots", "Fig. 4: the root angles over one wing beat", roots_figure},
      {"wake", "Fig. 5: the wake after one wing beat, front underside view", wake_figure},
      {"forces", "Figs. 6-8: force components, magnitude, direction; forced, free and no wake", forces_figure},
  };
  return entries;
}

const std::vector<std::string>& figure_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const FigureEntry& e : figure_registry()) n.push_back(e.name);
    return n;
  }();
  return names;
}

const FigureEntry& find_figure(const std::string& name) {
  for (const FigureEntry& e : figure_registry())
    if (e.name == name) return e;
  std::string valid;
  for (const auto& n : figure_names()) valid += (valid.empty() ? "" : ", ") + n;
  throw InputError("figure '" + name + "': no such figure; valid names: " + valid);
}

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

Dimensions parse_image_size(const std::string& text) {
  const Dimensions size = parse_dimensions(text, "--size", "WIDTHxHEIGHT (pixels, e.g. 1280x720)");
#if FLAPSIM_WITH_RENDER
  render::check_image_size(size.first, size.second, "--size");
#endif
  return size;
}

FigureOptions parse_figure_options(const std::string& lattice) {
  const Dimensions panels = parse_dimensions(lattice, "--lattice", "NCxNS (chordwise x spanwise panels)");
  return {panels.first, panels.second};
}

#if FLAPSIM_WITH_RENDER

namespace {

int render_figure(const FigureRequest& request, const FigureEntry& figure, Dimensions size,
                  const FigureOptions& options) {
  const render::GlBackend backend = render::parse_gl_backend(request.gl, "--gl");
  StagedOutput output(request.output_dir);
  const scene::Scene scene = figure.build(options);
  try {
    render::OffscreenRenderer renderer(backend, size.first, size.second);
    std::fprintf(stderr, "flapsim: OpenGL %s\n", renderer.context().description().c_str());
    const render::Image image = renderer.render(scene);
    const std::string file = figure.name + ".png";
    render::write_png(image, output.file(file));
    output.commit();
    std::printf("%s\n", (request.output_dir / file).string().c_str());
    return kExitOk;
  } catch (const render::GlUnavailable& e) {
    throw Unavailable(e.what());
  }
}

}  // namespace

#endif

int draw_figure(const FigureRequest& request) {
  const FigureEntry& figure = find_figure(request.name);
  const Dimensions size = parse_image_size(request.size);
  const FigureOptions options = parse_figure_options(request.lattice);
  try {
#if FLAPSIM_WITH_RENDER
    return render_figure(request, figure, size, options);
#else
    (void)figure, (void)size, (void)options;
    throw Unavailable("figures need the renderer, and this flapsim was built without it (FLAPSIM_WITH_RENDER=OFF)");
#endif
  } catch (const Unavailable& e) {
    std::fprintf(stderr, "flapsim: unavailable: %s\n", e.what());
    return kExitUnavailable;
  }
}

}  // namespace flapsim::app
