// The frame code shared by the window and the offscreen paths. After the platform has filled ImGui's io
// (display size in screen coordinates, framebuffer scale, delta time, input) it builds the editor's UI and
// scene, clears the framebuffer, draws the canvas with the scene renderer (render::Renderer: the same
// code into the GLFW window and into an OSMesa buffer) and then ImGui's panels, status bar and text
// overlays on top with the OpenGL 3 backend. The caller presents the frame. The frame-time benchmark's
// baseline draws the canvas through app::NaiveCanvas instead (--naive-canvas).
#pragma once

#include "app/editor.hpp"
#include "app/imgui_session.hpp"
#include "render/context.hpp"
#include "render/renderer.hpp"

namespace continuum::app {

class NaiveCanvas;

/// Where the CPU time of one frame went, in seconds (the window's --frame-log).
struct FrameStages {
  double ui = 0.0;      ///< ImGui's new frame and the editor's UI and scene (Editor::buildFrame).
  double canvas = 0.0;  ///< The canvas: render::Renderer::draw, or filling the naive canvas's draw list.
  double imgui = 0.0;   ///< ImGui::Render and ImGui's OpenGL 3 pass (with the naive canvas's list, if any).
};

/// Renders one editor frame into the current GL context, whose default framebuffer is `framebuffer`
/// pixels large. The pixel ratio (framebuffer pixels per screen coordinate) is io.DisplayFramebufferScale,
/// as ImGui's own pass uses it; `renderer` was created on this context. When the canvas's geometry is more
/// than GL can be given (render::Renderer::draw), the canvas shows its background, the panels are drawn,
/// the message is posted to the editor and returned. With `naive`, the canvas is drawn by it instead of
/// `renderer` (ImGui's pass draws its list before the panels); with `stages`, the frame's times go there.
core::Status runEditorFrame(Editor& editor, render::Renderer& renderer, render::Size framebuffer,
                            NaiveCanvas* naive = nullptr, FrameStages* stages = nullptr);

/// Between frames: applies the UI scale and theme the editor asked for (View menu) to the ImGui session and
/// tells the editor the new metrics.
void applyStyleRequest(Editor& editor, ImGuiSession& session);

}  // namespace continuum::app
