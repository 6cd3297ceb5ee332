// The editor in a window: GLFW + ImGui's GLFW platform backend around the shared frame code (the canvas
// drawn by render::Renderer, the panels by ImGui), one context and one renderer for the window's lifetime.
#pragma once

#include <iosfwd>

#include "app/options.hpp"

namespace continuum::app {

/// Opens the window and runs the editor until Ctrl+Q or the window is closed. Returns the exit code: 0, or
/// 1 with a message on `err` when no window with a GL 3.3 core context can be opened.
int runWindow(const EditorOptions& options, std::istream& in, std::ostream& err);

}  // namespace continuum::app
