#include "app/naive_canvas.hpp"

#include <algorithm>
#include <cmath>

#include "app/editor_widgets.hpp"
#include "app/scene_builder.hpp"
#include "render/flatten.hpp"
#include "render/scene.hpp"

namespace continuum::app {

namespace {

using core::Vec2;

// The real canvas's styles (app/scene_builder.cpp, render/scene.hpp), widths in screen pixels at UI scale 1.
constexpr double kCombAutoFraction = 0.15;
constexpr float kToothWidthPx = 1.0f;
constexpr ImU32 kToothColour = IM_COL32(200, 70, 70, 191);  // Alpha 0.75.
constexpr float kEnvelopeWidthPx = 1.5f;
constexpr ImU32 kEnvelopeColour = IM_COL32(190, 40, 40, 255);
constexpr float kTickWidthPx = 1.5f;
constexpr ImU32 kTickColour = IM_COL32(120, 20, 20, 255);
constexpr float kHandleLineWidthPx = 1.0f;
constexpr ImU32 kHandleLineColour = IM_COL32(120, 128, 140, 255);
constexpr float kHandleDotSizePx = 6.0f;
constexpr ImU32 kHandleDotFill = IM_COL32(255, 255, 255, 255);
constexpr ImU32 kHandleDotOutline = IM_COL32(90, 98, 110, 255);

ImVec2 screen(const render::View& view, Vec2 world) {
  const Vec2 p = view.toScreen(world);
  return ImVec2(static_cast<float>(p.x), static_cast<float>(p.y));
}

/// The teeth of every segment of `curve` (density + 1 each) at the comb's scale: the curve's own, else the
/// automatic one, which needs the largest curvature of all teeth, so they are computed at scale 1 and then
/// scaled.
void combTeeth(const core::Curve& curve, std::vector<core::CombTooth<2>>& out) {
  out.clear();
  const std::size_t n = app::segmentCount(curve);
  core::Bezier2 seg;
  core::Box<2> control;
  double maxKappa = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    segmentOf(curve, j, seg);
    for (const Vec2& q : seg.p) control.add(q);
    core::appendCombTeeth(seg, 1.0, curve.comb.density, out);
  }
  for (const core::CombTooth<2>& t : out) maxKappa = std::max(maxKappa, std::abs(t.kappa));
  const double scale =
      curve.comb.scale ? *curve.comb.scale : core::autoCombScaleOf(control.extent(), maxKappa, kCombAutoFraction);
  for (core::CombTooth<2>& t : out) t.tip = t.base + scale * (t.tip - t.base);
}

void drawGrid(ImDrawList& list, const render::View& view) {
  const render::Grid grid;  // The scene's colours and spacing.
  const render::ScreenRect& c = view.canvas();
  const render::GridSpacing spacing = render::gridSpacing(view.scale(), grid.targetSpacingPx);
  const auto every = static_cast<long long>(std::llround(spacing.major / spacing.minor));
  const Vec2 origin = view.toScreen(Vec2{0.0, 0.0});
  const double ppu = view.scale();
  // On pixel centres: ImGui adds half a pixel to a line's ends itself.
  const auto snap = [](double v) { return static_cast<float>(std::floor(v)); };
  const float top = static_cast<float>(c.y), bottom = static_cast<float>(c.y + c.height);
  const float left = static_cast<float>(c.x), right = static_cast<float>(c.x + c.width);
  const auto lines = [&](bool major, const render::Rgba& colour) {
    const ImU32 col = widgets::toImU32(colour);
    const auto i0 = static_cast<long long>(std::ceil((c.x - origin.x) / ppu / spacing.minor));
    const auto i1 = static_cast<long long>(std::floor((c.x + c.width - origin.x) / ppu / spacing.minor));
    const auto j0 = static_cast<long long>(std::ceil((origin.y - c.y - c.height) / ppu / spacing.minor));
    const auto j1 = static_cast<long long>(std::floor((origin.y - c.y) / ppu / spacing.minor));
    if (i1 - i0 > 20000 || j1 - j0 > 20000) return;
    for (long long i = i0; i <= i1; ++i) {
      if (i == 0 || ((i % every) == 0) != major) continue;
      const float x = snap(origin.x + static_cast<double>(i) * spacing.minor * ppu);
      list.AddLine(ImVec2(x, top), ImVec2(x, bottom), col);
    }
    for (long long j = j0; j <= j1; ++j) {
      if (j == 0 || ((j % every) == 0) != major) continue;
      const float y = snap(origin.y - static_cast<double>(j) * spacing.minor * ppu);
      list.AddLine(ImVec2(left, y), ImVec2(right, y), col);
    }
  };
  lines(false, grid.minor);
  lines(true, grid.major);
  const ImU32 axes = widgets::toImU32(grid.axes);
  list.AddLine(ImVec2(snap(origin.x), top), ImVec2(snap(origin.x), bottom), axes);
  list.AddLine(ImVec2(left, snap(origin.y)), ImVec2(right, snap(origin.y)), axes);
}

}  // namespace

NaiveCanvas::NaiveCanvas() : list_(ImGui::GetDrawListSharedData()) {}

void NaiveCanvas::draw(const core::Document& doc, const render::View& view, const NaiveCanvasStyle& style) {
  ImDrawList& list = list_;
  // As ImGui starts its own lists every frame (its font texture for the anti-aliased lines).
  list._ResetForNewFrame();
  list.PushTextureID(ImGui::GetIO().Fonts->TexID);
  const render::ScreenRect& c = view.canvas();
  const ImVec2 lo(static_cast<float>(c.x), static_cast<float>(c.y));
  const ImVec2 hi(static_cast<float>(c.x + c.width), static_cast<float>(c.y + c.height));
  list.PushClipRect(lo, hi);
  const render::Scene colours;  // Background, selection and hover rings.
  list.AddRectFilled(lo, hi, widgets::toImU32(colours.background));
  if (style.grid) drawGrid(list, view);

  const float w = style.uiScale;
  teeth_.resize(doc.curves.size());
  for (std::size_t i = 0; i < doc.curves.size(); ++i) {
    const core::Curve& curve = doc.curves[i];
    teeth_[i].clear();
    if (curve.comb.on) combTeeth(curve, teeth_[i]);
  }
  // The scene's order: comb teeth; tip envelopes and handle lines; curves; joint ticks; handle dots and knots.
  for (const std::vector<core::CombTooth<2>>& teeth : teeth_) {
    for (const core::CombTooth<2>& t : teeth)
      list.AddLine(screen(view, t.base), screen(view, t.tip), kToothColour, kToothWidthPx * w);
  }
  for (std::size_t i = 0; i < doc.curves.size(); ++i) {
    const core::Curve& curve = doc.curves[i];
    const std::vector<core::CombTooth<2>>& teeth = teeth_[i];
    const std::size_t perSegment = static_cast<std::size_t>(curve.comb.density) + 1;
    for (std::size_t from = 0; from < teeth.size(); from += perSegment) {
      points_.clear();
      for (std::size_t k = from; k < from + perSegment; ++k) points_.push_back(screen(view, teeth[k].tip));
      list.AddPolyline(points_.data(), static_cast<int>(points_.size()), kEnvelopeColour, ImDrawFlags_None,
                       kEnvelopeWidthPx * w);
    }
    if (app::segmentCount(curve) == 0) continue;
    for (std::size_t k = 0; k < curve.knots.size(); ++k) {
      const core::Knot& knot = curve.knots[k];
      points_.clear();
      if (hasIn(curve, k)) points_.push_back(screen(view, knot.in));
      points_.push_back(screen(view, knot.p));
      if (hasOut(curve, k)) points_.push_back(screen(view, knot.out));
      if (points_.size() > 1)
        list.AddPolyline(points_.data(), static_cast<int>(points_.size()), kHandleLineColour, ImDrawFlags_None,
                         kHandleLineWidthPx * w);
    }
  }
  for (const core::Curve& curve : doc.curves) {
    const ImU32 col = widgets::toImU32(render::parseHexColour(curve.style.color.c_str()));
    const float width = static_cast<float>(curve.style.width) * w;
    core::Bezier2 seg;
    for (std::size_t j = 0; j < app::segmentCount(curve); ++j) {
      segmentOf(curve, j, seg);
      list.AddBezierCubic(screen(view, seg.p[0]), screen(view, seg.p[1]), screen(view, seg.p[2]),
                          screen(view, seg.p[3]), col, width);
    }
  }
  for (std::size_t i = 0; i < doc.curves.size(); ++i) {
    const std::vector<core::CombTooth<2>>& teeth = teeth_[i];
    if (teeth.empty()) continue;
    const std::size_t perSegment = static_cast<std::size_t>(doc.curves[i].comb.density) + 1;
    // A tick across the curve at every joint, from the last tip of one segment to the first of the next.
    for (std::size_t from = perSegment; from < teeth.size(); from += perSegment)
      list.AddLine(screen(view, teeth[from - 1].tip), screen(view, teeth[from].tip), kTickColour, kTickWidthPx * w);
    if (doc.curves[i].closed)
      list.AddLine(screen(view, teeth.back().tip), screen(view, teeth.front().tip), kTickColour, kTickWidthPx * w);
  }
  const ImU32 selection = widgets::toImU32(colours.selection), hover = widgets::toImU32(colours.hover);
  const float knotSize = kKnotGlyphSizePx * w, dotRadius = 0.5f * kHandleDotSizePx * w;
  for (const core::Curve& curve : doc.curves) {
    if (app::segmentCount(curve) == 0) continue;
    for (std::size_t k = 0; k < curve.knots.size(); ++k) {
      for (const bool in : {true, false}) {
        if (in ? !hasIn(curve, k) : !hasOut(curve, k)) continue;
        const ImVec2 p = screen(view, in ? curve.knots[k].in : curve.knots[k].out);
        list.AddCircleFilled(p, dotRadius, kHandleDotFill, 12);
        list.AddCircle(p, dotRadius, kHandleDotOutline, 12);
      }
    }
    for (const core::Knot& knot : curve.knots) {
      const ImVec2 p = screen(view, knot.p);
      widgets::drawModeIcon(list, p, knot.mode, knotSize);
      // The rings of render/scene.hpp's glyphs: a soft one further out for the hovered knot.
      const bool selected = style.selected.count(knot.id) != 0;
      const bool hovered = style.hovered && *style.hovered == knot.id;
      if (hovered) list.AddCircle(p, 0.5f * knotSize + (selected ? 5.25f : 2.0f), hover, 24, selected ? 3.5f : 4.0f);
      if (selected) list.AddCircle(p, 0.5f * knotSize + 2.25f, selection, 24, 2.5f);
    }
  }
  list.PopClipRect();
  list.PopTextureID();
}

ImDrawData withListUnder(const ImDrawData& data, ImDrawList& under, std::vector<ImDrawList*>& lists) {
  lists.assign(1, &under);
  lists.insert(lists.end(), data.CmdLists, data.CmdLists + data.CmdListsCount);
  ImDrawData result = data;
  result.CmdLists = lists.data();
  result.CmdListsCount = static_cast<int>(lists.size());
  result.TotalVtxCount += under.VtxBuffer.Size;
  result.TotalIdxCount += under.IdxBuffer.Size;
  return result;
}

}  // namespace continuum::app
