#include "app/editor_frame.hpp"

#include <chrono>
#include <vector>

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "app/naive_canvas.hpp"
#include "render/frame.hpp"

namespace continuum::app {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point& mark) {
  const Clock::time_point now = Clock::now();
  const double seconds = std::chrono::duration<double>(now - mark).count();
  mark = now;
  return seconds;
}

}  // namespace

core::Status runEditorFrame(Editor& editor, render::Renderer& renderer, render::Size framebuffer, NaiveCanvas* naive,
                            FrameStages* stages) {
  FrameStages times;
  Clock::time_point mark = Clock::now();
  ImGui_ImplOpenGL3_NewFrame();
  // ImGui::NewFrame floors io.MousePos to whole pixels; the canvas wants the pointer as the platform gave it.
  const ImVec2 pointer = ImGui::GetIO().MousePos;
  editor.setPointer(core::Vec2{pointer.x, pointer.y});
  ImGui::NewFrame();
  editor.buildFrame();
  times.ui = secondsSince(mark);
  core::Status canvas = core::Ok{};
  if (naive) {
    const Controller& controller = editor.controller();
    naive->draw(editor.document(), editor.view(),
                NaiveCanvasStyle{controller.gridOn(), editor.metrics().scale, controller.selection(),
                                 controller.hoveredKnot()});
    times.canvas = secondsSince(mark);
    ImGui::Render();
    render::beginFrame(framebuffer, colours::kCanvas);
    std::vector<ImDrawList*> lists;
    ImDrawData data = withListUnder(*ImGui::GetDrawData(), naive->list(), lists);
    ImGui_ImplOpenGL3_RenderDrawData(&data);
    times.imgui = secondsSince(mark);
  } else {
    ImGui::Render();
    times.imgui = secondsSince(mark);
    // One ratio for both passes: ImGui scales its clip rectangles by the same io.DisplayFramebufferScale.
    const float ratio = ImGui::GetIO().DisplayFramebufferScale.x;
    render::beginFrame(framebuffer, colours::kCanvas);
    canvas = renderer.draw(editor.scene(), editor.view(), framebuffer, ratio > 0.0f ? ratio : 1.0);
    times.canvas = secondsSince(mark);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    times.imgui += secondsSince(mark);
  }
  if (stages) *stages = times;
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
