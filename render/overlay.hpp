// The scene's 2-D parts drawn with Dear ImGui over the 3-D image: the panel (title, rows, legend, colour
// bars, plot) in the top-right corner fitted to the image's height, the plot in the scene's plot area when
// it has one, the colour bars in the bottom-right corner when there is no panel; then labels near their
// anchors' image positions and the time in a corner of the view, placed so that none covers the drawing,
// one of those windows or another label (render/label_placement.hpp), each in its colour made readable
// on the scene's background (core/scene/colour_contrast.hpp). Text is anti-aliased DejaVu Sans (the time
// DejaVu Sans Mono, so its digits do not shift from frame to frame) at 12 px times the UI scale. No
// platform backend: the display size and a fixed time step are set by hand and nothing is saved (no
// imgui.ini), so the same scene gives the same pixels.
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include "core/scene/scene.hpp"
#include "render/label_placement.hpp"
#include "render/ui_fonts.hpp"
#include "render/view_transform.hpp"

struct ImGuiContext;

namespace flapsim::render {

// Where the overlay put its texts in the last image, in image pixels: for tests that nothing overlaps.
struct OverlayLayout {
  std::vector<ImageRect> labels;      // the scene's labels in order, then the time when shown
  std::vector<ImageRect> windows;     // the panel, the plot's and the colour bar's, those drawn
  std::vector<ImageRect> plot_texts;  // the plot's title, series names and range numbers
  std::optional<ImageRect> plot_box;  // the plot's data box
};

class Overlay {
 public:
  // Needs a current context. Text is 12 * ui_scale pixels high. Throws FontUnavailable.
  explicit Overlay(float ui_scale);
  ~Overlay();
  Overlay(const Overlay&) = delete;
  Overlay& operator=(const Overlay&) = delete;

  // Draws into the bound framebuffer, `width` x `height` pixels.
  void draw(const scene::Scene& scene, const ViewTransform& view, int width, int height);
  const OverlayLayout& layout() const { return layout_; }

 private:
  void build_windows(const scene::Scene& scene, const ViewTransform& view);
  std::vector<ImageRect> place_labels(const scene::Scene& scene, const ViewTransform& view,
                                      const std::vector<ImageRect>& windows);
  void draw_labels(const scene::Scene& scene, const std::vector<ImageRect>& boxes);
  void panel_window(const scene::Panel& panel, const std::vector<const scene::ColourBar*>& bars, bool plot_elsewhere,
                    const PixelRect& viewport);
  void plot_window(const scene::Plot& plot, const scene::Viewport& area);
  void plot_box(const scene::Plot& plot, std::optional<float> box_height);

  // What the first ImGui frame of an image measures of the panel, so that the second fits it in the
  // image's height: the last rows, then the legend, are left out until it does.
  struct PanelFit {
    std::size_t rows_shown = std::numeric_limits<std::size_t>::max();
    bool legend_shown = true;
    std::vector<float> row_heights;  // px, (rows drawn)
    float legend_height = 0;         // px
    float height = 0;                // the window's, px
    float overflow = 0;              // px below the image's bottom margin
    // Leaves out what must go for the measured panel to fit.
    void shrink_to_fit();
  };

  ImGuiContext* context_ = nullptr;
  float ui_scale_;
  UiFonts fonts_;
  PanelFit fit_;
  OverlayLayout layout_;
};

}  // namespace flapsim::render
