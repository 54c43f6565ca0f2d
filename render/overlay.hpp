// The scene's 2-D parts drawn with Dear ImGui over the 3-D image: labels at their anchors' image
// positions, the panel (title, rows, legend, colour bar, plot) in the top-right corner fitted to the
// image's height, the plot in the scene's plot area when it has one, the colour bar in the bottom-right
// corner when there is no panel, and the time in the top-left. No platform backend: the display size and a fixed time step are
// set by hand, the font is ImGui's built-in ProggyClean and nothing is saved (no imgui.ini), so the same
// scene gives the same pixels.
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

#include "core/scene/scene.hpp"
#include "render/view_transform.hpp"

struct ImGuiContext;

namespace flapsim::render {

class Overlay {
 public:
  // Needs a current context. The font is ProggyClean at 13 * ui_scale pixels.
  explicit Overlay(int ui_scale);
  ~Overlay();
  Overlay(const Overlay&) = delete;
  Overlay& operator=(const Overlay&) = delete;

  // Draws into the bound framebuffer, `width` x `height` pixels.
  void draw(const scene::Scene& scene, const ViewTransform& view, int width, int height);

 private:
  void build_frame(const scene::Scene& scene, const ViewTransform& view);
  void panel_window(const scene::Panel& panel, const scene::ColourBar* bar, bool plot_elsewhere,
                    const PixelRect& viewport);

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
  int ui_scale_;
  PanelFit fit_;
};

}  // namespace flapsim::render
