// `continuum render INPUT -o OUT.png [options]` (FORMAT.md): draws a document, fit input or spline offscreen
// (OSMesa) with the scene renderer and writes an 8-bit RGB PNG. Never touches GLFW or the display.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace continuum::app {

/// args are the verb's arguments (after "render"). Exit codes as FORMAT.md: 0, 2 usage/input, 1 environment.
int runRenderVerb(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err);

}  // namespace continuum::app
