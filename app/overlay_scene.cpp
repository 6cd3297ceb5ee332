#include "app/overlay_scene.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <glm/geometric.hpp>

#include "core/edit.hpp"
#include "core/parameterization.hpp"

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

/// The spline of the overlay's curve and its automatic arrow scales, kept for the last curve asked for (per
/// thread), compared with it each time bit for bit (every knot's position, handles and t, closed, tClose):
/// O(n) comparisons instead of building the spline and evaluating the derivatives at every knot each frame
/// the cursor plays.
class CurveSummary {
 public:
  struct Value {
    core::BezierSpline2 spline;
    double velocityScale = 0.0, accelerationScale = 0.0;
  };

  const Value& of(const core::Curve& curve) {
    if (!matches(curve)) {
      knots_ = curve.knots;
      closed_ = curve.closed;
      tClose_ = curve.tClose;
      valid_ = true;
      value_.spline = core::toSpline(curve);
      value_.velocityScale = autoScale(value_.spline, 1);
      value_.accelerationScale = autoScale(value_.spline, 2);
    }
    return value_;
  }

 private:
  static bool same(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
  static bool same(Vec2 a, Vec2 b) { return same(a.x, b.x) && same(a.y, b.y); }

  bool matches(const core::Curve& curve) const {
    if (!valid_ || curve.closed != closed_ || !same(curve.tClose, tClose_) || curve.knots.size() != knots_.size())
      return false;
    for (std::size_t i = 0; i < knots_.size(); ++i) {
      const core::Knot &a = curve.knots[i], &b = knots_[i];
      if (!same(a.p, b.p) || !same(a.in, b.in) || !same(a.out, b.out) || !same(a.t, b.t)) return false;
    }
    return true;
  }

  bool valid_ = false;
  bool closed_ = false;
  double tClose_ = 0.0;
  std::vector<core::Knot> knots_;
  Value value_;
};

const CurveSummary::Value& summaryOf(const core::Curve& curve) {
  thread_local CurveSummary summary;
  return summary.of(curve);
}

/// Draws into one scene: knows the view (if any) and the UI scale.
class OverlayPainter {
 public:
  OverlayPainter(const SceneOptions& options, const std::optional<SceneView>& view, render::Scene& scene)
      : options_(options), ui_(options.uiScale), width_(options.widthScale()), view_(view), scene_(scene) {}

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
  const SceneOptions& options() const { return options_; }
  const std::optional<SceneView>& view() const { return view_; }
  float ui() const { return ui_; }
  float width() const { return width_; }

 private:
  const SceneOptions& options_;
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

bool sameBits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

/// alternativeCurves' cache. While the parameter cursor plays the curve holds still, and the four or five
/// re-interpolations (O(n) solves each) are done once instead of every frame.
class AlternativeCurves {
 public:
  const std::vector<AlternativeCurve>& of(const core::Curve& curve) {
    if (!matches(curve)) recompute(curve);
    return alternatives_;
  }

 private:
  bool matches(const core::Curve& curve) const {
    if (!valid_ || curve.closed != closed_ || !(curve.interpolation == settings_) ||
        curve.knots.size() != positions_.size())
      return false;
    for (std::size_t i = 0; i < curve.knots.size(); ++i) {
      const core::Knot& k = curve.knots[i];
      if (!sameBits(k.p.x, positions_[i].x) || !sameBits(k.p.y, positions_[i].y) || !sameBits(k.t, ts_[i]))
        return false;
    }
    return true;
  }

  void recompute(const core::Curve& curve) {
    valid_ = true;
    closed_ = curve.closed;
    settings_ = curve.interpolation;
    positions_.resize(curve.knots.size());
    ts_.resize(curve.knots.size());
    for (std::size_t i = 0; i < curve.knots.size(); ++i) positions_[i] = curve.knots[i].p, ts_[i] = curve.knots[i].t;
    alternatives_.clear();
    for (OtherParameterization& other : otherParameterizations(curve)) {
      const core::BezierSpline2 s = core::toSpline(other.curve);
      if (s.segmentCount() == 0) continue;
      AlternativeCurve& a = alternatives_.emplace_back();
      a.other = std::move(other);
      a.bezier.reserve(3 * s.segments.size() + 1);
      for (const core::Bezier2& b : s.segments) {
        if (a.bezier.empty()) a.bezier.push_back(b.p[0]);
        a.bezier.insert(a.bezier.end(), b.p.begin() + 1, b.p.end());
      }
    }
  }

  bool valid_ = false;
  bool closed_ = false;
  core::InterpolationSettings settings_;
  std::vector<Vec2> positions_;
  std::vector<double> ts_;
  std::vector<AlternativeCurve> alternatives_;
};

/// A comb colour: the parameterization's, halfway to white.
render::Rgba lighter(render::Rgba c) {
  return {0.5f * (c.r + 1.0f), 0.5f * (c.g + 1.0f), 0.5f * (c.b + 1.0f), 0.9f};
}

/// The strokes of an interpolate curve under every parameterization but its own that is `shown`, before the
/// curves; with `combs` their combs too, through SceneBuilder's comb code at one scale for all: the curve's
/// own comb's (its locked scale, else the automatic one of the curve itself), so that their teeth compare.
void paintParameterizations(OverlayPainter& painter, const core::Curve& curve, const std::array<bool, 5>& shown,
                            bool combs) {
  std::vector<render::CurveStroke> strokes;
  std::optional<SceneOptions> combOptions;
  for (const AlternativeCurve& alternative : alternativeCurves(curve)) {
    const auto p = static_cast<std::size_t>(alternative.other.parameterization);
    const core::Curve& other = alternative.other.curve;
    if (!shown[p]) continue;
    render::CurveStroke& stroke = strokes.emplace_back();
    stroke.widthPx = kParameterizationWidthPx * painter.width();
    stroke.colour = overlay_colours::kParameterization[p];
    stroke.closed = other.closed;
    stroke.bezier = alternative.bezier;
    if (!combs) continue;
    if (!combOptions) {
      combOptions = painter.options();
      combOptions->comb = true;
      const CurveComb own = curveComb(curve, *combOptions);
      if (!own.on) combs = false;
      combOptions->combScale = own.scale;
      if (!combs) continue;
    }
    const CurveComb comb = curveComb(other, *combOptions);
    if (!comb.on) continue;
    PartEmitter emitter(*combOptions, painter.view());
    CurvePart part;
    emitter.comb(other, comb, 0, comb.segments.size(), part);
    const render::Rgba colour = lighter(overlay_colours::kParameterization[p]);
    part.teeth.colour = part.ticks.colour = colour;
    for (render::Polyline& line : part.polylines) line.colour = colour;
    PartEmitter::append(std::move(part), painter.scene());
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
    const CurveSummary::Value& summary = summaryOf(doc.curves[*r.curve]);
    if (summary.spline.segmentCount() > 0) {
      r.cursor = core::cursorKinematics(summary.spline, o.t);
      r.velocityScale = o.velocityScale ? *o.velocityScale : summary.velocityScale;
      r.accelerationScale = o.accelerationScale ? *o.accelerationScale : summary.accelerationScale;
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
    paintParameterizations(painter, doc.curves[*ci], o.parameterizationShown, o.parameterizationCombs);
  const OverlayReadout r = overlayReadout(doc);
  if (r.construction) paintConstruction(painter, *r.construction);
  if (r.cursor && o.decasteljau) paintDeCasteljau(painter, summaryOf(doc.curves[*r.curve]).spline, *r.cursor);
  if (r.cursor && o.particle) paintParticle(painter, *r.cursor, r.velocityScale, r.accelerationScale);
}

std::vector<OtherParameterization> otherParameterizations(const core::Curve& curve) {
  std::vector<OtherParameterization> out;
  for (int p = 0; p < 5; ++p) {
    const auto parameterization = static_cast<core::Parameterization>(p);
    if (parameterization == curve.interpolation.parameterization) continue;
    core::Curve other = curve;
    other.interpolation.parameterization = parameterization;
    if (!core::deriveInterpolation(other)) continue;  // e.g. coincident knots under this metric
    out.push_back({parameterization, std::move(other)});
  }
  return out;
}

const std::vector<AlternativeCurve>& alternativeCurves(const core::Curve& curve) {
  thread_local AlternativeCurves cache;
  return cache.of(curve);
}

std::vector<ParameterizationRow> parameterizationRows(const core::Curve& curve) {
  std::vector<Vec2> points;
  points.reserve(curve.knots.size());
  for (const core::Knot& k : curve.knots) points.push_back(k.p);
  std::vector<ParameterizationRow> rows;
  rows.reserve(5);
  for (int p = 0; p < 5; ++p) {
    ParameterizationRow& row = rows.emplace_back();
    row.parameterization = static_cast<core::Parameterization>(p);
    row.own = row.parameterization == curve.interpolation.parameterization;
    row.colour = row.own ? render::parseHexColour(curve.style.color.c_str()) : overlay_colours::kParameterization[p];
    if (points.size() < 2) {
      row.error = "fewer than two knots";
      continue;
    }
    core::Result<std::vector<double>> knots =
        core::parameterize<2>(std::span<const Vec2>(points), row.parameterization, curve.closed);
    if (knots) {
      row.knots = std::move(*knots);
    } else {
      row.error = knots.error().message;
    }
  }
  return rows;
}

std::string knotSequenceText(const std::vector<double>& knots, std::size_t maxShown) {
  maxShown = std::max<std::size_t>(maxShown, 2);
  const bool elided = knots.size() > maxShown;
  const std::size_t head = elided ? (maxShown + 1) / 2 : knots.size();
  const std::size_t tail = elided ? maxShown / 2 : 0;
  std::string out;
  const auto append = [&out](double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.4g", v);
    if (!out.empty()) out += ", ";
    out += buffer;
  };
  for (std::size_t i = 0; i < head; ++i) append(knots[i]);
  if (elided) out += ", \u2026";
  for (std::size_t i = knots.size() - tail; i < knots.size(); ++i) append(knots[i]);
  return out;
}

std::string knotSequenceFullText(const std::vector<double>& knots) {
  std::string out;
  for (double v : knots) {
    char buffer[32];
    const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
    if (!out.empty()) out += ", ";
    out.append(buffer, r.ptr);
  }
  return out;
}

}  // namespace continuum::app
