#include "render/plot/plot_output.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <regex>

#include "core/common/errors.hpp"
#include "render/plot/plot_layout.hpp"
#include "render/plot/plot_painter.hpp"

namespace flapsim::plot {
namespace {

using Surface = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;

Surface owned(cairo_surface_t* surface) { return Surface(surface, cairo_surface_destroy); }

// Finishes the surface; throws InputError naming `path` if Cairo failed to draw or write `what`.
void finish(cairo_surface_t* surface, const std::filesystem::path& path, const char* what) {
  cairo_surface_finish(surface);
  if (const cairo_status_t status = cairo_surface_status(surface); status != CAIRO_STATUS_SUCCESS)
    throw InputError(path.string(), 0, std::string("cannot write the ") + what + ": " + cairo_status_to_string(status));
}

void paint(cairo_surface_t* surface, const FigureLayout& layout, unsigned layers, bool pixel_grid) {
  cairo_t* cr = cairo_create(surface);
  paint_figure(cr, layout, layers, pixel_grid);
  cairo_destroy(cr);
}

// An ARGB32 surface of the figure's pixels.
Surface raster(const scene::PlotFigure& figure, int width, int height, unsigned layers) {
  const FigureLayout layout = layout_figure(figure, width, height);
  Surface surface = owned(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height));
  paint(surface.get(), layout, layers, true);
  cairo_surface_flush(surface.get());
  return surface;
}

std::string xml_escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

// Cairo names each surface's group after a counter of every surface the process made ("surface42"):
// numbered in the order they appear instead, the same figure gives the same file in any process.
std::string renumbered_surfaces(const std::string& svg) {
  static const std::regex surface_id("surface([0-9]+)");
  std::map<std::string, int> numbers;
  std::string out;
  auto last = svg.cbegin();
  for (std::sregex_iterator it(svg.begin(), svg.end(), surface_id), end; it != end; ++it) {
    const auto [entry, added] = numbers.emplace((*it)[1].str(), static_cast<int>(numbers.size()) + 1);
    out.append(last, (*it)[0].first).append("surface" + std::to_string(entry->second));
    last = (*it)[0].second;
  }
  return out.append(last, svg.cend());
}

void write_svg(const FigureLayout& layout, const scene::PlotFigure& figure, const std::filesystem::path& path) {
  std::string svg;
  const Surface surface =
      owned(cairo_svg_surface_create_for_stream(append_to_string, &svg, layout.width, layout.height));
  paint(surface.get(), layout, kAllLayers, false);
  finish(surface.get(), path, "SVG");
  // The words for search and screen readers, after the root element's start tag.
  std::string words = "<title>" + xml_escaped(figure.title) + "</title>\n<desc>";
  for (const TextItem& t : layout.texts) words += xml_escaped(t.text) + "\n";
  words += "</desc>\n";
  svg = renumbered_surfaces(svg);
  svg.insert(svg.find('>', svg.find("<svg")) + 1, "\n" + words);
  std::ofstream file(path, std::ios::binary);
  file << svg;
  if (!file.flush()) throw InputError(path.string(), 0, "cannot write the SVG file");
}

void write_pdf(const FigureLayout& layout, const scene::PlotFigure& figure, const std::filesystem::path& path) {
  const Surface surface = owned(cairo_pdf_surface_create(path.c_str(), layout.width, layout.height));
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_TITLE, figure.title.c_str());
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATOR, "flapsim " FLAPSIM_VERSION);
  // No creation date, so the same figure gives the same bytes.
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATE_DATE, "");
  paint(surface.get(), layout, kAllLayers, false);
  finish(surface.get(), path, "PDF");
}

}  // namespace

PlotFormat parse_plot_format(const std::string& text, const std::string& option) {
  if (text == "png") return PlotFormat::Png;
  if (text == "svg") return PlotFormat::Svg;
  if (text == "pdf") return PlotFormat::Pdf;
  throw InputError(option + ": expected png, svg or pdf, got '" + text + "'");
}

const char* extension(PlotFormat format) {
  switch (format) {
    case PlotFormat::Png: return "png";
    case PlotFormat::Svg: return "svg";
    case PlotFormat::Pdf: return "pdf";
  }
  return "";
}

void write_plot(const scene::PlotFigure& figure, const std::filesystem::path& path, PlotFormat format, double width,
                double height) {
  if (format == PlotFormat::Png) {
    const Surface surface =
        raster(figure, static_cast<int>(std::lround(width)), static_cast<int>(std::lround(height)), kAllLayers);
    const cairo_status_t status = cairo_surface_write_to_png(surface.get(), path.c_str());
    if (status != CAIRO_STATUS_SUCCESS)
      throw InputError(path.string(), 0, std::string("cannot write the PNG image: ") + cairo_status_to_string(status));
    return;
  }
  const FigureLayout layout = layout_figure(figure, width, height);
  if (format == PlotFormat::Svg)
    write_svg(layout, figure, path);
  else
    write_pdf(layout, figure, path);
}

render::Image plot_image(const scene::PlotFigure& figure, int width, int height, unsigned layers) {
  const Surface surface = raster(figure, width, height, layers);
  const unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  render::Image image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      std::uint32_t argb;  // premultiplied, in the machine's byte order
      std::memcpy(&argb, data + static_cast<std::size_t>(y) * stride + 4 * x, 4);
      const std::uint32_t a = argb >> 24;
      std::uint8_t* p = image.pixel(x, y);
      for (int c = 0; c < 3; ++c) {
        const std::uint32_t premultiplied = (argb >> (16 - 8 * c)) & 0xff;
        p[c] = static_cast<std::uint8_t>(a ? (premultiplied * 255 + a / 2) / a : 0);  // as Cairo's PNG writer
      }
      p[3] = static_cast<std::uint8_t>(a);
    }
  return image;
}

}  // namespace flapsim::plot
