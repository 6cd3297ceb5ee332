// `continuum render` (FORMAT.md): one or many pictures of documents, fit inputs or splines, drawn offscreen
// (OSMesa) through one GL context and written as 8-bit RGB PNGs. Never touches GLFW or the display. Built
// into continuum_editor (it draws with the editor's scene builder), not into continuum_cli.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace continuum::app {

/// args are the verb's arguments (after "render"). Exit codes as FORMAT.md: 0, 2 usage/input, 1 environment.
int runRenderVerb(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err);

}  // namespace continuum::app
