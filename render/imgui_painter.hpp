// With a current GL context: draws the last frame built in a Dear ImGui context that the caller made and
// owns (the interactive session's panels, app/view/ui_panels.hpp) into the bound framebuffer, through the
// OpenGL 3 backend the overlay uses too.
#pragma once

struct ImGuiContext;

namespace flapsim::render {

class ImGuiPainter {
 public:
  // Throws std::runtime_error if the backend does not initialise.
  explicit ImGuiPainter(ImGuiContext* context);
  ~ImGuiPainter();
  ImGuiPainter(const ImGuiPainter&) = delete;
  ImGuiPainter& operator=(const ImGuiPainter&) = delete;

  // Draws the context's last frame (ImGui::Render() called) into the bound framebuffer.
  void draw() const;

 private:
  ImGuiContext* context_;
};

}  // namespace flapsim::render
