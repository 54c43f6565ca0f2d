#include "render/imgui_painter.hpp"

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <stdexcept>

namespace flapsim::render {

ImGuiPainter::ImGuiPainter(ImGuiContext* context) : context_(context) {
  ImGuiContext* previous = ImGui::GetCurrentContext();
  ImGui::SetCurrentContext(context_);
  if (!ImGui_ImplOpenGL3_Init("#version 330 core") || !ImGui_ImplOpenGL3_CreateDeviceObjects()) {
    ImGui::SetCurrentContext(previous);
    throw std::runtime_error("Dear ImGui's OpenGL 3 backend did not initialise for the session's panels");
  }
  ImGui::SetCurrentContext(previous);
}

ImGuiPainter::~ImGuiPainter() {
  ImGui::SetCurrentContext(context_);
  ImGui_ImplOpenGL3_Shutdown();
}

void ImGuiPainter::draw() const {
  ImGui::SetCurrentContext(context_);
  if (ImDrawData* data = ImGui::GetDrawData()) ImGui_ImplOpenGL3_RenderDrawData(data);
}

}  // namespace flapsim::render
