#include "render/flatten.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/bezier.hpp"

namespace continuum::render {

using core::Vec2;

namespace {

/// Halving stops here: 2^-40 of a piece is far below a pixel even at the largest scale of the View.
constexpr int kMaxSplitDepth = 40;
/// A piece asking for more uniform chords than this is halved instead, so chords follow the curvature.
constexpr int kMaxUniformChords = 8;

ScreenRect grow(const ScreenRect& r, double margin) {
  return {r.x - margin, r.y - margin, r.width + 2.0 * margin, r.height + 2.0 * margin};
}

bool boxMisses(Vec2 lo, Vec2 hi, const ScreenRect& r) {
  return hi.x < r.x || lo.x > r.x + r.width || hi.y < r.y || lo.y > r.y + r.height;
}

double cross(Vec2 a, Vec2 b) {
  return a.x * b.y - a.y * b.x;
}

// The chord directions from an anchor that pass within a tolerance of a set of points: a wedge from `lo`
// counter-clockwise to `hi` (narrower than a half turn), or any direction while unconstrained. Points
// within the tolerance of the anchor constrain nothing (every chord from the anchor passes near them).
struct Wedge {
  bool constrained = false;
  Vec2 lo{0.0}, hi{0.0};
  double reach = 0.0;  // Largest distance of a constraining point from the anchor.

  static bool inside(Vec2 d, Vec2 lo, Vec2 hi) { return cross(lo, d) >= 0.0 && cross(d, hi) >= 0.0; }

  // Narrows to the directions passing within `tolerance` of q (offset `v` from the anchor); false if none.
  bool narrow(Vec2 v, double tolerance) {
    const double r = glm::length(v);
    if (r <= tolerance) return true;
    reach = std::max(reach, r);
    const Vec2 u = v / r;
    const double s = tolerance / r, c = std::sqrt(1.0 - s * s);  // The half angle a: sin a, cos a.
    const Vec2 lo2{c * u.x + s * u.y, -s * u.x + c * u.y};       // u turned by -a.
    const Vec2 hi2{c * u.x - s * u.y, s * u.x + c * u.y};        // u turned by +a.
    if (!constrained) {
      constrained = true;
      lo = lo2;
      hi = hi2;
      return true;
    }
    const Vec2 nlo = cross(lo, lo2) > 0.0 ? lo2 : lo;  // The later start ...
    const Vec2 nhi = cross(hi, hi2) < 0.0 ? hi2 : hi;  // ... and the earlier end.
    // Both wedges are narrower than a half turn, so a true intersection has its ends inside both.
    if (!inside(nlo, lo, hi) || !inside(nlo, lo2, hi2) || !inside(nhi, lo, hi) || !inside(nhi, lo2, hi2) ||
        cross(nlo, nhi) < 0.0) {
      return false;
    }
    lo = nlo;
    hi = nhi;
    return true;
  }

  // Whether the chord from the anchor to offset v passes within `overshoot` of every constraining point's
  // line of sight: its direction lies in the wedge, and no point projects more than `overshoot` past its end.
  bool accepts(Vec2 v, double overshoot) const {
    if (!constrained) return true;
    return glm::length(v) >= reach - overshoot && inside(v, lo, hi);
  }
};

// Builds runs point by point, merging: the last kept point (the anchor) stays, the newest point is a
// candidate, and the points in between are dropped while each lies within `tolerance` of the chord from the
// anchor to the candidate (tracked in O(1) per point by the wedge of admissible directions, with the
// tolerance split between the distance from the chord's line and the overshoot past its end). Then the whole
// dropped polyline lies within `tolerance` of that chord (distance to a segment is convex), and the chord
// within `tolerance` of the dropped polyline (which joins its ends without leaving the tolerance band, so
// its projection covers the chord).
class RunBuilder {
 public:
  RunBuilder(FlatPath& out, double tolerance) : out_(out), tolerance_(tolerance) {}

  bool open() const { return open_; }

  void add(Vec2 p) {
    if (!open_) {
      open_ = true;
      runFirst_ = out_.points.size();
      out_.points.push_back(p);
      anchor_ = p;
      hasCandidate_ = false;
      wedge_ = {};
      return;
    }
    if (!hasCandidate_) {
      candidate_ = p;
      hasCandidate_ = true;
      return;
    }
    // A dropped point lies within kSideShare tolerance of the chord's line and projects at most
    // kSideShare tolerance past its end: within sqrt(2) kSideShare < 1 tolerance of the chord.
    constexpr double kSideShare = 0.7;
    Wedge trial = wedge_;
    if (trial.narrow(candidate_ - anchor_, kSideShare * tolerance_) &&
        trial.accepts(p - anchor_, kSideShare * tolerance_)) {
      wedge_ = trial;
      candidate_ = p;
      return;
    }
    out_.points.push_back(candidate_);
    anchor_ = candidate_;
    wedge_ = {};
    candidate_ = p;
  }

  /// Reopens the last run of `out` (which must be the last thing written), to continue it.
  void reopen() {
    assert(!open_ && !out_.runs.empty());
    const FlatPath::Run r = out_.runs.back();
    out_.runs.pop_back();
    open_ = true;
    runFirst_ = r.first;
    wedge_ = {};  // No point is dropped yet, so nothing constrains the next chord.
    hasCandidate_ = r.count >= 2;
    if (hasCandidate_) {
      candidate_ = out_.points.back();
      out_.points.pop_back();
    }
    anchor_ = out_.points.back();
  }

  /// Ends the current run (if any).
  void end() {
    if (!open_) return;
    if (hasCandidate_) out_.points.push_back(candidate_);
    out_.runs.push_back(
        {static_cast<std::uint32_t>(runFirst_), static_cast<std::uint32_t>(out_.points.size() - runFirst_), false});
    open_ = false;
  }

 private:
  FlatPath& out_;
  double tolerance_;
  bool open_ = false;
  std::size_t runFirst_ = 0;
  Vec2 anchor_{0.0};
  Vec2 candidate_{0.0};
  bool hasCandidate_ = false;
  Wedge wedge_;
};

// After a closed curve or polyline was flattened into the runs [firstRun, runs.size()): makes one closed run
// when nothing was culled, or joins the last run to the first when both pass through the start point.
void closeLoop(FlatPath& out, std::size_t firstRun, bool broken, bool startKept, bool endKept) {
  if (out.runs.size() <= firstRun) return;
  if (!broken) {
    assert(out.runs.size() == firstRun + 1);
    FlatPath::Run& run = out.runs.back();
    // The last point repeats the first (b_3n == b_0); a closed run does not repeat it.
    if (run.count >= 2) {
      --run.count;
      out.points.pop_back();
    }
    run.closed = run.count >= 3;
    return;
  }
  if (!startKept || !endKept || out.runs.size() < firstRun + 2) return;
  const std::uint32_t base = out.runs[firstRun].first;
  const std::vector<Vec2> points(out.points.begin() + base, out.points.end());
  const std::vector<FlatPath::Run> runs(out.runs.begin() + static_cast<std::ptrdiff_t>(firstRun), out.runs.end());
  out.points.resize(base);
  out.runs.resize(firstRun);
  const auto append = [&](const FlatPath::Run& r, std::uint32_t skip) {
    const auto from = points.begin() + (r.first - base + skip);
    out.points.insert(out.points.end(), from, points.begin() + (r.first - base + r.count));
  };
  // The last run, then the first without its first point (the start point, which ends the last run).
  const FlatPath::Run first = runs.front();
  const FlatPath::Run last = runs.back();
  append(last, 0);
  append(first, 1);
  out.runs.push_back({base, static_cast<std::uint32_t>(out.points.size() - base), false});
  for (std::size_t r = 1; r + 1 < runs.size(); ++r) {
    const auto at = static_cast<std::uint32_t>(out.points.size());
    append(runs[r], 0);
    out.runs.push_back({at, runs[r].count, false});
  }
}

// Tracks what closeLoop needs: whether anything was culled, and whether the first kept point is the start.
struct LoopState {
  bool broken = false;
  bool started = false;
  bool startKept = false;

  void cull() { broken = true; }
  void keep() {
    if (started) return;
    started = true;
    startKept = !broken;
  }
};

struct CubicFlattener {
  RunBuilder& builder;
  ScreenRect bounds;      // The clip grown by the margin.
  double subdivisionTol;  // Pixels.
  LoopState loop;

  // A cubic in pixels.
  void piece(const core::CubicBezier2& c, int depth) {
    const auto& q = c.p;
    const Vec2 lo = glm::min(glm::min(q[0], q[1]), glm::min(q[2], q[3]));
    const Vec2 hi = glm::max(glm::max(q[0], q[1]), glm::max(q[2], q[3]));
    if (boxMisses(lo, hi, bounds)) {
      builder.end();
      loop.cull();
      return;
    }
    const double span = std::max(hi.x - lo.x, hi.y - lo.y);
    // Wang's bound: the chords of n uniform steps stay within (1/8) max|B''| / n^2 of the curve, and
    // max|B''| <= 6 max(|q0 - 2q1 + q2|, |q1 - 2q2 + q3|).
    const double m = std::max(glm::length(q[0] - 2.0 * q[1] + q[2]), glm::length(q[1] - 2.0 * q[2] + q[3]));
    const double chords = std::ceil(std::sqrt(0.75 * m / subdivisionTol));
    if ((chords > kMaxUniformChords || span > kMaxPieceSpanPx) && depth < kMaxSplitDepth) {
      // The halves share their middle point (one value), so they meet exactly.
      const auto [left, right] = core::split(c, 0.5);
      piece(left, depth + 1);
      piece(right, depth + 1);
      return;
    }
    const int n = static_cast<int>(std::clamp(chords, 1.0, 4096.0));
    loop.keep();
    if (!builder.open()) builder.add(q[0]);
    for (int i = 1; i < n; ++i) builder.add(core::evaluate(c, static_cast<double>(i) / n));
    builder.add(q[3]);
  }
};

}  // namespace

PixelMap::PixelMap(const View& view, double pixelRatio)
    : worldCentre_(view.centre()),
      pixelCentre_((view.canvas().x + 0.5 * view.canvas().width) * pixelRatio,
                   (view.canvas().y + 0.5 * view.canvas().height) * pixelRatio),
      scale_(view.scale() * pixelRatio),
      ratio_(pixelRatio),
      canvas_{view.canvas().x * pixelRatio, view.canvas().y * pixelRatio, view.canvas().width * pixelRatio,
              view.canvas().height * pixelRatio} {
  assert(pixelRatio > 0.0);
}

void flattenCubics(std::span<const Vec2> bezier, bool closed, const PixelMap& map, const FlattenOptions& options,
                   FlatPath& out) {
  if (bezier.size() < 4) return;
  assert((bezier.size() - 1) % 3 == 0);
  const std::size_t segments = (bezier.size() - 1) / 3;
  const std::size_t firstRun = out.runs.size();
  RunBuilder builder(out, options.tolerancePx * (1.0 - kSubdivisionShare));
  CubicFlattener flattener{builder, grow(options.clip, options.marginPx), options.tolerancePx * kSubdivisionShare, {}};
  core::CubicBezier2 c;
  c.p[3] = map.toPixels(bezier[0]);
  for (std::size_t s = 0; s < segments; ++s) {
    c.p[0] = c.p[3];
    for (int j = 1; j <= 3; ++j) c.p[j] = map.toPixels(bezier[3 * s + j]);
    flattener.piece(c, 0);
  }
  const bool endKept = builder.open();
  builder.end();
  if (closed) closeLoop(out, firstRun, flattener.loop.broken, flattener.loop.startKept, endKept);
}

void flattenPolyline(std::span<const Vec2> points, bool closed, const PixelMap& map, const FlattenOptions& options,
                     FlatPath& out, bool continueLastRun) {
  if (points.empty()) return;
  const std::size_t firstRun = out.runs.size();
  const ScreenRect bounds = grow(options.clip, options.marginPx);
  RunBuilder builder(out, options.tolerancePx);
  LoopState loop;
  const std::size_t n = points.size();
  if (continueLastRun && !closed && !out.runs.empty() && !out.runs.back().closed) {
    const Vec2 first = map.toPixels(points[0]);
    if (!boxMisses(first, first, bounds)) {
      builder.reopen();
      builder.add(first);
    }
  }
  if (n == 1) {
    const Vec2 p = map.toPixels(points[0]);
    if (!boxMisses(p, p, bounds)) {
      builder.add(p);
      builder.end();
    }
    return;
  }
  const std::size_t segments = closed ? n : n - 1;
  Vec2 b = map.toPixels(points[0]);
  for (std::size_t s = 0; s < segments; ++s) {
    const Vec2 a = b;
    b = map.toPixels(points[(s + 1) % n]);
    double t0 = 0.0, t1 = 1.0;
    if (!clipSegment(a, b, bounds, t0, t1)) {
      builder.end();
      loop.cull();
      continue;
    }
    if (t0 > 0.0) {
      builder.end();
      loop.cull();
    }
    loop.keep();
    if (!builder.open()) builder.add(t0 > 0.0 ? a + t0 * (b - a) : a);
    builder.add(t1 < 1.0 ? a + t1 * (b - a) : b);
    if (t1 < 1.0) {
      builder.end();
      loop.cull();
    }
  }
  const bool endKept = builder.open();
  builder.end();
  if (closed) closeLoop(out, firstRun, loop.broken, loop.startKept, endKept);
}

bool clipSegment(Vec2 a, Vec2 b, const ScreenRect& rect, double& t0, double& t1) {
  t0 = 0.0;
  t1 = 1.0;
  const Vec2 d = b - a;
  // Each side: p t <= q keeps the point a + t d inside.
  const double p[4] = {-d.x, d.x, -d.y, d.y};
  const double q[4] = {a.x - rect.x, rect.x + rect.width - a.x, a.y - rect.y, rect.y + rect.height - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
    if (t0 > t1) return false;
  }
  return true;
}

// ---- Stroke tessellation ----

std::uint32_t packColour(Rgba c) {
  const auto byte = [](float v) { return static_cast<std::uint32_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
  return byte(c.r) | (byte(c.g) << 8) | (byte(c.b) << 16) | (byte(c.a) << 24);
}

namespace {

// Points closer than this (pixels) are one point to the tessellator: no direction can be taken from them.
constexpr double kSamePointPx = 1e-6;
// The `length` of a capped piece whose other end is joined: far beyond any along coordinate.
constexpr double kOpenLength = 1e30;

struct StrokeWriter {
  StrokeMesh& mesh;
  float halfWidth;
  double reach;  // Half the drawn width plus the fringe: how far geometry goes from the centre line.
  std::uint32_t colour;

  StrokeWriter(StrokeMesh& m, const StrokeStyle& style)
      : mesh(m),
        halfWidth(static_cast<float>(0.5 * style.widthPx)),
        reach(0.5 * std::max(style.widthPx, kMinDrawnWidthPx) + kAaFringePx),
        colour(packColour(style.colour)) {}

  std::uint32_t vertex(Vec2 p, double along, double across, double length = 0.0) {
    const auto index = static_cast<std::uint32_t>(mesh.vertices.size());
    mesh.vertices.push_back({static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(along),
                             static_cast<float>(across), static_cast<float>(length), halfWidth, colour});
    return index;
  }
  // Two vertices p + offset (across = +reach) and p - offset (across = -reach); returns the first index.
  std::uint32_t pair(Vec2 p, Vec2 offset, double along = 0.0) {
    const std::uint32_t i = vertex(p + offset, along, reach);
    vertex(p - offset, along, -reach);
    return i;
  }
  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    mesh.indices.push_back(a);
    mesh.indices.push_back(b);
    mesh.indices.push_back(c);
  }
  // The quad between pairs a and b.
  void quad(std::uint32_t a, std::uint32_t b) {
    triangle(a, a + 1, b);
    triangle(a + 1, b + 1, b);
  }
  // A disc of the stroke width around p (a round join or a dot): its distance is the offset itself.
  void disc(Vec2 p) {
    const double h = reach;
    const std::uint32_t i = vertex(p + Vec2{-h, -h}, -h, -h);
    vertex(p + Vec2{h, -h}, h, -h);
    vertex(p + Vec2{-h, h}, -h, h);
    vertex(p + Vec2{h, h}, h, h);
    triangle(i, i + 1, i + 2);
    triangle(i + 1, i + 3, i + 2);
  }
  // Whether the join between pieces with normals n0 -> n1 and lengths l0, l1 is drawn as a miter, and if
  // so the offset of its corner from the point: the corner may stand at most kMiterExcessPx beyond the
  // round join, and the inner corner must not pass the middle of either piece (else the quads would fold).
  bool miter(Vec2 n0, Vec2 n1, double l0, double l1, Vec2& offset) const {
    const Vec2 sum = n0 + n1;
    const double sumLength = glm::length(sum);
    if (sumLength <= 1e-9) return false;
    const Vec2 m = sum / sumLength;
    const double c = glm::dot(m, n0);  // The cosine of half the turning angle.
    const double tanHalf = std::sqrt(std::max(0.0, 1.0 - c * c)) / c;
    if (reach / c - reach > kMiterExcessPx || reach * tanHalf > 0.5 * std::min(l0, l1)) return false;
    offset = (reach / c) * m;
    return true;
  }
};

Vec2 normalOf(Vec2 d) {
  return {-d.y, d.x};
}

}  // namespace

void strokePath(const FlatPath& path, const StrokeStyle& style, StrokeMesh& out) {
  StrokeWriter w(out, style);
  const double h = w.reach;
  constexpr std::uint32_t kNone = ~0u;
  // A join: a miter (offset of its corner from the point) shared by both pieces, or a round join.
  struct Join {
    bool miter = false;
    Vec2 offset{0.0};
    std::uint32_t pair = kNone;
  };
  std::vector<Vec2> p;
  std::vector<Vec2> d;
  std::vector<double> len;
  std::vector<Join> joins;
  for (const FlatPath::Run& run : path.runs) {
    p.clear();
    for (std::uint32_t i = 0; i < run.count; ++i) {
      const Vec2 q = path.points[run.first + i];
      if (p.empty() || glm::length(q - p.back()) > kSamePointPx) p.push_back(q);
    }
    bool closed = run.closed;
    if (closed && p.size() > 1 && glm::length(p.front() - p.back()) <= kSamePointPx) p.pop_back();
    if (p.size() < 3) closed = false;
    if (p.size() == 1) {
      w.disc(p[0]);
      continue;
    }
    const std::size_t n = p.size();
    const std::size_t pieces = closed ? n : n - 1;
    d.resize(pieces);
    len.resize(pieces);
    for (std::size_t k = 0; k < pieces; ++k) {
      const Vec2 v = p[(k + 1) % n] - p[k];
      len[k] = glm::length(v);
      d[k] = v / len[k];
    }
    joins.assign(n, Join{});
    for (std::size_t j = closed ? 0 : 1; j < (closed ? n : n - 1); ++j) {
      const std::size_t in = (j + pieces - 1) % pieces;
      Join& join = joins[j];
      join.miter = w.miter(normalOf(d[in]), normalOf(d[j]), len[in], len[j], join.offset);
      if (!join.miter) w.disc(p[j]);
    }
    // The pair at point j ending or starting piece k: a join's shared miter pair, or a butt end.
    const auto endPair = [&](std::size_t k, std::size_t j) {
      Join& join = joins[j];
      if (!join.miter) return w.pair(p[j], h * normalOf(d[k]));
      if (join.pair == kNone) join.pair = w.pair(p[j], join.offset);
      return join.pair;
    };
    for (std::size_t k = 0; k < pieces; ++k) {
      const std::size_t j0 = k, j1 = (k + 1) % n;
      const bool capStart = !closed && k == 0;
      const bool capEnd = !closed && k + 1 == pieces;
      if (!capStart && !capEnd) {
        w.quad(endPair(k, j0), endPair(k, j1));
        continue;
      }
      // A piece with a round cap: four vertices of its own whose (along, across) are exact coordinates in
      // the frame of the capped end, so the cap needs no extra triangles. An uncapped far end gets
      // kOpenLength, which the shader's cap term never reaches.
      const Vec2 nk = normalOf(d[k]);
      const Vec2 origin = capStart ? p[j0] : p[j1];
      const Vec2 axis = capStart ? d[k] : -d[k];
      const double length = capStart && capEnd ? len[k] : kOpenLength;
      const Vec2 nearOffset = !capStart && joins[j0].miter ? joins[j0].offset : h * nk;
      const Vec2 farOffset = !capEnd && joins[j1].miter ? joins[j1].offset : h * nk;
      const Vec2 nearCentre = capStart ? p[j0] - h * d[k] : p[j0];
      const Vec2 farCentre = capEnd ? p[j1] + h * d[k] : p[j1];
      const Vec2 corners[4] = {nearCentre + nearOffset, nearCentre - nearOffset, farCentre + farOffset,
                               farCentre - farOffset};
      const std::uint32_t first = static_cast<std::uint32_t>(out.vertices.size());
      for (const Vec2& v : corners) w.vertex(v, glm::dot(v - origin, axis), glm::dot(v - origin, nk), length);
      w.quad(first, first + 2);
    }
  }
}

void strokeSegment(Vec2 a, Vec2 b, const StrokeStyle& style, StrokeMesh& out) {
  StrokeWriter w(out, style);
  const Vec2 v = b - a;
  const double l = glm::length(v);
  const Vec2 d = l > kSamePointPx ? v / l : Vec2{1.0, 0.0};
  const Vec2 n = normalOf(d);
  const double h = w.reach;
  const std::uint32_t i = w.vertex(a - h * d + h * n, -h, h, l);
  w.vertex(a - h * d - h * n, -h, -h, l);
  w.vertex(b + h * d + h * n, l + h, h, l);
  w.vertex(b + h * d - h * n, l + h, -h, l);
  w.quad(i, i + 2);
}

double strokeReach(double widthPx) {
  return 0.5 * std::max(widthPx, kMinDrawnWidthPx) + kAaFringePx;
}

SegmentThinner::SegmentThinner(const PixelMap& map, double widthPx, const ScreenRect& clip)
    : map_(map), bounds_(grow(clip, strokeReach(widthPx))) {}

bool SegmentThinner::take(Vec2 a, Vec2 b, Vec2& pa, Vec2& pb) {
  constexpr double kSpacing2 = kSegmentSpacingPx * kSegmentSpacingPx;
  pa = map_.toPixels(a);
  pb = map_.toPixels(b);
  if (have_) {
    const Vec2 da = pa - lastA_, db = pb - lastB_;
    if (glm::dot(da, da) < kSpacing2 && glm::dot(db, db) < kSpacing2) return false;
  }
  double t0 = 0.0, t1 = 1.0;
  if (!clipSegment(pa, pb, bounds_, t0, t1)) return false;
  lastA_ = pa;
  lastB_ = pb;
  have_ = true;
  const Vec2 d = pb - pa;
  if (t1 < 1.0) pb = pa + t1 * d;
  if (t0 > 0.0) pa = pa + t0 * d;
  return true;
}

std::size_t strokeSegments(std::span<const Vec2> a, std::span<const Vec2> b, const PixelMap& map,
                           const StrokeStyle& style, const ScreenRect& clip, StrokeMesh& out) {
  assert(a.size() == b.size());
  SegmentThinner thinner(map, style.widthPx, clip);
  std::size_t drawn = 0;
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i) {
    Vec2 pa, pb;
    if (!thinner.take(a[i], b[i], pa, pb)) continue;
    strokeSegment(pa, pb, style, out);
    ++drawn;
  }
  return drawn;
}

// ---- Grid ----

GridSpacing gridSpacing(double pixelsPerUnit, double targetPx) {
  assert(pixelsPerUnit > 0.0);
  const double x = std::max(targetPx, 1.0) / pixelsPerUnit;  // World units between lines at the target.
  const double k = std::floor(std::log10(x));
  const double f = std::log10(x) - k;  // In [0, 1): x = 10^(k + f).
  const double base = std::pow(10.0, k);
  // Candidates 10^k, 2·10^k, 10^(k+1) at log distances f, |f - log10 2|, 1 - f; the midpoints between them
  // are log10(2)/2 and (1 + log10 2)/2.
  constexpr double kLog2 = 0.30102999566398120;
  if (f < 0.5 * kLog2) return {base, 10.0 * base};
  if (f < 0.5 * (1.0 + kLog2)) return {2.0 * base, 10.0 * base};
  return {10.0 * base, 100.0 * base};
}

void gridMesh(const Grid& grid, const PixelMap& map, const ScreenRect& clip, StrokeMesh& out) {
  if (!grid.on || clip.width <= 0.0 || clip.height <= 0.0) return;
  const double ratio = map.pixelRatio();
  const double width = std::max(1.0, std::round(ratio));  // Whole device pixels, so lines stay crisp.
  const GridSpacing spacing = gridSpacing(map.pixelsPerUnit(), grid.targetSpacingPx * ratio);
  const auto every = static_cast<long long>(std::llround(spacing.major / spacing.minor));
  // Centre a line of `width` device pixels on the pixel boundary (even width) or pixel centre (odd) nearest v.
  const auto snap = [&](double v) { return std::floor(v - 0.5 * width + 0.5) + 0.5 * width; };
  const double ppu = map.pixelsPerUnit();
  // World range of the clip (pixels y down, world y up).
  const Vec2 origin = map.toPixels(Vec2{0.0, 0.0});
  const double wx0 = (clip.x - origin.x) / ppu, wx1 = (clip.x + clip.width - origin.x) / ppu;
  const double wy0 = (origin.y - clip.y - clip.height) / ppu, wy1 = (origin.y - clip.y) / ppu;
  const double top = clip.y, bottom = clip.y + clip.height, left = clip.x, right = clip.x + clip.width;
  const auto lines = [&](bool major, Rgba colour) {
    const StrokeStyle style{width, colour};
    const long long i0 = static_cast<long long>(std::ceil(wx0 / spacing.minor));
    const long long i1 = static_cast<long long>(std::floor(wx1 / spacing.minor));
    const long long j0 = static_cast<long long>(std::ceil(wy0 / spacing.minor));
    const long long j1 = static_cast<long long>(std::floor(wy1 / spacing.minor));
    if (i1 - i0 > 20000 || j1 - j0 > 20000) return;  // Cannot happen with targetPx >= 1; a guard only.
    for (long long i = i0; i <= i1; ++i) {
      if (i == 0 || ((i % every) == 0) != major) continue;
      const double x = snap(origin.x + static_cast<double>(i) * spacing.minor * ppu);
      strokeSegment({x, top}, {x, bottom}, style, out);
    }
    for (long long j = j0; j <= j1; ++j) {
      if (j == 0 || ((j % every) == 0) != major) continue;
      const double y = snap(origin.y - static_cast<double>(j) * spacing.minor * ppu);
      strokeSegment({left, y}, {right, y}, style, out);
    }
  };
  lines(false, grid.minor);
  lines(true, grid.major);
  const StrokeStyle axes{width, grid.axes};
  if (origin.x >= left - width && origin.x <= right + width) {
    strokeSegment({snap(origin.x), top}, {snap(origin.x), bottom}, axes, out);
  }
  if (origin.y >= top - width && origin.y <= bottom + width) {
    strokeSegment({left, snap(origin.y)}, {right, snap(origin.y)}, axes, out);
  }
}

// ---- A whole scene ----

double glyphReach(double radius, double pixelRatio) {
  return 1.3 * radius + 14.0 * pixelRatio + 1.0;  // A selected or hovered triangle's quad in glyph.vert.glsl.
}

ScreenRect canvasClip(const PixelMap& map, int framebufferWidth, int framebufferHeight) {
  const ScreenRect& c = map.canvas();
  const double x0 = std::max(c.x, 0.0), y0 = std::max(c.y, 0.0);
  const double x1 = std::min(c.x + c.width, static_cast<double>(framebufferWidth));
  const double y1 = std::min(c.y + c.height, static_cast<double>(framebufferHeight));
  return {x0, y0, std::max(0.0, x1 - x0), std::max(0.0, y1 - y0)};
}

void buildSceneGeometry(const Scene& scene, const View& view, int framebufferWidth, int framebufferHeight,
                        double pixelRatio, SceneGeometry& out) {
  out.clear();
  const PixelMap map(view, pixelRatio);
  out.clip = canvasClip(map, framebufferWidth, framebufferHeight);
  if (out.clip.width <= 0.0 || out.clip.height <= 0.0) return;
  const ScreenRect& clip = out.clip;
  const auto reach = [&](float widthPx) { return strokeReach(widthPx * pixelRatio); };

  gridMesh(scene.grid, map, clip, out.strokes);
  for (const SegmentSet& teeth : scene.combTeeth) {
    out.counts.segments +=
        strokeSegments(teeth.a, teeth.b, map, {teeth.widthPx * pixelRatio, teeth.colour}, clip, out.strokes);
  }
  FlatPath& path = out.scratch;
  for (std::size_t i = 0; i < scene.polylines.size(); ++i) {
    const Polyline& line = scene.polylines[i];
    const FlattenOptions options{kPolylineMergePx, clip, reach(line.widthPx)};
    path.clear();
    flattenPolyline(line.points, line.closed, map, options, path);
    // Open polylines of one style that meet (a comb's per-segment envelopes) are stroked as one, so that
    // sub-pixel pieces merge across them and no caps are drawn in between.
    while (i + 1 < scene.polylines.size() && !line.closed && !line.points.empty()) {
      const Polyline& next = scene.polylines[i + 1];
      if (next.closed || next.points.empty() || next.widthPx != line.widthPx || !(next.colour == line.colour)) break;
      const double gap =
          glm::length(map.toPixels(next.points.front()) - map.toPixels(scene.polylines[i].points.back()));
      if (gap > kPolylineJoinGapPx) break;
      flattenPolyline(next.points, false, map, options, path, true);
      ++i;
    }
    out.counts.polylinePoints += path.points.size();
    strokePath(path, {line.widthPx * pixelRatio, line.colour}, out.strokes);
  }
  for (const CurveStroke& curve : scene.curves) {
    path.clear();
    flattenCubics(curve.bezier, curve.closed, map,
                  {kFlattenTolerancePx, clip, reach(curve.widthPx) + kFlattenTolerancePx}, path);
    out.counts.curvePoints += path.points.size();
    strokePath(path, {curve.widthPx * pixelRatio, curve.colour}, out.strokes);
  }
  for (const SegmentSet& ticks : scene.ticks) {
    out.counts.segments +=
        strokeSegments(ticks.a, ticks.b, map, {ticks.widthPx * pixelRatio, ticks.colour}, clip, out.strokes);
  }
  for (const Glyph& g : scene.glyphs) {
    const Vec2 p = map.toPixels(g.position);
    const double radius = 0.5 * g.sizePx * pixelRatio;
    const double r = glyphReach(radius, pixelRatio);
    if (p.x < clip.x - r || p.x > clip.x + clip.width + r || p.y < clip.y - r || p.y > clip.y + clip.height + r) {
      continue;
    }
    std::uint32_t flags = static_cast<std::uint32_t>(g.shape);
    if (g.selected) flags |= kGlyphSelected;
    if (g.hovered) flags |= kGlyphHovered;
    // Centred on the nearest pixel centre, so that outlines of whole-pixel glyph sizes stay crisp; a glyph
    // marks a point, and half a pixel of offset does not show against an anti-aliased curve.
    const Vec2 centre{std::floor(p.x) + 0.5, std::floor(p.y) + 0.5};
    out.glyphs.push_back({static_cast<float>(centre.x), static_cast<float>(centre.y), static_cast<float>(radius),
                          packColour(g.fill), packColour(g.outline), flags});
  }
  out.counts.glyphs = out.glyphs.size();
}

}  // namespace continuum::render
