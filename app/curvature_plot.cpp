#include "app/curvature_plot.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <limits>
#include <tuple>

#include <imgui.h>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "app/scene_builder.hpp"
#include "core/continuity.hpp"
#include "core/curvature.hpp"

namespace continuum::app {

namespace {

/// core::arcLength's tolerance for a segment: this times the extent of its control points, as core's own
/// samplers use (far below a pixel of any plot, and cheap: the 8-point rule meets it at once on most cubics).
constexpr double kArcLengthRelative = 1e-12;
/// The widest rounded plot width: samples stop following the width beyond it (a plot 16k pixels wide).
constexpr int kMaxDensity = 1 << 14;

core::CubicBezier2 segmentOf(const core::Curve& c, int j) {
  const std::size_t n = c.knots.size();
  const core::Knot& a = c.knots[j];
  const core::Knot& b = c.knots[(j + 1) % n];
  return core::CubicBezier2{{a.p, a.out, b.in, b.p}};
}

double segmentEnd(const core::Curve& c, int j) {
  return j + 1 < static_cast<int>(c.knots.size()) ? c.knots[j + 1].t : c.tClose;
}

core::Bezier2 toBezier(const core::CubicBezier2& c) {
  return core::Bezier2{{c.p[0], c.p[1], c.p[2], c.p[3]}};
}

/// core::curvature, none where it is not finite either (coordinates so small that |x'|^3 underflows).
std::optional<double> kappaOf(const core::Bezier2& b, double u) {
  const std::optional<double> k = core::curvature(b, u);
  if (k && std::isfinite(*k)) return k;
  return std::nullopt;
}

/// ‖x′(t)‖ = ‖y′(u)‖ / Δ (MATH.md §2), none where it is not finite (Δ not positive, or an overflow). At an end
/// the derivative is the exact 3 (p₁ − p₀) or 3 (p₃ − p₂): 0 exactly at a retracted handle.
std::optional<double> speedOf(const core::CubicBezier2& c, double u, double dt) {
  const double v = glm::length(core::derivative(c, u, 1)) / dt;
  if (dt > 0.0 && std::isfinite(v)) return v;
  return std::nullopt;
}

/// "C" or "G" with the order as a superscript; "gap" for -1.
std::string orderLabel(const char* letter, int r) {
  if (r < 0) return "gap";
  static const char* const kSuperscripts[] = {"\u2070", "\u00b9", "\u00b2"};
  std::string text = letter;
  text += kSuperscripts[std::min(r, 2)];
  return text;
}

int roundedWidth(int widthPx) {
  return static_cast<int>(std::bit_ceil(static_cast<unsigned>(std::clamp(widthPx, 1, kMaxDensity))));
}

/// The pixel column of x (floor, without a call into libm: x is finite and within a frame).
long columnOf(float x) {
  const long c = static_cast<long>(x);
  return x < static_cast<float>(c) ? c - 1 : c;
}

/// v clamped to [lo, hi]; NaN gives lo.
float clampTo(double v, double lo, double hi) {
  if (!(v >= lo)) return static_cast<float>(lo);
  if (v > hi) return static_cast<float>(hi);
  return static_cast<float>(v);
}

}  // namespace

// ---- PlotSeries ----

std::pair<double, double> PlotSeries::domain(PlotAxis axis) const {
  if (empty()) return {0.0, 0.0};
  if (axis == PlotAxis::T) return {segments_.front().t0, segments_.back().t1};
  return {0.0, s0_.back()};
}

PlotSeries::Update PlotSeries::update(const core::Curve& curve, int widthPx) {
  const int density = roundedWidth(widthPx);
  const int n = static_cast<int>(app::segmentCount(curve));
  if (density != density_ || curve.id != curveId_ || curve.closed != closed_ || n != segmentCount()) {
    rebuild(curve, density);
    return {true, n};
  }
  std::vector<int> changed;
  for (int i = 0; i < n; ++i) {
    const Segment& g = segments_[i];
    if (g.t0 != curve.knots[i].t || g.t1 != segmentEnd(curve, i) || !(g.bezier == segmentOf(curve, i)))
      changed.push_back(i);
  }
  if (changed.empty()) return {false, 0};
  const double totalT = segmentEnd(curve, n - 1) - curve.knots.front().t, totalS = length();
  // Resample the changed segments; those that keep their sample count are written in place.
  std::vector<std::pair<int, std::vector<PlotSample>>> moved;  // Segments whose sample count changed.
  std::vector<PlotSample> scratch;
  for (int i : changed) {
    Segment& g = segments_[i];
    g.bezier = segmentOf(curve, i);
    g.t0 = curve.knots[i].t;
    g.t1 = segmentEnd(curve, i);
    const core::Bezier2 b = toBezier(g.bezier);
    scratch.clear();
    sampleSegment(i, b, measure(i, b), totalT, totalS, scratch);
    const int first = first_[i], count = first_[i + 1] - first;
    if (static_cast<int>(scratch.size()) == count) {
      for (int k = 0; k < count; ++k) {
        samples_[first + k] = scratch[k];
        localS_[first + k] = scratch[k].s;
      }
    } else {
      moved.emplace_back(i, scratch);
    }
  }
  if (!moved.empty()) {
    std::vector<PlotSample> samples;
    std::vector<double> local;
    std::vector<int> first(n + 1, 0);
    samples.reserve(samples_.size());
    local.reserve(samples_.size());
    std::size_t next = 0;  // Into moved, which is in segment order.
    for (int i = 0; i < n; ++i) {
      first[i] = static_cast<int>(samples.size());
      if (next < moved.size() && moved[next].first == i) {
        for (const PlotSample& sample : moved[next].second) {
          samples.push_back(sample);
          local.push_back(sample.s);
        }
        ++next;
      } else {
        samples.insert(samples.end(), samples_.begin() + first_[i], samples_.begin() + first_[i + 1]);
        local.insert(local.end(), localS_.begin() + first_[i], localS_.begin() + first_[i + 1]);
      }
    }
    first[n] = static_cast<int>(samples.size());
    samples_ = std::move(samples);
    localS_ = std::move(local);
    first_ = std::move(first);
  }
  finish(changed.front());
  for (int i : changed) {
    // The joints at the segment's two ends.
    if (i > 0) setJoint(i - 1);
    if (i + 1 < n) setJoint(i);
    if (closed_ && (i == 0 || i == n - 1)) setJoint(n - 1);
  }
  return {false, static_cast<int>(changed.size())};
}

void PlotSeries::rebuild(const core::Curve& curve, int density) {
  curveId_ = curve.id;
  closed_ = curve.closed;
  density_ = density;
  const int n = static_cast<int>(app::segmentCount(curve));
  segments_.assign(n, Segment{});
  samples_.clear();
  localS_.clear();
  first_.assign(1, 0);
  // The segments' lengths first: a segment's share of the arc length sets its sample count.
  std::vector<double> whole(n);
  double totalS = 0.0;
  for (int i = 0; i < n; ++i) {
    Segment& g = segments_[i];
    g.bezier = segmentOf(curve, i);
    g.t0 = curve.knots[i].t;
    g.t1 = segmentEnd(curve, i);
    whole[i] = measure(i, toBezier(g.bezier));
    totalS += whole[i];
  }
  const double totalT = n > 0 ? segments_.back().t1 - segments_.front().t0 : 0.0;
  first_.reserve(n + 1);
  for (int i = 0; i < n; ++i) {
    const std::size_t before = samples_.size();
    sampleSegment(i, toBezier(segments_[i].bezier), whole[i], totalT, totalS, samples_);
    for (std::size_t k = before; k < samples_.size(); ++k) localS_.push_back(samples_[k].s);
    first_.push_back(static_cast<int>(samples_.size()));
  }
  // Interior joints at knots 1 ... n - 1 (joint j - 1 at knot j), then the closing one.
  joints_.assign(n < 1 ? 0 : closed_ ? n : n - 1, PlotJoint{});
  finish(0);
  for (int j = 0; j < static_cast<int>(joints_.size()); ++j) setJoint(j);
}

double PlotSeries::measure(int i, const core::Bezier2& b) {
  Segment& g = segments_[i];
  g.lo = g.hi = g.bezier.p[0];
  for (const core::Vec2& p : g.bezier.p) {
    g.lo = glm::min(g.lo, p);
    g.hi = glm::max(g.hi, p);
  }
  g.extent = glm::length(g.hi - g.lo);
  g.tolerance = kArcLengthRelative * std::max(g.extent, std::numeric_limits<double>::min());
  return core::arcLength(b, g.tolerance);
}

void PlotSeries::sampleSegment(int i, const core::Bezier2& b, double whole, double totalT, double totalS,
                               std::vector<PlotSample>& out) {
  Segment& g = segments_[i];
  double share = 0.0;
  if (totalT > 0.0) share = (g.t1 - g.t0) / totalT;
  if (totalS > 0.0) share = std::max(share, whole / totalS);
  const double wanted = std::ceil(share * density_ / kPlotPixelsPerInterval);
  const int m = wanted >= kPlotMaxIntervals ? kPlotMaxIntervals : std::max(1, static_cast<int>(wanted));
  g.kappaStart = kappaOf(b, 0.0);
  g.kappaEnd = kappaOf(b, 1.0);
  g.kappaLo = g.kappaHi = 0.0;
  const double dt = g.t1 - g.t0;
  g.speedStart = speedOf(g.bezier, 0.0, dt);
  g.speedEnd = speedOf(g.bezier, 1.0, dt);
  g.speedHi = 0.0;
  const bool exactEnds = g.kappaStart && g.kappaEnd;
  double previous = 0.0, local = 0.0;
  for (int j = 0; j <= m; ++j) {
    PlotSample sample;
    sample.segment = i;
    sample.u = static_cast<double>(j) / m;
    if (j == 0) {
      sample.kappa = g.kappaStart;
    } else if (j == m) {
      sample.kappa = g.kappaEnd;
    } else {
      sample.kappa = kappaOf(b, sample.u);
    }
    if (!sample.kappa && (j == 0 || j == m)) {
      sample.u = j == 0 ? core::kRetractedEndInset : 1.0 - core::kRetractedEndInset;
      sample.kappa = kappaOf(b, sample.u);
      sample.inset = true;
    }
    if (sample.kappa && !sample.inset) {
      g.kappaLo = std::min(g.kappaLo, *sample.kappa);
      g.kappaHi = std::max(g.kappaHi, *sample.kappa);
    }
    sample.speed = sample.inset ? speedOf(g.bezier, sample.u, dt)
                   : j == 0     ? g.speedStart
                   : j == m     ? g.speedEnd
                                : speedOf(g.bezier, sample.u, dt);
    if (sample.speed) g.speedHi = std::max(g.speedHi, *sample.speed);
    sample.t = j == 0 && !sample.inset ? g.t0 : j == m && !sample.inset ? g.t1 : g.t0 + sample.u * (g.t1 - g.t0);
    if (sample.u > previous) {
      // One interval over the whole segment is its length, measured above.
      local += m == 1 && exactEnds ? whole : core::arcLength(b, g.tolerance, previous, sample.u);
      previous = sample.u;
    }
    sample.s = local;
    out.push_back(sample);
  }
  g.length = previous < 1.0 ? local + core::arcLength(b, g.tolerance, previous, 1.0) : local;
}

void PlotSeries::finish(int from) {
  const int n = segmentCount();
  s0_.resize(n + 1);
  s0_[0] = 0.0;
  for (int i = from; i < n; ++i) s0_[i + 1] = s0_[i] + segments_[i].length;
  // The last sample of a segment ends where the next begins: the same sum, so the same bits.
  for (std::size_t k = first_[from]; k < samples_.size(); ++k) samples_[k].s = s0_[samples_[k].segment] + localS_[k];
  for (PlotJoint& j : joints_) j.s = j.closing ? s0_[n] : s0_[j.knot];
  double lo = 0.0, hi = 0.0, fastest = 0.0;
  core::Vec2 boxLo{0.0}, boxHi{0.0};
  for (int i = 0; i < n; ++i) {
    const Segment& g = segments_[i];
    lo = std::min(lo, g.kappaLo);
    hi = std::max(hi, g.kappaHi);
    fastest = std::max(fastest, g.speedHi);
    boxLo = i == 0 ? g.lo : glm::min(boxLo, g.lo);
    boxHi = i == 0 ? g.hi : glm::max(boxHi, g.hi);
  }
  const double extent = glm::length(boxHi - boxLo), span = hi - lo;
  flatKappa_ = !(span > kPlotFlatRelative / extent);
  flatSpeed_ = !(fastest > 0.0);
  if (!flatKappa_) {
    range_ = KappaRange{lo - 0.05 * span, hi + 0.05 * span};
  } else {
    range_ = extent > 0.0 ? KappaRange{-1.0 / extent, 1.0 / extent} : KappaRange{};
  }
  // 1.05 of a finite double may overflow: then the greatest double.
  const double top = 1.05 * fastest;
  speedRange_ = KappaRange{0.0, fastest > 0.0 ? (std::isfinite(top) ? top : std::numeric_limits<double>::max()) : 1.0};
}

void PlotSeries::setJoint(int index) {
  const int n = segmentCount();
  const bool closing = closed_ && index == n - 1;
  const int left = closing ? n - 1 : index, right = closing ? 0 : index + 1;
  const Segment &a = segments_[left], &b = segments_[right];
  PlotJoint& j = joints_[index];
  j.knot = closing ? 0 : right;
  j.closing = closing;
  j.t = a.t1;
  j.s = s0_[left + 1];
  j.before = a.kappaEnd;
  j.after = b.kappaStart;
  const double extent = std::max(a.extent, b.extent);
  if (!j.before || !j.after) {
    j.jump = true;
  } else {
    const double floor = std::max({std::abs(*j.before), std::abs(*j.after), extent > 0.0 ? 1.0 / extent : 0.0});
    j.jump = std::abs(*j.after - *j.before) > kPlotJumpRelative * floor;
  }
  j.speedBefore = a.speedEnd;
  j.speedAfter = b.speedStart;
  if (!j.speedBefore || !j.speedAfter) {
    j.speedJump = true;
  } else {
    const double dt = std::max(a.t1 - a.t0, b.t1 - b.t0);
    const double floor = std::max({*j.speedBefore, *j.speedAfter, dt > 0.0 ? extent / dt : 0.0});
    j.speedJump = std::abs(*j.speedAfter - *j.speedBefore) > kPlotJumpRelative * floor;
  }
  if (classify_) {
    const core::JointReport r = core::classifyJoint(toBezier(a.bezier), a.t1 - a.t0, toBezier(b.bezier), b.t1 - b.t0);
    j.C = r.C;
    j.G = r.G;
  } else {
    j.C.reset();
    j.G.reset();
  }
}

double PlotSeries::abscissa(PlotAxis axis, core::SplineParam p) const {
  if (empty()) return 0.0;
  const int i = std::clamp(p.segment, 0, segmentCount() - 1);
  const double u = std::clamp(p.u, 0.0, 1.0);
  const Segment& g = segments_[i];
  if (axis == PlotAxis::T) return u <= 0.0 ? g.t0 : u >= 1.0 ? g.t1 : g.t0 + u * (g.t1 - g.t0);
  if (u <= 0.0) return s0_[i];
  if (u >= 1.0) return s0_[i + 1];
  return s0_[i] + core::arcLength(toBezier(g.bezier), g.tolerance, 0.0, u);
}

core::SplineParam PlotSeries::locate(PlotAxis axis, double x) const {
  if (empty()) return {};
  const int n = segmentCount();
  const auto [a0, a1] = domain(axis);
  x = std::clamp(x, a0, a1);
  if (axis == PlotAxis::T) {
    // The last segment whose t0 <= x.
    const auto it = std::upper_bound(segments_.begin() + 1, segments_.end(), x,
                                     [](double v, const Segment& g) { return v < g.t0; });
    const int i = static_cast<int>(it - segments_.begin()) - 1;
    const Segment& g = segments_[i];
    return {i, g.t1 > g.t0 ? std::clamp((x - g.t0) / (g.t1 - g.t0), 0.0, 1.0) : 0.0};
  }
  // The last segment whose s0 <= x (which skips segments of length 0).
  const auto it = std::upper_bound(s0_.begin() + 1, s0_.begin() + n, x);
  const int i = static_cast<int>(it - s0_.begin()) - 1;
  const Segment& g = segments_[i];
  return {i, core::parameterAtArcLength(toBezier(g.bezier), x - s0_[i], g.length, g.tolerance)};
}

core::Vec2 PlotSeries::point(core::SplineParam p) const {
  if (empty()) return core::Vec2{0.0};
  const int i = std::clamp(p.segment, 0, segmentCount() - 1);
  return core::evaluate(segments_[i].bezier, std::clamp(p.u, 0.0, 1.0));
}

std::optional<double> PlotSeries::kappa(core::SplineParam p) const {
  if (empty()) return std::nullopt;
  const int i = std::clamp(p.segment, 0, segmentCount() - 1);
  return kappaOf(toBezier(segments_[i].bezier), std::clamp(p.u, 0.0, 1.0));
}

std::optional<double> PlotSeries::speed(core::SplineParam p) const {
  if (empty()) return std::nullopt;
  const int i = std::clamp(p.segment, 0, segmentCount() - 1);
  const Segment& g = segments_[i];
  return speedOf(g.bezier, std::clamp(p.u, 0.0, 1.0), g.t1 - g.t0);
}

std::string continuityLabel(const PlotJoint& joint) {
  if (!joint.C || !joint.G) return {};
  // A gap is one word: neither order holds.
  if (*joint.C < 0) return "gap";
  return orderLabel("C", *joint.C) + orderLabel("G", *joint.G);
}

// ---- Layout ----

double PlotMapping::x(double abscissa) const {
  return frame.x0 + (abscissa - a0) / (a1 - a0) * frame.width();
}

double PlotMapping::y(double k) const {
  return frame.y1 - (k - kappa.lo) / (kappa.hi - kappa.lo) * frame.height();
}

double PlotMapping::abscissaAt(double px) const {
  return a0 + (px - frame.x0) / frame.width() * (a1 - a0);
}

PlotMapping plotMapping(const PlotSeries& series, PlotAxis axis, KappaRange range, PlotFrame frame,
                        PlotQuantity quantity) {
  PlotMapping m;
  m.axis = axis;
  m.quantity = quantity;
  std::tie(m.a0, m.a1) = series.domain(axis);
  if (!(m.a1 > m.a0)) m.a1 = m.a0 + 1.0;
  m.kappa = range;
  m.frame = frame;
  return m;
}

KappaRange sharedRange(const std::vector<KappaRange>& ranges, std::optional<KappaRange> whole) {
  if (whole) {
    const KappaRange shared = sharedRange(ranges);
    return KappaRange{std::min(shared.lo, whole->lo), std::max(shared.hi, whole->hi)};
  }
  if (ranges.empty()) return KappaRange{};
  if (ranges.size() == 1) return ranges.front();
  std::vector<KappaRange> bySpan = ranges;
  std::sort(bySpan.begin(), bySpan.end(),
            [](const KappaRange& a, const KappaRange& b) { return a.hi - a.lo < b.hi - b.lo; });
  const std::size_t tame = (bySpan.size() + 1) / 2;
  KappaRange core = bySpan.front(), all = bySpan.front();
  for (std::size_t i = 1; i < bySpan.size(); ++i) {
    if (i < tame) core = KappaRange{std::min(core.lo, bySpan[i].lo), std::max(core.hi, bySpan[i].hi)};
    all = KappaRange{std::min(all.lo, bySpan[i].lo), std::max(all.hi, bySpan[i].hi)};
  }
  const double reach = kPlotWildSpans * (core.hi - core.lo);
  const KappaRange shared{std::max(all.lo, core.lo - reach), std::min(all.hi, core.hi + reach)};
  // A reach that overflows (spans near the greatest double) leaves the union.
  return shared.hi > shared.lo && std::isfinite(shared.hi - shared.lo) ? shared : all;
}

std::vector<double> niceTicks(double lo, double hi, int count) {
  std::vector<double> ticks;
  const double raw = (hi - lo) / std::max(count, 1);
  if (!(hi > lo) || !std::isfinite(raw) || !(raw > 0.0)) return ticks;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10.0 * magnitude;
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  }
  const double k0 = std::ceil(lo / step), k1 = std::floor(hi / step);
  if (!(k1 - k0 < 4.0 * count + 4.0)) return ticks;  // Rounding far beyond double precision: no ticks.
  for (double k = k0; k <= k1; k += 1.0) ticks.push_back(k == 0.0 ? 0.0 : k * step);
  return ticks;
}

namespace {

/// Builds a polyline's runs, keeping of each pixel column its first, least, greatest and last point.
class ColumnReducer {
 public:
  explicit ColumnReducer(PlotPicture& picture) : picture_(picture) {}

  void add(float x, float y) {
    const long column = columnOf(x);
    if (!inRun_) {
      picture_.runs.push_back(static_cast<int>(picture_.points.size()));
      inRun_ = true;
    } else if (column != column_) {
      flush();
    }
    const Entry e{{x, y}, index_++};
    if (!open_) {
      column_ = column;
      first_ = last_ = low_ = high_ = e;
      open_ = true;
      return;
    }
    last_ = e;
    if (y < low_.p.y) low_ = e;
    if (y > high_.p.y) high_ = e;
  }
  void breakRun() {
    flush();
    inRun_ = false;
  }
  void end() {
    breakRun();
    picture_.runs.push_back(static_cast<int>(picture_.points.size()));
  }

 private:
  struct Entry {
    PlotPoint p;
    long index = 0;
  };

  void flush() {
    if (!open_) return;
    open_ = false;
    Entry mid[2] = {low_, high_};
    if (mid[1].index < mid[0].index) std::swap(mid[0], mid[1]);
    long emitted = first_.index;
    push(first_.p);
    for (const Entry& e : mid) {
      if (e.index == emitted || e.index == last_.index) continue;
      push(e.p);
      emitted = e.index;
    }
    if (last_.index != first_.index) push(last_.p);
  }
  /// Appends p unless it repeats the run's last point (a joint where κ is continuous has two samples there; a
  /// polyline of ImGui draws a blot at a segment of length 0).
  void push(PlotPoint p) {
    std::vector<PlotPoint>& points = picture_.points;
    const bool repeat =
        static_cast<int>(points.size()) > picture_.runs.back() && points.back().x == p.x && points.back().y == p.y;
    if (!repeat) points.push_back(p);
  }

  PlotPicture& picture_;
  bool inRun_ = false, open_ = false;
  long column_ = 0;
  long index_ = 0;
  Entry first_, last_, low_, high_;
};

}  // namespace

PlotPicture layoutPlot(const PlotSeries& series, const PlotMapping& mapping, const PlotLayoutOptions& options) {
  PlotPicture picture;
  const PlotFrame& f = mapping.frame;
  const double yLow = f.y0 - f.height(), yHigh = f.y1 + f.height();
  // PlotMapping::x and y with their quotients taken once (this runs over every sample, every frame).
  const double kx = f.width() / (mapping.a1 - mapping.a0), ky = f.height() / (mapping.kappa.hi - mapping.kappa.lo);
  auto yOf = [&](const std::optional<double>& value) {
    return clampTo(f.y1 - (value.value_or(0.0) - mapping.kappa.lo) * ky, yLow, yHigh);
  };
  const PlotQuantity q = mapping.quantity;
  auto xOf = [&](double abscissa) { return clampTo(f.x0 + (abscissa - mapping.a0) * kx, f.x0, f.x1); };

  const std::vector<PlotSample>& samples = series.samples();
  ColumnReducer reducer(picture);
  for (const PlotSample& sample : samples) {
    const std::optional<double>& value = sample.value(q);
    if (!value) {
      reducer.breakRun();
      continue;
    }
    reducer.add(xOf(sample.abscissa(mapping.axis)), yOf(value));
  }
  reducer.end();
  // Where the polyline leaves the frame: each column keeps its least and greatest points, so its points say
  // it to the pixel (at most four a column, not a pass over every sample).
  for (std::size_t r = 0; r + 1 < picture.runs.size(); ++r) {
    bool above = false, below = false;  // The last point was beyond that edge.
    for (int k = picture.runs[r]; k < picture.runs[r + 1]; ++k) {
      const PlotPoint& p = picture.points[k];
      const bool over = p.y<f.y0, under = p.y> f.y1;
      if (over && above) picture.clippedAbove.back().to = p.x;
      if (over && !above) picture.clippedAbove.push_back({p.x, p.x});
      if (under && below) picture.clippedBelow.back().to = p.x;
      if (under && !below) picture.clippedBelow.push_back({p.x, p.x});
      above = over;
      below = under;
    }
  }

  // Joints: each at its abscissa with the samples on either side, as the polyline has them.
  double lastX = -std::numeric_limits<double>::infinity();
  long lastJumpColumn = std::numeric_limits<long>::min();
  const std::vector<PlotJoint>& joints = series.joints();
  for (std::size_t ji = 0; ji < joints.size(); ++ji) {
    const PlotJoint& joint = joints[ji];
    const int right = joint.closing ? 0 : joint.knot;
    const PlotSample& after = samples[series.firstSample(right)];
    const PlotSample& before = joint.closing ? samples.back() : samples[series.firstSample(right) - 1];
    PlotJointMark mark;
    mark.joint = static_cast<int>(ji);
    mark.yBefore = yOf(before.value(q));
    mark.yAfter = yOf(after.value(q));
    mark.jump = joint.jumps(q);
    mark.undefined = !joint.valueBefore(q) || !joint.valueAfter(q);
    if (joint.closing) {
      // At both ends of the series' domain (the frame's edges unless the plot spans other curves too).
      const auto [d0, d1] = series.domain(mapping.axis);
      mark.x = xOf(d1);
      picture.joints.push_back(mark);
      mark.x = xOf(d0);
      picture.joints.push_back(mark);
      continue;
    }
    mark.x = xOf(joint.abscissa(mapping.axis));
    const long column = columnOf(mark.x);
    if (mark.x - lastX >= options.jointSpacingPx || (mark.jump && column != lastJumpColumn)) {
      picture.joints.push_back(mark);
      lastX = mark.x;
      if (mark.jump) lastJumpColumn = column;
    }
  }

  // A line across the plot for each joint with room about it (a closing joint's marks on the edges leave the
  // others room); where joints crowd, their markers only. The (C, G) label wants more room, and the closing
  // joint's labels take theirs. In order of x the marks are as pushed, but for the closing joint's second one
  // (at the left edge, pushed last).
  const std::size_t count = picture.joints.size();
  std::vector<std::size_t> order(count);
  for (std::size_t k = 0; k < count; ++k) order[k] = k;
  if (count > 1 && joints[picture.joints.back().joint].closing)
    std::rotate(order.begin(), order.end() - 1, order.end());
  auto room = [&](std::size_t i, float spacing, bool closingCounts) {
    const PlotJointMark& m = picture.joints[order[i]];
    auto apart = [&](std::size_t other) {
      return (!closingCounts && joints[picture.joints[other].joint].closing) ||
             std::abs(m.x - picture.joints[other].x) >= spacing;
    };
    return (i == 0 || apart(order[i - 1])) && (i + 1 == count || apart(order[i + 1]));
  };
  for (std::size_t i = 0; i < count; ++i) {
    PlotJointMark& m = picture.joints[order[i]];
    const PlotJoint& joint = joints[m.joint];
    m.line = joint.closing || room(i, options.jointLineSpacingPx, false);
    m.label = m.line && joint.C && joint.G && room(i, options.jointLabelSpacingPx, true);
  }

  const int xCount = std::max(1, static_cast<int>(f.width() / std::max(options.xTickSpacingPx, 1.0f)));
  for (double v : niceTicks(mapping.a0, mapping.a1, xCount)) picture.xTicks.push_back({v, xOf(v)});
  const int yCount = std::max(1, static_cast<int>(f.height() / std::max(options.yTickSpacingPx, 1.0f)));
  for (double v : niceTicks(mapping.kappa.lo, mapping.kappa.hi, yCount))
    picture.yTicks.push_back({v, clampTo(mapping.y(v), f.y0, f.y1)});
  if (mapping.kappa.lo <= 0.0 && mapping.kappa.hi >= 0.0) picture.zeroY = clampTo(mapping.y(0.0), f.y0, f.y1);
  return picture;
}

// ---- The widget ----

namespace {

std::string formatValue(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.5g", v);
  return buffer;
}

std::string formatOptional(const std::optional<double>& value) {
  return value ? formatValue(*value) : std::string("undefined");
}

ImU32 colour(render::Rgb c, float alpha = 1.0f) {
  return IM_COL32(c[0], c[1], c[2], static_cast<int>(std::lround(alpha * 255.0f)));
}

ImVec2 at(float x, float y) {
  return ImVec2(x, y);
}

/// "t = 1   s = 2   κ = 3" as "t=1 s=2 κ=3".
std::string compactReadout(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    if (text.compare(i, 3, " = ") == 0) {
      out += '=';
      i += 3;
    } else if (text.compare(i, 3, "   ") == 0) {
      out += ' ';
      i += 3;
    } else {
      out += text[i++];
    }
  }
  return out;
}

}  // namespace

std::string plotReadout(const PlotSeries& series, core::SplineParam p, const PlotJoint* joint, PlotQuantity quantity) {
  std::string text = "t = ";
  text += formatValue(series.abscissa(PlotAxis::T, p));
  text += "   s = ";
  text += formatValue(series.abscissa(PlotAxis::ArcLength, p));
  const bool speed = quantity == PlotQuantity::Speed;
  const char* name = speed ? "|x\u2032" : "\u03ba";
  const char* close = speed ? "|" : "";
  if (joint) {
    text += "   ";
    text += name;
    text += "\u207b";
    text += close;
    text += " = ";
    text += formatOptional(joint->valueBefore(quantity));
    text += "   ";
    text += name;
    text += "\u207a";
    text += close;
    text += " = ";
    text += formatOptional(joint->valueAfter(quantity));
    if (speed) {
      // |x'+| / |x'-|, as core::JointReport::speedRatio: undefined where |x'-| is 0.
      const std::optional<double>& a = joint->speedBefore;
      const std::optional<double>& b = joint->speedAfter;
      std::optional<double> ratio;
      if (a && b && *a > 0.0 && std::isfinite(*b / *a)) ratio = *b / *a;
      text += "   ratio = ";
      text += formatOptional(ratio);
    }
    const std::string label = continuityLabel(*joint);
    if (!label.empty()) {
      text += "   ";
      text += label;
    }
  } else {
    text += "   ";
    text += name;
    text += close;
    text += " = ";
    text += formatOptional(series.value(quantity, p));
  }
  return text;
}

PlotResult drawCurvaturePlot(const char* id, const PlotSeries& series, PlotState& state, const PlotInput& input,
                             float width, float height) {
  PlotResult result;
  const float scale = input.uiScale > 0.0f ? input.uiScale : 1.0f;
  const PlotColours& c = input.colours;
  width = std::max(width, 1.0f);
  height = std::max(height, 1.0f);
  ImGui::PushID(id);
  ImGui::BeginChild("##curvature plot", ImVec2(width, height), false,
                    ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);

  // The axis toggle and the readout take a line each when they leave the plot a few lines of its own.
  const float lineHeight = ImGui::GetTextLineHeightWithSpacing();
  std::optional<ImVec2> legendAt;
  const bool rows = height >= ImGui::GetFrameHeightWithSpacing() + 4.0f * lineHeight;
  if (rows) {
    ImGui::TextUnformatted(state.quantity == PlotQuantity::Speed ? "|x\u2032| against" : "\u03ba against");
    ImGui::SameLine();
    int axis = state.axis == PlotAxis::T ? 0 : 1;
    bool toggled = ImGui::RadioButton("t", &axis, 0);
    ImGui::SameLine();
    toggled |= ImGui::RadioButton("arc length", &axis, 1);
    const PlotAxis chosen = axis == 0 ? PlotAxis::T : PlotAxis::ArcLength;
    result.axisChanged = toggled && chosen != state.axis;
    state.axis = chosen;
    // The legend goes on the rest of this line, drawn below once the pictures say what runs off the plot.
    ImGui::SameLine();
    legendAt = ImGui::GetCursorScreenPos();
    ImGui::NewLine();
  }

  // The plot: an invisible button takes the pointer.
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float areaHeight = std::max(1.0f, height - (origin.y - ImGui::GetWindowPos().y) - (rows ? lineHeight : 0.0f));
  ImGui::InvisibleButton("##plot area", ImVec2(width, areaHeight));
  const bool hovered = ImGui::IsItemHovered(), active = ImGui::IsItemActive();
  result.clicked = ImGui::IsItemActivated();

  const float font = ImGui::GetFontSize(), pad = 4.0f * scale;
  const PlotQuantity quantity = state.quantity;
  const bool hold = input.holdRange && state.lastRange && state.lastRangeCurve == series.curveId() &&
                    state.lastRangeQuantity == quantity;
  // A flat curve's stand-in range is left out (see PlotSeries::flat), unless every curve is flat.
  std::vector<KappaRange> ranges;
  if (!series.flat(quantity)) ranges.push_back(series.range(quantity));
  for (const PlotCurve& other : input.others)
    if (other.series && !other.series->empty() && !other.series->flat(quantity))
      ranges.push_back(other.series->range(quantity));
  if (ranges.empty()) ranges.push_back(series.range(quantity));
  const std::optional<KappaRange> followed =
      series.flat(quantity) ? std::nullopt : std::optional<KappaRange>(series.range(quantity));
  const KappaRange range = hold ? *state.lastRange : sharedRange(ranges, followed);
  state.lastRange = range;
  state.lastRangeCurve = series.curveId();
  state.lastRangeQuantity = quantity;
  PlotLayoutOptions options;
  options.jointSpacingPx *= scale;
  options.jointLineSpacingPx *= scale;
  options.xTickSpacingPx *= scale;
  options.yTickSpacingPx *= scale;
  // A (C, G) label's room: the widest one, "C²G²", and a gap on each side.
  const float labelWidth = ImGui::CalcTextSize("C\u00b2G\u00b2").x;
  options.jointLabelSpacingPx = labelWidth + 2.0f * pad;
  // Room for the labels only when the plot stays readable beside them.
  const bool labels = width >= 12.0f * font && areaHeight >= 5.0f * font;
  PlotFrame frame{origin.x + 1.0f, origin.y + 1.0f, origin.x + width - 1.0f, origin.y + areaHeight - 1.0f};
  if (labels) {
    frame.y0 = origin.y + 0.5f * font + pad;
    frame.y1 = origin.y + areaHeight - font - pad;
    frame.x1 = origin.x + width - pad;
    float widest = 0.0f;  // Of the value labels, which depend on the frame's height only.
    for (double v :
         niceTicks(range.lo, range.hi, std::max(1, static_cast<int>(frame.height() / options.yTickSpacingPx))))
      widest = std::max(widest, ImGui::CalcTextSize(formatValue(v).c_str()).x);
    frame.x0 = origin.x + widest + 2.0f * pad;
  }
  frame.x1 = std::max(frame.x1, frame.x0 + 1.0f);
  frame.y1 = std::max(frame.y1, frame.y0 + 1.0f);
  state.widthPx = std::max(1, static_cast<int>(frame.width()));
  PlotMapping mapping = plotMapping(series, state.axis, range, frame, quantity);
  // The abscissa spans every curve's domain.
  bool spanned = !series.empty();
  for (const PlotCurve& other : input.others) {
    if (!other.series || other.series->empty()) continue;
    const auto [d0, d1] = other.series->domain(state.axis);
    mapping.a0 = spanned ? std::min(mapping.a0, d0) : d0;
    mapping.a1 = spanned ? std::max(mapping.a1, d1) : d1;
    spanned = true;
  }
  if (!(mapping.a1 > mapping.a0)) mapping.a1 = mapping.a0 + 1.0;
  const PlotPicture picture = layoutPlot(series, mapping, options);
  std::vector<PlotPicture> pictures;  // Of input.others, in order (an empty one for an empty series).
  for (const PlotCurve& other : input.others)
    pictures.push_back(other.series && !other.series->empty() ? layoutPlot(*other.series, mapping, options)
                                                              : PlotPicture{});

  // The cursor: where the pointer is over the plot (snapped to a joint nearby), else the canvas's marker.
  std::optional<core::SplineParam> cursor;
  const PlotJoint* cursorJoint = nullptr;
  float cursorX = 0.0f;
  if ((hovered || active) && !series.empty()) {
    const float mx = std::clamp(ImGui::GetIO().MousePos.x, frame.x0, frame.x1);
    const PlotJointMark* nearest = nullptr;
    for (const PlotJointMark& mark : picture.joints)
      if (std::abs(mark.x - mx) <= pad && (!nearest || std::abs(mark.x - mx) < std::abs(nearest->x - mx)))
        nearest = &mark;
    if (nearest) {
      cursorJoint = &series.joints()[nearest->joint];
      cursorX = nearest->x;
      // The closing joint's second mark is at the start of the series' domain.
      const bool start = cursorJoint->closing && nearest == &picture.joints.back();
      cursor = series.locate(state.axis, start ? series.domain(state.axis).first : cursorJoint->abscissa(state.axis));
    } else {
      cursorX = mx;
      cursor = series.locate(state.axis, mapping.abscissaAt(mx));
    }
    result.hovered = cursor;
  } else if (input.marker && !series.empty()) {
    cursor = input.marker;
    cursorX = clampTo(mapping.x(series.abscissa(state.axis, *cursor)), frame.x0, frame.x1);
  }

  ImDrawList& list = *ImGui::GetWindowDrawList();
  const float thin = std::max(1.0f, scale), thick = 2.0f * scale;
  list.AddRectFilled(at(frame.x0, frame.y0), at(frame.x1, frame.y1), colour(c.background));
  list.PushClipRect(at(frame.x0, frame.y0), at(frame.x1, frame.y1), true);
  for (const PlotTick& t : picture.yTicks) list.AddLine(at(frame.x0, t.at), at(frame.x1, t.at), colour(c.grid), thin);
  for (const PlotTick& t : picture.xTicks) list.AddLine(at(t.at, frame.y0), at(t.at, frame.y1), colour(c.grid), thin);
  if (picture.zeroY) list.AddLine(at(frame.x0, *picture.zeroY), at(frame.x1, *picture.zeroY), colour(c.zero), thin);
  const float marker = 3.5f * scale;  // A joint's marker: a small triangle on the bottom edge, pointing up.
  for (const PlotJointMark& m : picture.joints) {
    if (m.line) list.AddLine(at(m.x, frame.y0), at(m.x, frame.y1), colour(c.joint), thin);
    list.AddTriangleFilled(at(m.x - marker, frame.y1), at(m.x + marker, frame.y1), at(m.x, frame.y1 - 1.5f * marker),
                           colour(c.joint));
  }
  // The other curves' joints: small triangles of their colours on the top edge, pointing down.
  const float small = 3.0f * scale;
  for (std::size_t k = 0; k < pictures.size(); ++k)
    for (const PlotJointMark& m : pictures[k].joints)
      list.AddTriangleFilled(at(m.x - small, frame.y0), at(m.x, frame.y0 + 1.5f * small), at(m.x + small, frame.y0),
                             colour(input.others[k].colour));
  // The joints' (C, G) where they have room, at the top of their lines, inside the frame, under the polyline
  // (which may pass there) on a patch of the background that hides the grid; only on a plot tall enough to
  // leave the curve most of its height.
  if (frame.height() >= 3.0f * font && frame.width() >= labelWidth + 2.0f * pad) {
    for (const PlotJointMark& m : picture.joints) {
      if (!m.label) continue;
      const std::string text = continuityLabel(series.joints()[m.joint]);
      const ImVec2 size = ImGui::CalcTextSize(text.c_str());
      const float x =
          std::clamp(m.x - 0.5f * size.x, frame.x0 + 1.0f, std::max(frame.x0 + 1.0f, frame.x1 - 1.0f - size.x));
      const float y = frame.y0 + 1.0f;
      list.AddRectFilled(at(x - 1.0f, y), at(x + size.x + 1.0f, y + size.y), colour(c.background, 0.85f));
      list.AddText(at(x, y), colour(c.text), text.c_str());
    }
  }
  // The other curves thin, then the series on top, heavier when there are others; where one runs off the
  // plot, a bar of its colour along that edge.
  std::vector<ImVec2> points;
  auto polyline = [&](const PlotPicture& p, ImU32 stroke, float lineWidth) {
    for (std::size_t r = 0; r + 1 < p.runs.size(); ++r) {
      const int from = p.runs[r], to = p.runs[r + 1];
      if (to - from == 1) {
        list.AddCircleFilled(at(p.points[from].x, p.points[from].y), lineWidth, stroke);
        continue;
      }
      points.clear();
      for (int k = from; k < to; ++k) points.push_back(at(p.points[k].x, p.points[k].y));
      list.AddPolyline(points.data(), static_cast<int>(points.size()), stroke, ImDrawFlags_None, lineWidth);
    }
  };
  const float bar = 3.0f * scale, shortest = 4.0f * scale;
  auto clipped = [&](const PlotPicture& p, ImU32 stroke) {
    for (const auto& [spans, y] :
         {std::pair{&p.clippedAbove, frame.y0 + 0.5f * bar}, std::pair{&p.clippedBelow, frame.y1 - 0.5f * bar}}) {
      for (const PlotPicture::Span& span : *spans) {
        const float grow = std::max(0.0f, 0.5f * (shortest - (span.to - span.from)));
        list.AddLine(at(span.from - grow, y), at(span.to + grow, y), stroke, bar);
      }
    }
  };
  for (std::size_t k = 0; k < pictures.size(); ++k) {
    polyline(pictures[k], colour(input.others[k].colour), 1.5f * scale);
    clipped(pictures[k], colour(input.others[k].colour));
  }
  polyline(picture, colour(c.curve), input.others.empty() ? thick : 2.5f * scale);
  clipped(picture, colour(c.curve));
  const float dot = 2.5f * scale;
  for (const PlotJointMark& m : picture.joints) {
    if (!m.jump) continue;
    list.AddLine(at(m.x, m.yBefore), at(m.x, m.yAfter), colour(c.jump), thick);
    const PlotJoint& j = series.joints()[m.joint];
    for (const auto& [y, value] :
         {std::pair{m.yBefore, j.valueBefore(quantity)}, std::pair{m.yAfter, j.valueAfter(quantity)}}) {
      if (value)
        list.AddCircleFilled(at(m.x, y), dot, colour(c.jump));
      else
        list.AddCircle(at(m.x, y), dot, colour(c.jump), 0, thin);
    }
  }
  if (cursor) {
    list.AddLine(at(cursorX, frame.y0), at(cursorX, frame.y1), colour(c.cursor), thin);
    const std::optional<double> k = cursorJoint ? std::nullopt : series.value(quantity, *cursor);
    if (k) list.AddCircleFilled(at(cursorX, clampTo(mapping.y(*k), frame.y0, frame.y1)), dot, colour(c.cursor));
  }
  list.PopClipRect();
  list.AddRect(at(frame.x0, frame.y0), at(frame.x1, frame.y1), colour(c.frame), 0.0f, ImDrawFlags_None, thin);

  if (labels) {
    float right = -std::numeric_limits<float>::infinity();  // Of the last x label drawn: labels never overlap.
    for (const PlotTick& t : picture.xTicks) {
      const std::string text = formatValue(t.value);
      const float w = ImGui::CalcTextSize(text.c_str()).x,
                  x = std::clamp(t.at - 0.5f * w, origin.x, origin.x + width - w);
      if (x < right + pad) continue;
      list.AddText(at(x, frame.y1 + 0.5f * pad), colour(c.text), text.c_str());
      right = x + w;
    }
    for (const PlotTick& t : picture.yTicks) {
      const std::string text = formatValue(t.value);
      const float w = ImGui::CalcTextSize(text.c_str()).x;
      list.AddText(at(frame.x0 - pad - w, t.at - 0.5f * font), colour(c.text), text.c_str());
    }
  }
  if (legendAt && input.legend && !input.others.empty()) {
    // A swatch and a name for each curve, the series' first, while they fit on the line; an arrow after one
    // that runs off the plot above (↑), below (↓) or both (↕); "+N" for those left out.
    float x = legendAt->x + 2.0f * pad;
    const float right = origin.x + width - pad, swatch = 14.0f * scale, gap = 3.0f * pad;
    const float mid = legendAt->y + 0.5f * font + 0.5f * ImGui::GetStyle().FramePadding.y;
    std::size_t shown = 0;
    const std::size_t total = input.others.size() + 1;
    for (std::size_t k = 0; k < total; ++k) {
      const bool own = k == 0;
      const PlotPicture& p = own ? picture : pictures[k - 1];
      std::string text = own ? input.name : input.others[k - 1].name;
      const bool over = !p.clippedAbove.empty(), under = !p.clippedBelow.empty();
      if (over || under) text += over && under ? " \u2195" : over ? " \u2191" : " \u2193";
      const float w = swatch + pad + ImGui::CalcTextSize(text.c_str()).x;
      const float spare = k + 1 < total ? ImGui::CalcTextSize("+99").x + gap : 0.0f;
      if (x + w + spare > right) break;
      const ImU32 stroke = colour(own ? c.curve : input.others[k - 1].colour);
      list.AddLine(at(x, mid), at(x + swatch, mid), stroke, own ? 2.5f * scale : 1.5f * scale);
      list.AddText(at(x + swatch + pad, mid - 0.5f * font), colour(c.text), text.c_str());
      x += w + gap;
      ++shown;
    }
    if (shown < total) {
      std::string more = "+";
      more += std::to_string(total - shown);
      list.AddText(at(x, mid - 0.5f * font), colour(c.text), more.c_str());
    }
  }
  if (series.empty()) {
    const char* text = "no curve to plot";
    const ImVec2 size = ImGui::CalcTextSize(text);
    list.AddText(at(0.5f * (frame.x0 + frame.x1 - size.x), 0.5f * (frame.y0 + frame.y1 - size.y)), colour(c.text),
                 text);
  }

  // The readout, in a shorter form where the long one does not fit.
  if (rows && cursor) {
    std::string text = plotReadout(series, *cursor, cursorJoint, quantity);
    if (ImGui::CalcTextSize(text.c_str()).x > width) text = compactReadout(text);
    ImGui::TextUnformatted(text.c_str());
  } else if (rows) {
    ImGui::TextDisabled("point at the plot or the curve");
  }
  ImGui::EndChild();
  ImGui::PopID();
  return result;
}

}  // namespace continuum::app
