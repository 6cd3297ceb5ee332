#include "app/editor_frame.hpp"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "render/frame.hpp"

namespace continuum::app {

core::Status runEditorFrame(Editor& editor, render::Renderer& renderer, render::Size framebuffer) {
  ImGui_ImplOpenGL3_NewFrame();
  // ImGui::NewFrame floors io.MousePos to whole pixels; the canvas wants the pointer as the platform gave it.
  const ImVec2 pointer = ImGui::GetIO().MousePos;
  editor.setPointer(core::Vec2{pointer.x, pointer.y});
  ImGui::NewFrame();
  editor.buildFrame();
  ImGui::Render();
  // One ratio for both passes: ImGui scales its clip rectangles by the same io.DisplayFramebufferScale.
  const float ratio = ImGui::GetIO().DisplayFramebufferScale.x;
  render::beginFrame(framebuffer, colours::kCanvas);
  core::Status canvas = renderer.draw(editor.scene(), editor.view(), framebuffer, ratio > 0.0f ? ratio : 1.0);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  if (!canvas) editor.post("The canvas cannot be drawn: " + canvas.error().message, Severity::Error);
  return canvas;
}

void applyStyleRequest(Editor& editor, ImGuiSession& session) {
  const std::optional<Editor::StyleRequest> request = editor.takeStyleRequest();
  if (!request) return;
  session.setStyle(request->scale, request->theme);
  editor.setMetrics(session.metrics(), session.theme());
}

}  // namespace continuum::app
