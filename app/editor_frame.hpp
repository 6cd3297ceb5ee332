// The frame code shared by the window and the offscreen paths. After the platform has filled ImGui's io
// (display size in screen coordinates, framebuffer scale, delta time, input) it builds the editor's UI and
// scene, clears the framebuffer, draws the canvas with the scene renderer (render::Renderer: the same
// code into the GLFW window and into an OSMesa buffer) and then ImGui's panels, status bar and text
// overlays on top with the OpenGL 3 backend. The caller presents the frame.
#pragma once

#include "app/editor.hpp"
#include "app/imgui_session.hpp"
#include "render/context.hpp"
#include "render/renderer.hpp"

namespace continuum::app {

/// Renders one editor frame into the current GL context, whose default framebuffer is `framebuffer`
/// pixels large. The pixel ratio (framebuffer pixels per screen coordinate) is io.DisplayFramebufferScale,
/// as ImGui's own pass uses it; `renderer` was created on this context. When the canvas's geometry is more
/// than GL can be given (render::Renderer::draw), the canvas shows its background, the panels are drawn,
/// the message is posted to the editor and returned.
core::Status runEditorFrame(Editor& editor, render::Renderer& renderer, render::Size framebuffer);

/// Between frames: applies the UI scale and theme the editor asked for (View menu) to the ImGui session and
/// tells the editor the new metrics.
void applyStyleRequest(Editor& editor, ImGuiSession& session);

}  // namespace continuum::app
