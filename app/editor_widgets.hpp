// Small ImGui helpers the editor's panels, menus and dialogs share: colour conversions, number and file-name
// formatting, text cut to a width, and the knot-mode icons (the canvas's glyph shapes and colours drawn with
// ImGui primitives, for the legend, the toolbar, the menus and the inspectors).
#pragma once

#include <string>

#include <imgui.h>

#include "core/document.hpp"
#include "render/image.hpp"
#include "render/scene.hpp"

namespace continuum::app::widgets {

ImU32 toImU32(render::Rgb c, float alpha = 1.0f);
ImU32 toImU32(render::Rgba c);
ImVec4 toImVec4(render::Rgb c);
core::WorldRect toWorldRect(const core::Box<2>& b);
core::Box<2> toBox(const core::WorldRect& r);
/// The last component of a path.
std::string fileName(const std::string& path);
/// `v` with `digits` significant digits (%g).
std::string formatNumber(double v, int digits = 4);
/// `text` cut at a UTF-8 character boundary and ended with an ellipsis so that it is at most `width` wide.
std::string fitText(const std::string& text, float width);
/// A knot glyph as a panel icon centred at `c`, `size` pixels across (render::Glyph::sizePx).
void drawModeIcon(ImDrawList& list, ImVec2 c, core::KnotMode mode, float size);
/// The icon of `mode` as an item one text line square, so it sits in line with the text after it.
void modeIcon(core::KnotMode mode, float size);

}  // namespace continuum::app::widgets
