#include "app/scene_builder.hpp"

#include "core/curvature.hpp"

namespace continuum::app {
namespace {

render::Rgba rgb(int r, int g, int b, float a = 1.0f) {
  return {r / 255.0f, g / 255.0f, b / 255.0f, a};
}

constexpr double kCombAutoFraction = 0.15;  ///< Auto comb scale: longest tooth 15 % of the curve's extent.

}  // namespace

ModeStyle modeStyle(core::KnotMode mode) {
  using render::GlyphShape;
  switch (mode) {
    case core::KnotMode::C0:
      return {"C\u2070", "C\u2070 corner", GlyphShape::Square, rgb(232, 89, 12)};
    case core::KnotMode::G1:
      return {"G\u00b9", "G\u00b9 smooth", GlyphShape::Diamond, rgb(12, 140, 110)};
    case core::KnotMode::C1:
      return {"C\u00b9", "C\u00b9 symmetric", GlyphShape::Circle, rgb(28, 110, 214)};
    case core::KnotMode::G2:
      return {"G\u00b2", "G\u00b2", GlyphShape::Triangle, rgb(150, 50, 180)};
    case core::KnotMode::C2:
      return {"C\u00b2", "C\u00b2 auto", GlyphShape::Ring, rgb(30, 140, 50)};
  }
  return {"?", "?", GlyphShape::Circle, rgb(0, 0, 0)};
}

render::Scene buildScene(const core::Document& doc, const SceneOptions& o) {
  render::Scene scene;
  scene.background = rgb(255, 255, 255);
  scene.grid.on = o.grid || (o.editorStyle && o.editorGrid);
  const bool knots = o.knots || o.editorStyle, polygon = o.polygon || o.editorStyle;
  for (const core::Curve& curve : doc.curves) {
    const core::BezierSpline2 spline = core::toSpline(curve);
    if (spline.segments.empty()) continue;
    // The curve as flat Bezier points b_0 ... b_{3n}.
    render::CurveStroke stroke;
    stroke.closed = curve.closed;
    for (const auto& seg : spline.segments)
      for (int j = 0; j < 3; ++j) stroke.bezier.push_back(seg.p[j]);
    stroke.bezier.push_back(spline.segments.back().p[3]);
    if (o.editorStyle) {
      stroke.widthPx = static_cast<float>(curve.style.width);
      stroke.colour = render::parseHexColour(curve.style.color.c_str());
    } else {
      stroke.widthPx = o.strokeWidthPx;
      stroke.colour = rgb(26, 26, 26);
    }

    const bool comb = o.comb || (o.editorStyle && curve.comb.on);
    if (comb) {
      const int density = curve.comb.density;
      const double scale = o.combScale        ? *o.combScale
                           : curve.comb.scale ? *curve.comb.scale
                                              : core::autoCombScale(spline, density, kCombAutoFraction);
      core::Comb<2> c = core::curvatureComb(spline, scale, density);
      // The tip envelope, per segment (a G¹ joint shows as a jump between two envelopes).
      for (size_t s = 0; s + 1 < c.segmentStart.size(); ++s) {
        render::Polyline envelope;
        envelope.points.assign(c.tip.begin() + c.segmentStart[s], c.tip.begin() + c.segmentStart[s + 1]);
        envelope.widthPx = 1.5f;
        envelope.colour = rgb(190, 40, 40);
        scene.polylines.push_back(std::move(envelope));
      }
      // A tick across the curve at every joint: from the base to the tips on both sides.
      render::SegmentSet ticks;
      for (size_t s = 0; s < spline.segments.size(); ++s) {
        if (s == 0 && !curve.closed) continue;
        const int at = c.segmentStart[s];
        const int before = s == 0 ? c.segmentStart.back() - 1 : at - 1;
        ticks.a.push_back(c.tip[before]);
        ticks.b.push_back(c.tip[at]);
      }
      ticks.widthPx = 1.5f;
      ticks.colour = rgb(120, 20, 20);
      if (!ticks.a.empty()) scene.ticks.push_back(std::move(ticks));
      // The teeth take the comb's arrays (last: envelopes and ticks read the tips), not copies of them.
      render::SegmentSet teeth;
      teeth.a = std::move(c.base);
      teeth.b = std::move(c.tip);
      teeth.widthPx = 1.0f;
      teeth.colour = rgb(200, 70, 70, 0.75f);
      scene.combTeeth.push_back(std::move(teeth));
    }

    if (polygon) {
      // Handle lines from each knot to its handles (the control polygon of a cubic spline).
      render::Polyline lines;
      lines.widthPx = 1.0f;
      lines.colour = rgb(120, 128, 140);
      const int n = static_cast<int>(curve.knots.size());
      for (int i = 0; i < n; ++i) {
        const core::Knot& k = curve.knots[i];
        const bool hasIn = curve.closed || i > 0, hasOut = curve.closed || i + 1 < n;
        render::Polyline handle = lines;
        if (hasIn) handle.points.push_back(k.in);
        handle.points.push_back(k.p);
        if (hasOut) handle.points.push_back(k.out);
        if (handle.points.size() > 1) scene.polylines.push_back(std::move(handle));
        render::Glyph dot;
        dot.shape = render::GlyphShape::HandleDot;
        dot.sizePx = 6.0f * o.glyphScale;
        dot.fill = rgb(255, 255, 255);
        dot.outline = rgb(90, 98, 110);
        if (hasIn) {
          dot.position = k.in;
          scene.glyphs.push_back(dot);
        }
        if (hasOut) {
          dot.position = k.out;
          scene.glyphs.push_back(dot);
        }
      }
    }
    scene.curves.push_back(std::move(stroke));
    if (knots) {
      for (const core::Knot& k : curve.knots) {
        const ModeStyle style = modeStyle(k.mode);
        render::Glyph g;
        g.position = k.p;
        g.shape = style.shape;
        g.sizePx = kKnotGlyphSizePx * o.glyphScale;
        g.fill = style.fill;
        g.outline = kKnotGlyphOutline;
        g.selected = o.selected.count(k.id) != 0;
        g.hovered = o.hovered && *o.hovered == k.id;
        scene.glyphs.push_back(g);
      }
    }
  }
  return scene;
}

core::Box<2> sceneBounds(const render::Scene& scene) {
  core::Box<2> box;
  for (const auto& c : scene.curves)
    for (size_t i = 0; i + 3 < c.bezier.size(); i += 3)  // The curve itself, not its control points.
      box.add(core::bounds(core::Bezier2{{c.bezier[i], c.bezier[i + 1], c.bezier[i + 2], c.bezier[i + 3]}}));
  for (const auto& l : scene.polylines)
    for (const auto& p : l.points) box.add(p);
  for (const auto& sets : {&scene.combTeeth, &scene.ticks})
    for (const auto& s : *sets) {
      for (const auto& p : s.a) box.add(p);
      for (const auto& p : s.b) box.add(p);
    }
  for (const auto& g : scene.glyphs) box.add(g.position);
  return box;
}

}  // namespace continuum::app
