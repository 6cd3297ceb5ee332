#include "app/scene_builder.hpp"

#include "app/overlay_scene.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <iterator>

#include <glm/geometric.hpp>

#include "core/bezier.hpp"
#include "core/curvature.hpp"
#include "render/flatten.hpp"

namespace continuum::app {
namespace {

using core::Vec2;

render::Rgba rgb(int r, int g, int b, float a = 1.0f) {
  return {r / 255.0f, g / 255.0f, b / 255.0f, a};
}

constexpr double kCombAutoFraction = 0.15;  ///< Auto comb scale: longest tooth 15 % of the curve's extent.

// The styles of what the scene draws besides curves and knots.
constexpr float kToothWidthPx = 1.0f;
const render::Rgba kToothColour = rgb(200, 70, 70, 0.75f);
constexpr float kEnvelopeWidthPx = 1.5f;
const render::Rgba kEnvelopeColour = rgb(190, 40, 40);
constexpr float kTickWidthPx = 1.5f;
const render::Rgba kTickColour = rgb(120, 20, 20);
constexpr float kHandleLineWidthPx = 1.0f;
const render::Rgba kHandleLineColour = rgb(120, 128, 140);
constexpr float kHandleDotSizePx = 6.0f;

/// The cell in which glyphs of a size merge (SceneOptions::view), framebuffer pixels.
double glyphCellPx(double sizePx) {
  return std::max(1.0, kGlyphCellFraction * sizePx);
}

render::Polyline envelopeLine(float widthScale) {
  render::Polyline envelope;
  envelope.widthPx = kEnvelopeWidthPx * widthScale;
  envelope.colour = kEnvelopeColour;
  return envelope;
}

render::Glyph knotGlyph(const core::Knot& k, const SceneOptions& o) {
  const ModeStyle style = modeStyle(k.mode);
  render::Glyph g;
  g.position = k.p;
  g.shape = style.shape;
  g.sizePx = kKnotGlyphSizePx * o.uiScale;
  g.fill = style.fill;
  g.outline = kKnotGlyphOutline;
  g.selected = o.selected.count(k.id) != 0;
  g.hovered = o.hovered && *o.hovered == k.id;
  return g;
}

render::Glyph handleDot(Vec2 position, const SceneOptions& o) {
  render::Glyph dot;
  dot.shape = render::GlyphShape::HandleDot;
  dot.sizePx = kHandleDotSizePx * o.uiScale;
  dot.fill = rgb(255, 255, 255);
  dot.outline = rgb(90, 98, 110);
  dot.position = position;
  return dot;
}

// ---- Boxes ----

core::Box<2> grown(core::Box<2> b, double r) {
  b.lo -= Vec2(r);
  b.hi += Vec2(r);
  return b;
}

/// A few units in the last place of the box's coordinates: what rounding may put a computed point outside
/// the box of the points it was computed from.
double roundingSlack(const core::Box<2>& b) {
  const double m = std::max({std::abs(b.lo.x), std::abs(b.lo.y), std::abs(b.hi.x), std::abs(b.hi.y)});
  return 1e-12 * m;
}

bool inside(const core::Box<2>& inner, const core::Box<2>& outer) {
  return inner.lo.x >= outer.lo.x && inner.lo.y >= outer.lo.y && inner.hi.x <= outer.hi.x && inner.hi.y <= outer.hi.y;
}

bool misses(const core::Box<2>& b, const render::ScreenRect& r) {
  return b.hi.x < r.x || b.lo.x > r.x + r.width || b.hi.y < r.y || b.lo.y > r.y + r.height;
}

render::ScreenRect grow(const render::ScreenRect& r, double margin) {
  return {r.x - margin, r.y - margin, r.width + 2.0 * margin, r.height + 2.0 * margin};
}

double distance2(Vec2 a, Vec2 b) {
  const Vec2 d = a - b;
  return glm::dot(d, d);
}

}  // namespace

bool hasIn(const core::Curve& c, std::size_t i) {
  return c.closed || i > 0;
}
bool hasOut(const core::Curve& c, std::size_t i) {
  return c.closed || i + 1 < c.knots.size();
}

void segmentOf(const core::Curve& c, std::size_t j, core::Bezier2& out) {
  const core::Knot& a = c.knots[j];
  const core::Knot& b = c.knots[(j + 1) % c.knots.size()];
  out.p.resize(4);
  out.p[0] = a.p;
  out.p[1] = a.out;
  out.p[2] = b.in;
  out.p[3] = b.p;
}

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

/// The cells (squares of `cell` pixels on a grid through the pixel origin, so that every CellSet of one cell
/// size shares it) of a rectangle that hold something already: one bit each, allocated on first use.
class PartEmitter::CellSet {
 public:
  CellSet(const render::ScreenRect& area, double cell)
      : cell_(cell),
        x0_(std::floor(area.x / cell)),
        y0_(std::floor(area.y / cell)),
        width_(static_cast<std::size_t>(std::max(0.0, std::ceil((area.x + area.width) / cell) - x0_)) + 1),
        height_(static_cast<std::size_t>(std::max(0.0, std::ceil((area.y + area.height) / cell) - y0_)) + 1) {}

  /// Marks the cell of `p` (pixels); false when it was marked already. Points outside the area are never
  /// marked.
  bool insert(Vec2 p) {
    const double cx = std::floor(p.x / cell_) - x0_, cy = std::floor(p.y / cell_) - y0_;
    if (!(cx >= 0.0 && cy >= 0.0 && cx < static_cast<double>(width_) && cy < static_cast<double>(height_))) return true;
    if (bits_.empty()) bits_.assign((width_ * height_ + 63) / 64, 0);
    const std::size_t i = static_cast<std::size_t>(cy) * width_ + static_cast<std::size_t>(cx);
    const std::uint64_t bit = std::uint64_t{1} << (i % 64);
    if (bits_[i / 64] & bit) return false;
    bits_[i / 64] |= bit;
    return true;
  }

 private:
  double cell_;
  double x0_, y0_;
  std::size_t width_, height_;
  std::vector<std::uint64_t> bits_;
};

namespace {

SegmentCurvature curvatureOf(const core::Bezier2& seg, int density) {
  const core::ToothCurvatures c = core::combToothCurvatures(seg, density);
  return {c.min,
          c.max,
          static_cast<float>(c.first),
          static_cast<float>(c.last),
          static_cast<std::uint16_t>(c.argMin),
          static_cast<std::uint16_t>(c.argMax)};
}

}  // namespace

std::size_t segmentCount(const core::Curve& c) {
  const std::size_t n = c.knots.size();
  return n == 0 ? 0 : c.closed ? n : n - 1;
}

SegmentCurvature segmentCurvature(const core::Curve& curve, std::size_t j, int density) {
  core::Bezier2 seg;
  segmentOf(curve, j, seg);
  return curvatureOf(seg, density);
}

CurveComb curveComb(const core::Curve& curve, const SceneOptions& options) {
  CurveComb comb;
  const std::size_t n = app::segmentCount(curve);
  if (n == 0 || !(options.comb || (options.editorStyle && curve.comb.on))) return comb;
  comb.on = true;
  comb.density = curve.comb.density;
  comb.segments.reserve(n);
  core::Bezier2 seg;
  core::Box<2> control;  // Of the spline, as autoCombScale measures its extent.
  double maxKappa = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    segmentOf(curve, j, seg);
    for (const Vec2& q : seg.p) control.add(q);
    comb.segments.push_back(curvatureOf(seg, comb.density));
    maxKappa = std::max({maxKappa, comb.segments.back().max, -comb.segments.back().min});
  }
  comb.scale = options.combScale  ? *options.combScale
               : curve.comb.scale ? *curve.comb.scale
                                  : core::autoCombScaleOf(control.extent(), maxKappa, kCombAutoFraction);
  return comb;
}

SceneBuilder::SceneBuilder(const core::Document& doc, const SceneOptions& options) : doc_(doc), options_(options) {
  combs_.reserve(doc.curves.size());
  for (const core::Curve& curve : doc.curves) combs_.push_back(curveComb(curve, options));
}

core::Box<2> SceneBuilder::bounds() const {
  const SceneOptions& o = options_;
  const bool polygon = o.polygon || o.editorStyle;
  core::Box<2> box;
  // Points drawn where they are: knots (on the curve) and, with the control polygon, handles.
  for (const core::Curve& curve : doc_.curves) {
    if (app::segmentCount(curve) == 0) continue;
    for (std::size_t i = 0; i < curve.knots.size(); ++i) {
      const core::Knot& k = curve.knots[i];
      box.add(k.p);
      if (polygon && hasIn(curve, i)) box.add(k.in);
      if (polygon && hasOut(curve, i)) box.add(k.out);
    }
  }
  // The curves' tight bounds, of the segments that may reach beyond (the curve lies within its control
  // points).
  core::Bezier2 seg;
  for (const core::Curve& curve : doc_.curves) {
    for (std::size_t j = 0; j < app::segmentCount(curve); ++j) {
      segmentOf(curve, j, seg);
      const core::Box<2> control = core::controlBounds(seg);
      if (!inside(grown(control, roundingSlack(control)), box)) box.add(core::bounds(seg));
    }
  }
  // Comb bases (on the curve) and tips: a segment's teeth lie within its control points grown by its longest
  // tooth.
  std::vector<core::CombTooth<2>> teeth;
  for (std::size_t i = 0; i < doc_.curves.size(); ++i) {
    const CurveComb& comb = combs_[i];
    if (!comb.on) continue;
    const core::Curve& curve = doc_.curves[i];
    for (std::size_t j = 0; j < comb.segments.size(); ++j) {
      segmentOf(curve, j, seg);
      const core::Box<2> control = core::controlBounds(seg);
      const double longest = comb.longestTooth(j);
      if (inside(grown(control, longest * (1.0 + 1e-9) + roundingSlack(control)), box)) continue;
      teeth.clear();
      core::appendCombTeeth(seg, comb.scale, comb.density, teeth);
      for (const auto& t : teeth) {
        box.add(t.base);
        box.add(t.tip);
      }
    }
  }
  return box;
}

namespace {

/// Emits the comb of a run of one curve's segments through a view: teeth, ticks and tip envelopes of the
/// segments that reach the canvas, merged where they are finer than a pixel (SceneOptions::view).
class CombEmitter {
 public:
  CombEmitter(const core::Curve& curve, const CurveComb& comb, const render::PixelMap& map,
              const render::ScreenRect& clip, double pixelRatio, float widthScale, CurvePart& out)
      : curve_(curve),
        comb_(comb),
        map_(map),
        out_(out),
        teeth_(out.teeth),
        ticks_(out.ticks),
        toothThinner_(map, kToothWidthPx * widthScale * pixelRatio, clip),
        tickThinner_(map, kTickWidthPx * widthScale * pixelRatio, clip),
        tickClip_(grow(clip, render::strokeReach(kTickWidthPx * widthScale * pixelRatio))),
        reachClip_(grow(clip, render::strokeReach(std::max({kToothWidthPx, kEnvelopeWidthPx, kTickWidthPx}) *
                                                  widthScale * pixelRatio))),
        envelope_(envelopeLine(widthScale)) {}

  /// Segments [first, last).
  void emit(std::size_t first, std::size_t last) {
    // The thinner goes on from the last tooth before the run, as in a build from segment 0 where that tooth
    // was drawn (at a C² joint the next tooth is the same one again and is skipped).
    if (first > 0 && first < last) {
      const core::CombTooth<2> before = tooth(first - 1, comb_.density);
      (void)toothThinner_.take(before.base, before.tip);
    }
    // The last tooth's tip of segment s - 1 when it was computed.
    bool haveLastTip = false;
    Vec2 lastTip{0.0};
    for (std::size_t s = first; s < last; ++s) {
      segmentOf(curve_, s, seg_);
      Vec2 px[4];
      for (int k = 0; k < 4; ++k) px[k] = map_.toPixels(seg_.p[k]);
      const core::Box<2> cheap = cheapBox(s, px);
      const bool joint = s > 0 || curve_.closed;
      if (misses(cheap, reachClip_)) {  // Nothing of this segment's comb reaches the canvas.
        flush();
        breakEnvelope();
        if (joint) culledTick(s, cheap);
        haveLastTip = false;
        continue;
      }
      if (open_ && std::all_of(px, px + 4, [&](Vec2 q) { return distance2(q, origin_) <= kMergePx * kMergePx; })) {
        addWholeSegment(s, joint);
        haveLastTip = false;
        continue;
      }
      buffer_.clear();
      core::appendCombTeeth(seg_, comb_.scale, comb_.density, buffer_);
      for (int j = 0; j <= comb_.density; ++j) {
        const core::CombTooth<2>& t = buffer_[j];
        const Vec2 base = map_.toPixels(t.base);
        if (!open_ || distance2(base, origin_) > kMergePx * kMergePx) {
          flush();
          open_ = true;
          origin_ = base;
        }
        if (j == 0 && joint) {
          const Vec2 before = haveLastTip ? lastTip : tooth(previous(s), comb_.density).tip;
          addTick({s, before, t.tip, false});
        }
        addTooth({s, j, t.base, t.tip, t.kappa, false});
      }
      lastTip = buffer_.back().tip;
      haveLastTip = true;
    }
    flush();
    if (!envelope_.points.empty()) out_.tail = {true, envelopeExact_, envelope_.points.back()};
    breakEnvelope();
  }

 private:
  /// A tooth in a place: one computed, or the extreme one of a whole segment (`whole`; its ends are
  /// computed when it is kept).
  struct Tooth {
    std::size_t segment = 0;
    int j = 0;
    Vec2 base{0.0}, tip{0.0};
    double kappa = 0.0;
    bool whole = false;
  };
  /// The tick at the joint where `segment` starts, from the tip before it to the tip after it; for a whole
  /// segment its length is estimated from the curvatures (and its ends computed when it is kept).
  struct Tick {
    std::size_t segment = 0;
    Vec2 a{0.0}, b{0.0};
    bool whole = false;
    double length = 0.0;
  };

  std::size_t previous(std::size_t s) const { return s == 0 ? comb_.segments.size() - 1 : s - 1; }

  core::CombTooth<2> tooth(std::size_t s, int j) {
    segmentOf(curve_, s, other_);
    return core::combTooth(other_, comb_.scale, comb_.density, j);
  }

  /// Where a segment's teeth can be, pixels: its control points grown by its longest tooth.
  core::Box<2> cheapBox(std::size_t s, const Vec2 (&px)[4]) const {
    core::Box<2> box;
    for (const Vec2& q : px) box.add(q);
    const auto& c = comb_.segments[s];
    const double longest = comb_.scale * std::max(c.max, -c.min) * map_.pixelsPerUnit();
    return grown(box, longest * (1.0 + 1e-9) + roundingSlack(box) + 1e-9);
  }
  core::Box<2> cheapBox(std::size_t s) {
    segmentOf(curve_, s, other_);
    Vec2 px[4];
    for (int k = 0; k < 4; ++k) px[k] = map_.toPixels(other_.p[k]);
    return cheapBox(s, px);
  }

  /// The tick at the start of a segment whose comb is off the canvas: drawn if the segment from the tip before
  /// to the tip after can cross the canvas.
  void culledTick(std::size_t s, const core::Box<2>& cheap) {
    core::Box<2> both = cheapBox(previous(s));
    both.add(cheap);
    if (misses(both, tickClip_)) return;
    const Vec2 a = tooth(previous(s), comb_.density).tip, b = tooth(s, 0).tip;
    if (tickThinner_.take(a, b)) pushTick(a, b);
  }

  void addTooth(const Tooth& t) {
    if (!lossy_ && run_.size() < static_cast<std::size_t>(kTeethPerPixel)) {
      run_.push_back(t);
    } else {
      lossy_ = true;
    }
    consider(t);
  }
  void consider(const Tooth& t) {
    if (!first_) first_ = t;
    if (t.kappa > 0.0 && (!plus_ || t.kappa > plus_->kappa)) plus_ = t;
    if (t.kappa < 0.0 && (!minus_ || t.kappa < minus_->kappa)) minus_ = t;
  }
  void addTick(const Tick& k) {
    if (!ticksLossy_ && runTicks_.size() < static_cast<std::size_t>(kTeethPerPixel)) {
      runTicks_.push_back(k);
    } else {
      ticksLossy_ = true;
    }
    Tick scored = k;
    if (!k.whole) scored.length = glm::length(k.b - k.a);
    if (!longestTick_ || scored.length > longestTick_->length) longestTick_ = scored;
  }
  /// A segment that lies within the current place as a whole: its extreme teeth and its tick join the
  /// merged ones without being computed.
  void addWholeSegment(std::size_t s, bool joint) {
    lossy_ = true;
    const auto& c = comb_.segments[s];
    if (!first_) first_ = Tooth{s, 0, Vec2{0.0}, Vec2{0.0}, c.first, true};
    if (c.max > 0.0 && (!plus_ || c.max > plus_->kappa)) plus_ = Tooth{s, c.argMax, Vec2{0.0}, Vec2{0.0}, c.max, true};
    if (c.min < 0.0 && (!minus_ || c.min < minus_->kappa))
      minus_ = Tooth{s, c.argMin, Vec2{0.0}, Vec2{0.0}, c.min, true};
    if (joint) {
      ticksLossy_ = true;
      const double jump = comb_.scale * std::abs(static_cast<double>(c.first) - comb_.segments[previous(s)].last);
      if (!longestTick_ || jump > longestTick_->length) longestTick_ = Tick{s, Vec2{0.0}, Vec2{0.0}, true, jump};
    }
  }

  /// Ends the current place: its teeth and ticks go through the thinners (all of them, or the merged ones).
  void flush() {
    if (!open_) return;
    if (!lossy_) {
      for (const Tooth& t : run_) keepTooth(t, true);
    } else {
      Tooth kept[2];
      int count = 0;
      if (minus_) kept[count++] = *minus_;
      if (plus_) kept[count++] = *plus_;
      if (count == 0) kept[count++] = *first_;
      for (int i = 0; i < count; ++i) {
        if (kept[i].whole) {
          const core::CombTooth<2> t = tooth(kept[i].segment, kept[i].j);
          kept[i].base = t.base;
          kept[i].tip = t.tip;
        }
      }
      if (count == 2 && std::pair(kept[1].segment, kept[1].j) < std::pair(kept[0].segment, kept[0].j))
        std::swap(kept[0], kept[1]);
      for (int i = 0; i < count; ++i) keepTooth(kept[i], false);
    }
    if (!ticksLossy_) {
      for (const Tick& k : runTicks_)
        if (tickThinner_.take(k.a, k.b)) pushTick(k.a, k.b);
    } else if (longestTick_) {
      Tick k = *longestTick_;
      if (k.whole) {
        k.a = tooth(previous(k.segment), comb_.density).tip;
        k.b = tooth(k.segment, 0).tip;
      }
      if (tickThinner_.take(k.a, k.b)) pushTick(k.a, k.b);
    }
    open_ = lossy_ = ticksLossy_ = false;
    run_.clear();
    runTicks_.clear();
    first_.reset();
    plus_.reset();
    minus_.reset();
    longestTick_.reset();
  }

  void keepTooth(const Tooth& t, bool exact) {
    if (toothThinner_.take(t.base, t.tip)) {
      teeth_.a.push_back(t.base);
      teeth_.b.push_back(t.tip);
    }
    addToEnvelope(t.segment, t.tip, exact);
  }
  void pushTick(Vec2 a, Vec2 b) {
    ticks_.a.push_back(a);
    ticks_.b.push_back(b);
  }

  /// The tip envelope: one polyline per segment where every tooth is kept (so a G1 joint shows as a jump),
  /// through the kept tips across joints where teeth are merged.
  void addToEnvelope(std::size_t segment, Vec2 tip, bool exact) {
    if (!envelope_.points.empty() && segment != envelopeSegment_ && exact && envelopeExact_) breakEnvelope();
    if (headOpen_) out_.head = {true, exact, tip};
    headOpen_ = false;
    envelope_.points.push_back(tip);
    envelopeSegment_ = segment;
    envelopeExact_ = exact;
  }
  void breakEnvelope() {
    if (envelope_.points.size() >= 2) out_.polylines.push_back(envelope_);
    envelope_.points.clear();
    headOpen_ = false;
  }

  const core::Curve& curve_;
  const CurveComb& comb_;
  const render::PixelMap& map_;
  CurvePart& out_;
  render::SegmentSet &teeth_, &ticks_;
  render::SegmentThinner toothThinner_, tickThinner_;
  render::ScreenRect tickClip_, reachClip_;
  core::Bezier2 seg_, other_;
  std::vector<core::CombTooth<2>> buffer_;
  // The current place (teeth within kMergePx of origin_).
  bool open_ = false;
  Vec2 origin_{0.0};
  bool lossy_ = false, ticksLossy_ = false;
  std::vector<Tooth> run_;
  std::vector<Tick> runTicks_;
  std::optional<Tooth> first_, plus_, minus_;
  std::optional<Tick> longestTick_;
  // The envelope being built.
  render::Polyline envelope_;
  std::size_t envelopeSegment_ = 0;
  bool envelopeExact_ = true;
  bool headOpen_ = true;  ///< Nothing broke the envelope yet, and it has no point.
};

}  // namespace

// ---- PartEmitter ----

PartEmitter::PartEmitter(const SceneOptions& options, const std::optional<SceneView>& view,
                         const std::optional<render::ScreenRect>& cellArea)
    : options_(options) {
  if (view) {
    ratio_ = view->pixelRatio > 0.0 ? view->pixelRatio : 1.0;
    map_.emplace(view->view, ratio_);
    clip_ = map_->canvas();
  }
  // Glyph centres land on pixel centres (render::buildSceneGeometry): one glyph of a kind per cell of
  // kGlyphCellFraction of its size (at least a pixel).
  const double glyphMargin = render::glyphReach(0.5 * kKnotGlyphSizePx * options.uiScale * ratio_, ratio_) +
                             render::glyphReach(0.5 * kHandleDotSizePx * options.uiScale * ratio_, ratio_);
  render::ScreenRect area = grow(clip_, glyphMargin);
  if (cellArea) {
    const double x0 = std::max(area.x, cellArea->x), y0 = std::max(area.y, cellArea->y);
    const double x1 = std::min(area.x + area.width, cellArea->x + cellArea->width);
    const double y1 = std::min(area.y + area.height, cellArea->y + cellArea->height);
    area = {x0, y0, std::max(0.0, x1 - x0), std::max(0.0, y1 - y0)};
  }
  for (auto& cells : knotCells_)
    cells = std::make_unique<CellSet>(area, glyphCellPx(kKnotGlyphSizePx * options.uiScale * ratio_));
  dotCells_ = std::make_unique<CellSet>(area, glyphCellPx(kHandleDotSizePx * options.uiScale * ratio_));
  lineCells_ = std::make_unique<CellSet>(area, 1.0);
}

PartEmitter::~PartEmitter() = default;

render::Scene PartEmitter::emptyScene() const {
  render::Scene scene;
  scene.background = rgb(255, 255, 255);
  scene.grid.on = options_.grid || (options_.editorStyle && options_.editorGrid);
  return scene;
}

namespace {

/// Appends `from` to `to`, taking its storage when `to` is empty.
template <class T>
void appendMoved(std::vector<T>& to, std::vector<T>& from) {
  if (to.empty()) {
    to = std::move(from);
  } else {
    to.insert(to.end(), std::make_move_iterator(from.begin()), std::make_move_iterator(from.end()));
  }
}

}  // namespace

void PartEmitter::append(CurvePart&& part, render::Scene& scene) {
  appendMoved(scene.polylines, part.polylines);
  if (!part.teeth.a.empty()) scene.combTeeth.push_back(std::move(part.teeth));
  if (!part.ticks.a.empty()) scene.ticks.push_back(std::move(part.ticks));
  appendMoved(scene.glyphs, part.glyphs);
}

void PartEmitter::dropHiddenEnvelopes(CurvePart& part) const {
  if (!map_) return;
  const render::ScreenRect reach =
      grow(clip_, render::strokeReach(kEnvelopeWidthPx * options_.widthScale() * ratio_) + 1.0);
  const auto envelopes = part.polylines.begin() + static_cast<std::ptrdiff_t>(part.handleLinesFrom);
  const auto kept = std::remove_if(part.polylines.begin(), envelopes, [&](const render::Polyline& line) {
    Vec2 a = map_->toPixels(line.points.front());
    for (std::size_t i = 1; i < line.points.size(); ++i) {
      const Vec2 b = map_->toPixels(line.points[i]);
      core::Box<2> piece;
      piece.add(a), piece.add(b);
      if (!misses(piece, reach)) return false;
      a = b;
    }
    return true;
  });
  part.handleLinesFrom -= static_cast<std::size_t>(envelopes - kept);
  part.polylines.erase(kept, envelopes);
}

std::optional<render::Polyline> PartEmitter::envelopeJoin(const CurvePart& before, const CurvePart& after,
                                                          float widthScale) {
  if (!before.tail.open || !after.head.open || (before.tail.exact && after.head.exact)) return std::nullopt;
  render::Polyline join = envelopeLine(widthScale);
  join.points = {before.tail.tip, after.head.tip};
  return join;
}

float PartEmitter::strokeWidthOf(const core::Curve& curve) const {
  return options_.editorStyle ? static_cast<float>(curve.style.width) * options_.uiScale : options_.strokeWidthPx;
}

double PartEmitter::marksReachPx(float strokeWidthPx) const {
  const double uiScale = options_.uiScale;
  return std::max({render::strokeReach(strokeWidthPx * ratio_) + render::kFlattenTolerancePx,
                   render::strokeReach(kHandleLineWidthPx * options_.widthScale() * ratio_),
                   render::glyphReach(0.5 * kKnotGlyphSizePx * uiScale * ratio_, ratio_),
                   render::glyphReach(0.5 * kHandleDotSizePx * uiScale * ratio_, ratio_)});
}

double PartEmitter::combReachPx() const {
  return render::strokeReach(std::max({kToothWidthPx, kEnvelopeWidthPx, kTickWidthPx}) * options_.widthScale() *
                             ratio_);
}

void PartEmitter::comb(const core::Curve& curve, const CurveComb& comb, std::size_t first, std::size_t last,
                       CurvePart& out) {
  if (!comb.on || first >= last) return;
  out.teeth.widthPx = kToothWidthPx * options_.widthScale();
  out.teeth.colour = kToothColour;
  out.ticks.widthPx = kTickWidthPx * options_.widthScale();
  out.ticks.colour = kTickColour;
  if (map_) {
    CombEmitter(curve, comb, *map_, clip_, ratio_, options_.widthScale(), out).emit(first, last);
    out.handleLinesFrom = out.polylines.size();
    return;
  }
  // Without a view, every tooth of the whole curve.
  const std::size_t n = comb.segments.size();
  assert(first == 0 && last == n);
  render::SegmentSet& teethSet = out.teeth;
  render::SegmentSet& ticks = out.ticks;
  teethSet.a.reserve(n * (comb.density + 1));
  teethSet.b.reserve(n * (comb.density + 1));
  std::vector<core::CombTooth<2>> teeth;
  core::Bezier2 seg;
  Vec2 lastTip{0.0};  // Of the segment before.
  for (std::size_t s = 0; s < n; ++s) {
    segmentOf(curve, s, seg);
    teeth.clear();
    core::appendCombTeeth(seg, comb.scale, comb.density, teeth);
    // The tip envelope, per segment (a G¹ joint shows as a jump between two envelopes).
    render::Polyline envelope = envelopeLine(options_.widthScale());
    envelope.points.reserve(teeth.size());
    for (const auto& t : teeth) {
      envelope.points.push_back(t.tip);
      teethSet.a.push_back(t.base);
      teethSet.b.push_back(t.tip);
    }
    out.polylines.push_back(std::move(envelope));
    // A tick across the curve at every joint: from the base to the tips on both sides.
    if (s > 0) {
      ticks.a.push_back(lastTip);
      ticks.b.push_back(teeth.front().tip);
    }
    lastTip = teeth.back().tip;
  }
  if (curve.closed) {  // The closing joint's tick comes first.
    ticks.a.insert(ticks.a.begin(), lastTip);
    ticks.b.insert(ticks.b.begin(), teethSet.b.front());
  }
  out.handleLinesFrom = out.polylines.size();
}

bool PartEmitter::keepKnotGlyph(const render::Glyph& g) {
  if (!map_) return true;
  const Vec2 p = map_->toPixels(g.position);
  const double r = render::glyphReach(0.5 * g.sizePx * ratio_, ratio_);
  if (p.x < clip_.x - r || p.x > clip_.x + clip_.width + r || p.y < clip_.y - r || p.y > clip_.y + clip_.height + r)
    return false;
  // Selected and hovered knots are always drawn; of the others, one per cell and mode.
  const auto shape = static_cast<std::size_t>(g.shape);
  CellSet& cells = *knotCells_[shape < std::size(knotCells_) ? shape : 0];
  if (g.selected || g.hovered) {
    cells.insert(p);
    return true;
  }
  return cells.insert(p);
}

bool PartEmitter::handleShown(const core::Knot& k, Vec2 handle) const {
  if (!map_ || options_.selected.count(k.id)) return true;
  const double r = 0.5 * kKnotGlyphSizePx * options_.uiScale * ratio_;
  return distance2(map_->toPixels(handle), map_->toPixels(k.p)) >= r * r;
}

bool PartEmitter::keepHandleDot(const render::Glyph& dot) {
  if (!map_) return true;
  const Vec2 p = map_->toPixels(dot.position);
  const double r = render::glyphReach(0.5 * dot.sizePx * ratio_, ratio_);
  if (p.x < clip_.x - r || p.x > clip_.x + clip_.width + r || p.y < clip_.y - r || p.y > clip_.y + clip_.height + r)
    return false;
  return dotCells_->insert(p);
}

bool PartEmitter::keepHandleLine(const render::Polyline& line, Vec2 knot) {
  if (!map_) return true;
  core::Box<2> box;
  for (const Vec2& q : line.points) box.add(map_->toPixels(q));
  return !misses(box, grow(clip_, render::strokeReach(kHandleLineWidthPx * options_.widthScale() * ratio_))) &&
         (box.hi.x - box.lo.x >= kMergePx || box.hi.y - box.lo.y >= kMergePx ||
          lineCells_->insert(map_->toPixels(knot)));
}

void PartEmitter::marks(const core::Curve& curve, std::size_t first, std::size_t last, CurvePart& out) {
  const SceneOptions& o = options_;
  out.handleLinesFrom = out.polylines.size();
  if (o.polygon || o.editorStyle) {
    // Handle lines from each knot to its handles (the control polygon of a cubic spline).
    for (std::size_t i = first; i < last; ++i) {
      const core::Knot& k = curve.knots[i];
      const bool in = hasIn(curve, i) && handleShown(k, k.in), out_ = hasOut(curve, i) && handleShown(k, k.out);
      render::Polyline handle;
      handle.widthPx = kHandleLineWidthPx * options_.widthScale();
      handle.colour = kHandleLineColour;
      if (in) handle.points.push_back(k.in);
      handle.points.push_back(k.p);
      if (out_) handle.points.push_back(k.out);
      if (handle.points.size() > 1 && keepHandleLine(handle, k.p)) {
        out.polylines.push_back(std::move(handle));
        out.handleLineKnots.push_back(i);
      }
      for (const bool side : {true, false}) {
        if (!(side ? in : out_)) continue;
        const render::Glyph dot = handleDot(side ? k.in : k.out, o);
        if (keepHandleDot(dot)) out.glyphs.push_back(dot);
      }
    }
  }
  out.knotGlyphsFrom = out.glyphs.size();
  if (o.knots || o.editorStyle) {
    for (std::size_t i = first; i < last; ++i) {
      const render::Glyph g = knotGlyph(curve.knots[i], o);
      if (keepKnotGlyph(g)) out.glyphs.push_back(g);
    }
  }
}

std::optional<render::CurveStroke> PartEmitter::stroke(const core::Curve& curve, std::size_t first,
                                                       std::size_t count) const {
  std::optional<render::CurveStroke> out(std::in_place);
  if (!stroke(curve, first, count, *out)) out.reset();
  return out;
}

bool PartEmitter::stroke(const core::Curve& curve, std::size_t first, std::size_t count,
                         render::CurveStroke& stroke) const {
  const std::size_t n = app::segmentCount(curve), size = curve.knots.size();
  stroke.closed = curve.closed && count == n;
  stroke.bezier.clear();
  stroke.bezier.reserve(3 * count + 1);
  for (std::size_t j = 0; j < count; ++j) {
    const std::size_t s = (first + j) % n;
    const core::Knot& a = curve.knots[s];
    const core::Knot& b = curve.knots[(s + 1) % size];
    stroke.bezier.push_back(a.p);
    stroke.bezier.push_back(a.out);
    stroke.bezier.push_back(b.in);
  }
  stroke.bezier.push_back(curve.knots[(first + count) % size].p);
  stroke.widthPx = strokeWidthOf(curve);
  stroke.colour = options_.editorStyle ? render::parseHexColour(curve.style.color.c_str()) : rgb(26, 26, 26);
  if (map_) {  // A curve entirely off the canvas is left out (render::flattenCubics would drop every piece).
    core::Box<2> box;
    for (const Vec2& q : stroke.bezier) box.add(map_->toPixels(q));
    if (misses(box, grow(clip_, render::strokeReach(stroke.widthPx * ratio_) + render::kFlattenTolerancePx)))
      return false;
  }
  return true;
}

/// Emits one curve through a view: its segments as they are, but for runs of segments smaller than a pixel
/// (kMergePx both ways), which are flattened here with half the renderer's tolerance and kept as the
/// straight pieces between the points that come out; the renderer, flattening those again, spends the other
/// half merging them (render/flatten.hpp), so the stroke stays within kFlattenTolerancePx of the curve. Where
/// such a run leaves the canvas the stroke ends, and the next part on the canvas starts another.
class CurveEmitter {
 public:
  CurveEmitter(const core::Curve& curve, const render::CurveStroke& style, const render::PixelMap& map,
               const render::ScreenRect& clip, double pixelRatio)
      : curve_(curve),
        style_(style),
        map_(map),
        options_{0.5 * render::kFlattenTolerancePx, clip,
                 render::strokeReach(style.widthPx * pixelRatio) + render::kFlattenTolerancePx} {
    current_.closed = false;  // Until the end shows that nothing was cut.
  }

  /// The strokes, in order along the curve; one (closed if the curve is) where nothing was cut.
  std::vector<render::CurveStroke> emit() {
    const std::size_t n = app::segmentCount(curve_), count = curve_.knots.size();
    for (std::size_t s = 0; s < n; ++s) {
      const core::Knot& a = curve_.knots[s];
      const core::Knot& b = curve_.knots[(s + 1) % count];
      core::Box<2> box;
      for (const Vec2& q : {a.p, a.out, b.in, b.p}) box.add(map_.toPixels(q));
      if (box.hi.x - box.lo.x < kMergePx && box.hi.y - box.lo.y < kMergePx) {
        if (chunk_.empty()) chunk_.push_back(a.p);
        chunk_.insert(chunk_.end(), {a.out, b.in, b.p});
        if (chunk_.size() >= 3 * kChunkSegments + 1) flushChunk();
        continue;
      }
      flushChunk();
      if (current_.bezier.empty()) current_.bezier.push_back(a.p);
      current_.bezier.insert(current_.bezier.end(), {a.out, b.in, b.p});
    }
    flushChunk();
    current_.closed = curve_.closed && !cut_;
    endStroke();
    return std::move(strokes_);
  }

 private:
  static constexpr std::size_t kChunkSegments = 4096;  // Tiny segments flattened at a time.

  void flushChunk() {
    if (chunk_.empty()) return;
    flat_.clear();
    render::flattenCubics(chunk_, false, map_, options_, flat_);
    const Vec2 startPx = map_.toPixels(chunk_.front()), endPx = map_.toPixels(chunk_.back());
    bool endKept = false;
    for (std::size_t r = 0; r < flat_.runs.size(); ++r) {
      const render::FlatPath::Run& run = flat_.runs[r];
      const Vec2* points = flat_.points.data() + run.first;
      const bool last = r + 1 == flat_.runs.size();
      if (r == 0 && points[0] == startPx) {  // Goes on from where the curve is.
        if (current_.bezier.empty()) current_.bezier.push_back(chunk_.front());
      } else {  // Comes back onto the canvas.
        cut();
        current_.bezier.push_back(map_.toWorld(points[0]));
      }
      if (run.count == 1) lineTo(current_.bezier.back());  // A dot.
      for (std::uint32_t k = 1; k < run.count; ++k) {
        const bool end = last && k + 1 == run.count && points[k] == endPx;
        lineTo(end ? chunk_.back() : map_.toWorld(points[k]));
        endKept = end;
      }
    }
    if (!endKept) cut();  // Leaves the canvas: what follows starts a stroke of its own.
    chunk_.clear();
  }
  void lineTo(Vec2 w) {
    const Vec2 from = current_.bezier.back();
    current_.bezier.insert(current_.bezier.end(), {from + (w - from) / 3.0, from + 2.0 * (w - from) / 3.0, w});
  }
  void cut() {
    cut_ = true;
    endStroke();
  }
  void endStroke() {
    if (current_.bezier.size() >= 4) strokes_.push_back(current_);
    current_.bezier.clear();
  }

  const core::Curve& curve_;
  const render::CurveStroke& style_;
  const render::PixelMap& map_;
  render::FlattenOptions options_;
  render::CurveStroke current_ = style_;
  std::vector<render::CurveStroke> strokes_;
  std::vector<Vec2> chunk_;
  render::FlatPath flat_;
  bool cut_ = false;
};

// ---- SceneBuilder::build ----

render::Scene SceneBuilder::build(const std::optional<SceneView>& view) const {
  PartEmitter emitter(options_, view);
  render::Scene scene = emitter.emptyScene();
  for (std::size_t ci = 0; ci < doc_.curves.size(); ++ci) {
    const core::Curve& curve = doc_.curves[ci];
    const std::size_t n = app::segmentCount(curve);
    if (n == 0) continue;
    // The part goes on from what the scene holds (its polylines and glyphs come after the scene's), so that
    // every piece is written once.
    CurvePart part;
    part.polylines = std::move(scene.polylines);
    part.glyphs = std::move(scene.glyphs);
    part.handleLinesFrom = part.polylines.size();
    emitter.comb(curve, combs_[ci], 0, n, part);
    emitter.marks(curve, 0, curve.knots.size(), part);
    PartEmitter::append(std::move(part), scene);
    if (const render::PixelMap* map = emitter.map()) {
      // Through a view, runs of segments finer than a pixel are flattened (CurveEmitter): memory follows the
      // pixels. The canvas's scene cache keeps Bezier strokes, chunk by chunk, so that a drag can patch them.
      render::CurveStroke style;
      if (!emitter.stroke(curve, 0, n, style)) continue;  // Off the canvas.
      style.bezier.clear();
      const render::ScreenRect reach =
          grow(emitter.clip(), render::strokeReach(style.widthPx * emitter.ratio()) + render::kFlattenTolerancePx);
      for (render::CurveStroke& stroke : CurveEmitter(curve, style, *map, emitter.clip(), emitter.ratio()).emit()) {
        core::Box<2> box;
        for (const Vec2& q : stroke.bezier) box.add(map->toPixels(q));
        if (!misses(box, reach)) scene.curves.push_back(std::move(stroke));
      }
    } else if (auto stroke = emitter.stroke(curve, 0, n)) {
      scene.curves.push_back(std::move(*stroke));
    }
  }
  if (options_.editorStyle) appendOverlays(doc_, options_, view, scene);
  return scene;
}

render::Scene buildScene(const core::Document& doc, const SceneOptions& options) {
  return SceneBuilder(doc, options).build();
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
