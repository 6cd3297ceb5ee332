#include "app/editor_frame.hpp"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "render/frame.hpp"

namespace continuum::app {

void runEditorFrame(Editor& editor, render::Size framebuffer) {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  editor.buildFrame();
  ImGui::Render();
  render::beginFrame(framebuffer, colours::kCanvas);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace continuum::app
