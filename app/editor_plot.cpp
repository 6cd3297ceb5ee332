// The curvature plot under the canvas (Ctrl+Shift+K): the panel that holds app/curvature_plot's widget.
#include <imgui.h>

#include "app/editor.hpp"

namespace continuum::app {

void Editor::drawPlot() {
  const render::ScreenRect& r = layout_.plot;
  if (r.height <= 0.0 || r.width <= 0.0) return;
  ImGui::SetNextWindowPos(ImVec2(static_cast<float>(r.x), static_cast<float>(r.y)), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(r.width), static_cast<float>(r.height)), ImGuiCond_Always);
  constexpr ImGuiWindowFlags kFlags = ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize |
                                      ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse |
                                      ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoScrollbar |
                                      ImGuiWindowFlags_NoBringToFrontOnFocus;
  if (ImGui::Begin("##curvature plot", nullptr, kFlags)) ImGui::TextUnformatted("Curvature plot");
  ImGui::End();
}

}  // namespace continuum::app
