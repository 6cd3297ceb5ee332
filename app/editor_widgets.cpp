#include "app/editor_widgets.hpp"

#include <cmath>
#include <cstdio>

#include "app/scene_builder.hpp"

namespace continuum::app::widgets {

ImU32 toImU32(render::Rgb c, float alpha) {
  return IM_COL32(c[0], c[1], c[2], static_cast<int>(std::lround(alpha * 255.0f)));
}

ImU32 toImU32(render::Rgba c) {
  return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, c.a));
}

ImVec4 toImVec4(render::Rgb c) {
  return ImVec4(c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f, 1.0f);
}

core::WorldRect toWorldRect(const core::Box<2>& b) {
  return {b.lo.x, b.lo.y, b.hi.x, b.hi.y};
}

core::Box<2> toBox(const core::WorldRect& r) {
  core::Box<2> box;
  box.add(core::Vec2{r.x0, r.y0});
  box.add(core::Vec2{r.x1, r.y1});
  return box;
}

std::string fileName(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string formatNumber(double v, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
  return buffer;
}

std::string fitText(const std::string& text, float width) {
  if (ImGui::CalcTextSize(text.c_str()).x <= width) return text;
  std::size_t keep = text.size();
  while (keep > 0) {
    --keep;
    while (keep > 0 && (static_cast<unsigned char>(text[keep]) & 0xC0) == 0x80) --keep;
    const std::string cut = text.substr(0, keep) + "\u2026";
    if (ImGui::CalcTextSize(cut.c_str()).x <= width) return cut;
  }
  return {};
}

// A knot glyph as a small panel icon (legend, knot table), centred at `c` (screen pixels), `size` pixels
// across as render::Glyph::sizePx: the shapes of assets/shaders/glyph.frag.glsl in the colours of
// app::modeStyle, drawn with ImGui primitives. The canvas's glyphs are the renderer's; only these are ImGui's.
void drawModeIcon(ImDrawList& list, ImVec2 c, core::KnotMode mode, float size) {
  const ModeStyle style = modeStyle(mode);
  const ImU32 fill = toImU32(style.fill);
  const ImU32 outline = toImU32(kKnotGlyphOutline);
  const float r = 0.5f * size;
  switch (style.shape) {
    case render::GlyphShape::Square: {
      const float h = 0.82f * r;
      list.AddRectFilled(ImVec2(c.x - h, c.y - h), ImVec2(c.x + h, c.y + h), fill);
      list.AddRect(ImVec2(c.x - h, c.y - h), ImVec2(c.x + h, c.y + h), outline);
      break;
    }
    case render::GlyphShape::Diamond: {
      const float d = 1.2f * r;
      const ImVec2 a(c.x, c.y - d), b(c.x + d, c.y), e(c.x, c.y + d), f(c.x - d, c.y);
      list.AddQuadFilled(a, b, e, f, fill);
      list.AddQuad(a, b, e, f, outline);
      break;
    }
    case render::GlyphShape::Triangle: {  // Circumradius 1.3 r about the centroid, one vertex up.
      const float d = 1.3f * r;
      const ImVec2 a(c.x, c.y - d), b(c.x + 0.866f * d, c.y + 0.5f * d), e(c.x - 0.866f * d, c.y + 0.5f * d);
      list.AddTriangleFilled(a, b, e, fill);
      list.AddTriangle(a, b, e, outline);
      break;
    }
    case render::GlyphShape::Ring:
      list.AddCircleFilled(c, r, fill, 24);
      list.AddCircleFilled(c, 0.45f * r, IM_COL32_WHITE, 16);
      list.AddCircle(c, 0.45f * r, outline, 16);
      list.AddCircle(c, r, outline, 24);
      break;
    case render::GlyphShape::Circle:
    case render::GlyphShape::HandleDot:
      list.AddCircleFilled(c, r, fill, 24);
      list.AddCircle(c, r, outline, 24);
      break;
  }
}

// The icon of `mode` as an item one text line square, so it sits in line with the text after it.
void modeIcon(core::KnotMode mode, float size) {
  const float h = ImGui::GetTextLineHeight();
  const ImVec2 at = ImGui::GetCursorScreenPos();
  drawModeIcon(*ImGui::GetWindowDrawList(), ImVec2(at.x + 0.5f * h, at.y + 0.5f * h), mode, size);
  ImGui::Dummy(ImVec2(h, h));
}

}  // namespace continuum::app::widgets
