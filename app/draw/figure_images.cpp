// Figures drawn into PNG files: `flapsim figure` (one, DIR/NAME.png), `flapsim figures` (all of them, a
// progress line each, then DIR/contact_sheet.png) and the main job. Every option is checked before any
// work; the images go through one StagedOutput, so a failure part-way leaves DIR as it was.
#include <chrono>
#include <cstdio>

#include "app/commands.hpp"
#include "app/figure.hpp"
#include "app/output_dir.hpp"
#include "app/progress.hpp"
#include "core/common/errors.hpp"
#include "core/common/stop_request.hpp"
#include "core/io/staged_output.hpp"
#include "render/contact_sheet.hpp"
#include "render/offscreen_renderer.hpp"

namespace flapsim::app {
namespace {

// The request checked before any work: options, source and where the images go.
struct FigureJob {
  FigureOptions options;
  render::GlBackend backend;
  std::filesystem::path output_dir;
};

FigureJob figure_job(const FiguresRequest& request) {
  const Dimensions size = parse_image_size(request.size);
  FigureSource source = figure_source(request);
  const render::GlBackend backend = render::parse_gl_backend(request.gl, "--gl");
  std::filesystem::path dir = figures_output_dir(request, source);
  return {parse_figure_options(request, std::move(source), size), backend, std::move(dir)};
}

}  // namespace

Dimensions parse_image_size(const std::string& text) {
  const Dimensions size = parse_dimensions(text, "--size", "WIDTHxHEIGHT (pixels, e.g. 1280x720)");
  render::check_image_size(size.first, size.second, "--size");
  return size;
}

int draw_figure(const FigureRequest& request) {
  const FigureEntry& figure = find_figure(request.name);
  const FigureJob job = figure_job(request);
  if (const std::string why = figure.unavailable(job.options.source); !why.empty())
    throw InputError("figure " + figure.name + ": " + why);
  const StopRequest stop;  // the runs a figure makes stop between steps
  StagedOutput output(job.output_dir, print_note);
  const scene::Scene scene = figure.build(job.options);
  try {
    render::OffscreenRenderer renderer(job.backend, job.options.width_px, job.options.height_px);
    std::fprintf(stderr, "flapsim: OpenGL %s\n", renderer.context().description().c_str());
    const render::Image image = renderer.render(scene);
    const std::string file = figure.name + ".png";
    render::write_png(image, output.file(file));
    output.commit();
    std::printf("%s\n", (job.output_dir / file).string().c_str());
    return kExitOk;
  } catch (const render::GlUnavailable& e) {
    throw Unavailable(e.what());
  }
}

int draw_figures(const FiguresRequest& request) {
  const FigureJob job = figure_job(request);
  std::vector<const FigureEntry*> figures;
  for (const FigureEntry& figure : figure_registry()) {
    if (const std::string why = figure.unavailable(job.options.source); why.empty())
      figures.push_back(&figure);
    else
      std::printf("%s: skipped: %s\n", figure.name.c_str(), why.c_str());
  }
  if (figures.empty()) throw InputError("figures: none of them can be drawn of " + job.options.source.spec->name);
  const StopRequest stop;
  StagedOutput output(job.output_dir, print_note);
  try {
    render::OffscreenRenderer renderer(job.backend, job.options.width_px, job.options.height_px);
    std::fprintf(stderr, "flapsim: OpenGL %s\n", renderer.context().description().c_str());
    const render::ContactSheetLayout layout = render::contact_sheet_layout(
        static_cast<int>(figures.size()), job.options.width_px, job.options.height_px, 22 * renderer.ui_scale());
    std::vector<render::Image> thumbnails;
    std::vector<std::string> names;
    for (std::size_t k = 0; k < figures.size(); ++k) {
      const auto start = std::chrono::steady_clock::now();
      const render::Image image = renderer.render(figures[k]->build(job.options));
      const std::string file = figures[k]->name + ".png";
      render::write_png(image, output.file(file));
      thumbnails.push_back(render::box_downscale(image, layout.factor));
      names.push_back(figures[k]->name);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::printf("[%zu/%zu] %s -> %s (%s)\n", k + 1, figures.size(), figures[k]->name.c_str(),
                  (job.output_dir / file).string().c_str(), format_duration(seconds).c_str());
      std::fflush(stdout);
    }
    render::Image sheet = renderer.render(render::contact_sheet_scene(layout, names));
    for (std::size_t k = 0; k < thumbnails.size(); ++k) render::paste(sheet, thumbnails[k], layout.x[k], layout.y[k]);
    render::write_png(sheet, output.file("contact_sheet.png"));
    output.commit();
    std::printf("%s\n", (job.output_dir / "contact_sheet.png").string().c_str());
    return kExitOk;
  } catch (const render::GlUnavailable& e) {
    throw Unavailable(e.what());
  }
}

}  // namespace flapsim::app
