// The frame code shared by the window and the offscreen paths: after the platform has filled ImGui's io
// (display size, delta time, input) it builds the editor's UI, clears the framebuffer and draws ImGui's
// draw data with the OpenGL 3 backend. The caller presents the frame.
#pragma once

#include "app/editor.hpp"
#include "render/context.hpp"

namespace continuum::app {

/// Renders one editor frame into the current GL context, `framebuffer` pixels large.
void runEditorFrame(Editor& editor, render::Size framebuffer);

}  // namespace continuum::app
