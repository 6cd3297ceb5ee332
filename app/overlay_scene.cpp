#include "app/overlay_scene.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "core/edit.hpp"

namespace continuum::app {

using core::Vec2;

namespace {

double largestAtKnots(const core::BezierSpline2& s, int order) {
  double largest = 0.0;
  for (int i = 0; i < s.segmentCount(); ++i)
    for (double u : {0.0, 1.0})
      largest = std::max(largest, glm::length(core::derivative(s, core::SplineParam{i, u}, order)));
  return largest;
}

double autoScale(const core::BezierSpline2& s, int order) {
  if (s.segmentCount() == 0) return 0.0;
  const double largest = largestAtKnots(s, order);
  return largest > 0.0 ? kAutoArrowFraction * core::controlBounds(s).extent() / largest : 0.0;
}

std::optional<std::size_t> curveIndex(const core::Document& doc, std::optional<std::int64_t> id) {
  if (!id) return std::nullopt;
  for (std::size_t i = 0; i < doc.curves.size(); ++i)
    if (doc.curves[i].id == *id) return i;
  return std::nullopt;
}

/// Draws into one scene: knows the view (if any) and the UI scale.
class OverlayPainter {
 public:
  OverlayPainter(const SceneOptions& options, const std::optional<SceneView>& view, render::Scene& scene)
      : ui_(options.uiScale), width_(options.widthScale()), view_(view), scene_(scene) {}

  /// World units per screen pixel; none without a view.
  std::optional<double> worldPerPx() const {
    if (!view_) return std::nullopt;
    return 1.0 / view_->view.scale();
  }

  render::SegmentSet& segments(render::Rgba colour, float widthPx) {
    render::SegmentSet& s = scene_.ticks.emplace_back();
    s.colour = colour;
    s.widthPx = widthPx * width_;
    return s;
  }

  /// A shaft from `from` to `to` with a head of two strokes at `to`.
  void arrow(Vec2 from, Vec2 to, render::Rgba colour) {
    const Vec2 d = to - from;
    const double length = glm::length(d);
    if (!(length > 0.0) || !std::isfinite(length)) return;
    render::SegmentSet& s = segments(colour, kArrowWidthPx);
    s.a.push_back(from);
    s.b.push_back(to);
    const std::optional<double> perPx = worldPerPx();
    const double head = perPx ? std::min(kArrowHeadPx * ui_ * *perPx, 0.4 * length) : 0.2 * length;
    const Vec2 back = -d / length * head;
    const double c = std::cos(kArrowHeadHalfAngle), sn = std::sin(kArrowHeadHalfAngle);
    for (double side : {-1.0, 1.0}) {
      const Vec2 arm(c * back.x - side * sn * back.y, side * sn * back.x + c * back.y);
      s.a.push_back(to);
      s.b.push_back(to + arm);
    }
  }

  void line(std::vector<Vec2> points, render::Rgba colour, float widthPx, bool closed = false) {
    render::Polyline& p = scene_.polylines.emplace_back();
    p.points = std::move(points);
    p.colour = colour;
    p.widthPx = widthPx * width_;
    p.closed = closed;
  }

  void glyph(Vec2 at, render::GlyphShape shape, float sizePx, render::Rgba fill) {
    render::Glyph& g = scene_.glyphs.emplace_back();
    g.position = at;
    g.shape = shape;
    g.sizePx = sizePx * ui_;
    g.fill = fill;
    g.outline = kKnotGlyphOutline;
  }

  /// The circle as a closed polyline whose sides are within 0.1 px of it (128 sides without a view); none
  /// beyond 10⁶ px of radius, where it is a straight line on any canvas.
  void circle(Vec2 centre, double radius, render::Rgba colour) {
    int sides = 128;
    if (const std::optional<double> perPx = worldPerPx()) {
      const double px = radius / *perPx;
      if (px > 1e6) return;
      // The sagitta r (1 - cos(π/N)) ≈ r π² / (2 N²) within 0.1 px.
      sides = std::clamp(static_cast<int>(std::ceil(std::numbers::pi * std::sqrt(px / 0.2))), 32, 8192);
    }
    std::vector<Vec2> points(static_cast<std::size_t>(sides));
    for (int i = 0; i < sides; ++i) {
      const double a = 2.0 * std::numbers::pi * i / sides;
      points[static_cast<std::size_t>(i)] = centre + radius * Vec2(std::cos(a), std::sin(a));
    }
    line(std::move(points), colour, kCircleWidthPx, true);
  }

  render::Scene& scene() { return scene_; }
  float ui() const { return ui_; }
  float width() const { return width_; }

 private:
  float ui_, width_;
  const std::optional<SceneView>& view_;
  render::Scene& scene_;
};

void paintParticle(OverlayPainter& painter, const core::CursorKinematics& c, double sv, double sa) {
  namespace colours = overlay_colours;
  // At a joint the t⁺ set first, so that t⁻ stays visible where the two overlap (a G¹ joint's velocities).
  const int sides = c.atJoint ? 2 : 1;
  for (int side = sides - 1; side >= 0; --side) {
    const core::Kinematics& k = side == 0 ? c.before : c.after;
    if (k.centre && k.radius) {
      painter.circle(*k.centre, *k.radius, colours::kCircle[side]);
      painter.glyph(*k.centre, render::GlyphShape::HandleDot, 6.0f, colours::kCircle[side]);
    }
  }
  for (int side = sides - 1; side >= 0; --side) {
    const core::Kinematics& k = side == 0 ? c.before : c.after;
    painter.arrow(k.position, k.position + sa * k.acceleration, colours::kAcceleration[side]);
  }
  for (int side = sides - 1; side >= 0; --side) {
    const core::Kinematics& k = side == 0 ? c.before : c.after;
    painter.arrow(k.position, k.position + sv * k.velocity, colours::kVelocity[side]);
  }
  painter.glyph(c.after.position, render::GlyphShape::Circle, kParticleSizePx, colours::kParticle);
}

void paintDeCasteljau(OverlayPainter& painter, const core::BezierSpline2& s, const core::CursorKinematics& c) {
  namespace colours = overlay_colours;
  const core::Kinematics& k = c.after;
  const core::DeCasteljau d = core::deCasteljau(s.segments[static_cast<std::size_t>(k.segment)], k.u);
  for (std::size_t level = 0; level + 1 < d.levels.size(); ++level) {
    const render::Rgba colour = colours::kDeCasteljau[level % 3];
    painter.line(d.levels[level], colour, level == 0 ? 1.0f : kConstructionWidthPx);
    if (level > 0)
      for (const Vec2& p : d.levels[level]) painter.glyph(p, render::GlyphShape::HandleDot, 6.0f, colour);
  }
  painter.glyph(d.point(), render::GlyphShape::Diamond, 9.0f, colours::kDeCasteljauPoint);
}

void paintConstruction(OverlayPainter& painter, const core::JointConstruction& j) {
  namespace colours = overlay_colours;
  // G²: the two triangles.
  painter.line({j.before1, j.before2, j.k}, colours::kTriangles, kConstructionWidthPx, true);
  painter.line({j.k, j.after1, j.after2}, colours::kTriangles, kConstructionWidthPx, true);
  // C¹: the handles, thick.
  render::SegmentSet& handles = painter.segments(colours::kC1Handles, 3.0f);
  handles.a = {j.before2, j.k};
  handles.b = {j.k, j.after1};
  // C²: the A-frame legs b⁻₁ → b⁻₂ → d⁻ and b⁺₂ → b⁺₁ → d⁺, and its two apexes.
  render::SegmentSet& frame = painter.segments(colours::kAFrame, kConstructionWidthPx);
  frame.a = {j.before1, j.before2, j.after2, j.after1};
  frame.b = {j.before2, j.dBefore, j.after1, j.dAfter};
  // The ring first: when the joint is C² the disc sits in its middle.
  painter.glyph(j.dAfter, render::GlyphShape::Ring, 14.0f, colours::kDAfter);
  painter.glyph(j.dBefore, render::GlyphShape::Circle, 8.0f, colours::kDBefore);
}

/// The strokes of an interpolate curve under every parameterization but its own, before the curves.
void paintParameterizations(OverlayPainter& painter, const core::Curve& curve) {
  std::vector<render::CurveStroke> strokes;
  for (int p = 0; p < 5; ++p) {
    const auto parameterization = static_cast<core::Parameterization>(p);
    if (parameterization == curve.interpolation.parameterization) continue;
    core::Curve other = curve;
    other.interpolation.parameterization = parameterization;
    if (!core::deriveInterpolation(other)) continue;  // e.g. coincident knots under this metric
    const core::BezierSpline2 s = core::toSpline(other);
    if (s.segmentCount() == 0) continue;
    render::CurveStroke& stroke = strokes.emplace_back();
    stroke.widthPx = kParameterizationWidthPx * painter.width();
    stroke.colour = overlay_colours::kParameterization[p];
    stroke.closed = other.closed;
    stroke.bezier.reserve(3 * s.segments.size() + 1);
    for (const core::Bezier2& b : s.segments) {
      if (stroke.bezier.empty()) stroke.bezier.push_back(b.p[0]);
      stroke.bezier.insert(stroke.bezier.end(), b.p.begin() + 1, b.p.end());
    }
  }
  std::vector<render::CurveStroke>& curves = painter.scene().curves;
  curves.insert(curves.begin(), std::make_move_iterator(strokes.begin()), std::make_move_iterator(strokes.end()));
}

}  // namespace

double autoVelocityScale(const core::BezierSpline2& s) {
  return autoScale(s, 1);
}
double autoAccelerationScale(const core::BezierSpline2& s) {
  return autoScale(s, 2);
}

OverlayReadout overlayReadout(const core::Document& doc) {
  const core::OverlaySettings& o = doc.overlays;
  OverlayReadout r;
  r.curve = curveIndex(doc, o.curve);
  if (r.curve) {
    const core::BezierSpline2 s = core::toSpline(doc.curves[*r.curve]);
    if (s.segmentCount() > 0) {
      r.cursor = core::cursorKinematics(s, o.t);
      r.velocityScale = o.velocityScale ? *o.velocityScale : autoVelocityScale(s);
      r.accelerationScale = o.accelerationScale ? *o.accelerationScale : autoAccelerationScale(s);
    }
  }
  if (o.construction) {
    for (std::size_t ci = 0; ci < doc.curves.size() && !r.constructionCurve; ++ci) {
      const std::vector<core::Knot>& knots = doc.curves[ci].knots;
      for (std::size_t k = 0; k < knots.size(); ++k) {
        if (knots[k].id != *o.construction) continue;
        r.constructionCurve = ci;
        r.construction = core::jointConstruction(doc.curves[ci], k);
        break;
      }
    }
  }
  return r;
}

void appendOverlays(const core::Document& doc, const SceneOptions& options, const std::optional<SceneView>& view,
                    render::Scene& scene) {
  const core::OverlaySettings& o = doc.overlays;
  if (o == core::OverlaySettings{}) return;
  OverlayPainter painter(options, view, scene);
  const std::optional<std::size_t> ci = curveIndex(doc, o.curve);
  if (ci && o.parameterizations && doc.curves[*ci].kind == core::CurveKind::Interpolate)
    paintParameterizations(painter, doc.curves[*ci]);
  const OverlayReadout r = overlayReadout(doc);
  if (r.construction) paintConstruction(painter, *r.construction);
  if (r.cursor && o.decasteljau) paintDeCasteljau(painter, core::toSpline(doc.curves[*r.curve]), *r.cursor);
  if (r.cursor && o.particle) paintParticle(painter, *r.cursor, r.velocityScale, r.accelerationScale);
}

}  // namespace continuum::app
