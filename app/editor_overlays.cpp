// The editor's teaching overlays that live only in the window (issue 13): the influence tint while a knot
// is dragged. (The overlays a document stores, drawn by `render --editor-style` too, are in the scene.)
#include <algorithm>
#include <cmath>

#include <imgui.h>

#include "app/editor.hpp"
#include "app/editor_widgets.hpp"
#include "core/edit.hpp"

namespace continuum::app {

using namespace widgets;

namespace {

// Segments that moved less than this (pixels) in the drag are not tinted.
constexpr double kInfluenceFloorPx = 0.5;

}  // namespace

void Editor::drawInfluenceTint(ImDrawList& list) const {
  // While a drag goes on: every segment tinted by how far its control points moved since the button went
  // down, from pale (a fraction of a pixel more than the floor) to deep red (the segment that moved most).
  // Handle modes move a few segments around the knot (local influence); a C² interpolation moves them all,
  // less and less with distance (global influence).
  if (!influence_) return;
  const core::Document* before = controller_.dragStart();
  if (!before) return;
  const core::Document& now = controller_.document();
  struct Moved {
    const core::Curve* curve;
    std::size_t segment;
    double px;
  };
  std::vector<Moved> moved;
  double most = 0.0;
  const double scale = view_.scale();
  for (const core::Curve& curve : now.curves) {
    const auto at = core::findCurve(*before, curve.id);
    if (!at) continue;
    const core::Curve& old = before->curves[static_cast<std::size_t>(*at)];
    const std::size_t n = curve.knots.size();
    if (old.knots.size() != n || old.closed != curve.closed || n < 2) continue;
    const std::size_t segments = curve.closed ? n : n - 1;
    auto shift = [&](core::Vec2 a, core::Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y) * scale; };
    for (std::size_t j = 0; j < segments; ++j) {
      const core::Knot &a = curve.knots[j], &b = curve.knots[(j + 1) % n];
      const core::Knot &a0 = old.knots[j], &b0 = old.knots[(j + 1) % n];
      const double px = std::max({shift(a.p, a0.p), shift(a.out, a0.out), shift(b.in, b0.in), shift(b.p, b0.p)});
      if (px < kInfluenceFloorPx) continue;
      moved.push_back({&curve, j, px});
      most = std::max(most, px);
    }
  }
  if (moved.empty()) return;
  const render::ScreenRect& c = layout_.canvas;
  list.PushClipRect(ImVec2(static_cast<float>(c.x), static_cast<float>(c.y)),
                    ImVec2(static_cast<float>(c.x + c.width), static_cast<float>(c.y + c.height)), true);
  auto screen = [&](core::Vec2 w) {
    const core::Vec2 s = view_.toScreen(w);
    return ImVec2(static_cast<float>(s.x), static_cast<float>(s.y));
  };
  const float width = 7.0f * metrics_.scale;
  for (const Moved& m : moved) {
    const double share = std::log1p(m.px) / std::log1p(most);  // Logarithmic: small moves still show.
    const float alpha = static_cast<float>(0.15 + 0.55 * share);
    const ImU32 colour = toImU32(render::Rgb{255, static_cast<std::uint8_t>(200 - 170 * share), 0}, alpha);
    const std::size_t n = m.curve->knots.size();
    const core::Knot &a = m.curve->knots[m.segment], &b = m.curve->knots[(m.segment + 1) % n];
    list.AddBezierCubic(screen(a.p), screen(a.out), screen(b.in), screen(b.p), colour, width, 16);
  }
  list.PopClipRect();
}

}  // namespace continuum::app
