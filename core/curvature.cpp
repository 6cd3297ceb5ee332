#include "core/curvature.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/tolerances.hpp"

namespace continuum::core {
namespace {

double signedCross(const Vec2& a, const Vec2& b) {
  return a.x * b.y - a.y * b.x;
}

template <int D>
double maxNorm(const Bezier<D>& b) {
  double m = 0.0;
  for (const auto& p : b.p) m = std::max(m, glm::length(p));
  return m;
}

/// Keeps the roots where f changes sign (odd multiplicity), dropping touching roots of even multiplicity.
std::vector<double> signChanges(const Bernstein& f, const std::vector<double>& candidates) {
  std::vector<double> out;
  for (double r : candidates) {
    const double delta = 1e-7;
    const double a = evaluate(f, std::max(0.0, r - delta)), b = evaluate(f, std::min(1.0, r + delta));
    if ((a < 0 && b > 0) || (a > 0 && b < 0)) out.push_back(r);
  }
  return out;
}

/// One segment's point, velocity and acceleration at many parameters: the two hodographs are formed once
/// and each is evaluated by de Casteljau, in the same operations as evaluate() and derivative() (so the
/// same bits) without their per-call copies; the speed floor is computed once too. The one place of the
/// curvature formulas (curvature() and curvatureVector() use it for a single u). A comb samples every
/// segment density + 1 times, twice (auto scale, then teeth).
template <int D>
class SegmentJet {
 public:
  explicit SegmentJet(const Bezier<D>& b)
      : b_(b), n_(b.p.size()), floor_(kCoincidentRelative * controlBounds(b).extent()) {
    if (n_ > kMax) return;  // Larger degrees go through evaluate() and derivative().
    std::copy(b.p.begin(), b.p.end(), p_.begin());
    std::copy(p_.begin(), p_.begin() + n_, v_.begin());
    if (n_ >= 2) hodographInPlace(std::span<Vec<D>>(v_).first(n_));
    std::copy(v_.begin(), v_.begin() + n_, a_.begin());
    if (n_ >= 3) hodographInPlace(std::span<Vec<D>>(a_).first(n_ - 1));
  }

  Vec<D> point(double u) const { return n_ > kMax ? evaluate(b_, u) : casteljau(p_, n_, u); }
  Vec<D> velocity(double u) const {
    if (n_ > kMax) return derivative(b_, u, 1);
    return n_ >= 2 ? casteljau(v_, n_ - 1, u) : Vec<D>(0.0);
  }
  Vec<D> acceleration(double u) const {
    if (n_ > kMax) return derivative(b_, u, 2);
    return n_ >= 3 ? casteljau(a_, n_ - 2, u) : Vec<D>(0.0);
  }
  /// curvature(b, u), signed in 2D.
  std::optional<double> curvature(double u) const {
    const Vec<D> v = velocity(u), a = acceleration(u);
    const double speed = glm::length(v);
    if (speed <= floor_ || speed == 0.0) return std::nullopt;
    if constexpr (D == 2) {
      return signedCross(v, a) / (speed * speed * speed);
    } else {
      return glm::length(glm::cross(v, a)) / (speed * speed * speed);
    }
  }
  /// curvatureVector(b, u).
  std::optional<Vec<D>> curvatureVector(double u) const {
    const Vec<D> v = velocity(u), a = acceleration(u);
    const double vv = glm::dot(v, v);
    if (std::sqrt(vv) <= floor_ || vv == 0.0) return std::nullopt;
    return (a - (glm::dot(a, v) / vv) * v) / vv;
  }

 private:
  static constexpr std::size_t kMax = kStackPoints;
  using Points = StackPoints<D>;

  static Vec<D> casteljau(Points points, std::size_t m, double u) {
    return casteljauInPlace(std::span<Vec<D>>(points).first(m), u);
  }

  const Bezier<D>& b_;
  std::size_t n_;
  double floor_;
  Points p_, v_, a_;
};

/// A u at which the curvature of the jet's segment is defined, as close to `u` as kRetractedEndInset allows.
template <int D>
double definedParameter(const SegmentJet<D>& jet, double u) {
  if (jet.curvature(u)) return u;
  if (u < 0.5) return kRetractedEndInset;
  return 1.0 - kRetractedEndInset;
}

template <int D>
struct SegmentLengths {
  std::vector<double> cumulative;  // cumulative[i] = arc length up to the start of segment i.
  double tolerance = 0.0;
};

template <int D>
SegmentLengths<D> segmentLengths(const BezierSpline<D>& s) {
  SegmentLengths<D> r;
  r.tolerance = 1e-12 * std::max(controlBounds(s).extent(), 1e-300);
  r.cumulative.push_back(0.0);
  for (const auto& seg : s.segments) r.cumulative.push_back(r.cumulative.back() + arcLength(seg, r.tolerance));
  return r;
}

template <int D>
CurvatureSample<D> sampleAt(const BezierSpline<D>& s, int segment, double u, double arc) {
  const auto& seg = s.segments[segment];
  CurvatureSample<D> c;
  c.segment = segment;
  c.u = u;
  c.t = globalParameter(s, SplineParam{segment, u});
  c.arcLength = arc;
  c.kappa = curvature(seg, u).value_or(0.0);
  c.point = evaluate(seg, u);
  return c;
}

}  // namespace

template <int D>
std::optional<double> curvature(const Bezier<D>& b, double u) {
  return SegmentJet<D>(b).curvature(u);
}

template <int D>
std::optional<Vec<D>> curvatureVector(const Bezier<D>& b, double u) {
  return SegmentJet<D>(b).curvatureVector(u);
}

template <int D>
std::vector<CurvatureSample<D>> sampleCurvatureUniform(const BezierSpline<D>& s, int perSegment) {
  assert(perSegment >= 1);
  const SegmentLengths<D> lengths = segmentLengths(s);
  std::vector<CurvatureSample<D>> out;
  out.reserve(s.segments.size() * (perSegment + 1));
  for (int i = 0; i < s.segmentCount(); ++i) {
    const auto& seg = s.segments[i];
    const SegmentJet<D> jet(seg);
    for (int j = 0; j <= perSegment; ++j) {
      const double u = definedParameter(jet, static_cast<double>(j) / perSegment);
      const double arc = lengths.cumulative[i] + (u > 0.0 ? arcLength(seg, lengths.tolerance, 0.0, u) : 0.0);
      out.push_back(sampleAt(s, i, u, arc));
    }
  }
  return out;
}

template <int D>
std::vector<CurvatureSample<D>> sampleCurvatureByArcLength(const BezierSpline<D>& s, int count) {
  assert(count >= 2);
  const SegmentLengths<D> lengths = segmentLengths(s);
  const double total = lengths.cumulative.back();
  std::vector<CurvatureSample<D>> out;
  out.reserve(count);
  int segment = 0;
  for (int k = 0; k < count; ++k) {
    const double target = total * k / (count - 1);
    while (segment + 1 < s.segmentCount() && lengths.cumulative[segment + 1] < target) ++segment;
    const auto& seg = s.segments[segment];
    const double local = target - lengths.cumulative[segment];
    const double segLength = lengths.cumulative[segment + 1] - lengths.cumulative[segment];
    const double u = parameterAtArcLength(seg, local, segLength, lengths.tolerance);
    CurvatureSample<D> c = sampleAt(s, segment, definedParameter(SegmentJet<D>(seg), u), target);
    out.push_back(c);
  }
  return out;
}

template <int D>
double parameterAtArcLength(const Bezier<D>& b, double length, double total, double tolerance) {
  if (!(total > 0.0) || length <= 0.0) return 0.0;
  if (length >= total) return 1.0;
  // The bracket [lo, hi] always holds the answer; a Newton step that leaves it bisects instead.
  double lo = 0.0, hi = 1.0, u = length / total;
  for (int it = 0; it < 60; ++it) {
    const double f = arcLength(b, tolerance, 0.0, std::max(u, 1e-300)) - length;
    if (std::abs(f) <= tolerance) break;
    if (f > 0)
      hi = u;
    else
      lo = u;
    const double speed = glm::length(derivative(b, u, 1));
    double next = speed > 0 ? u - f / speed : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    u = next;
  }
  return std::clamp(u, 0.0, 1.0);
}

namespace {

/// The curvature at the comb's tooth j of the jet's segment (the parameter moved inside where it is
/// undefined at an end), 0 where still undefined: definedParameter and curvature in one.
template <int D>
double toothCurvature(const SegmentJet<D>& jet, int density, int j) {
  const double u = static_cast<double>(j) / density;
  if (const auto kappa = jet.curvature(u)) return *kappa;
  return jet.curvature(u < 0.5 ? kRetractedEndInset : 1.0 - kRetractedEndInset).value_or(0.0);
}

template <int D>
CombTooth<D> toothOf(const SegmentJet<D>& jet, double scale, int density, int j) {
  const double u = definedParameter(jet, static_cast<double>(j) / density);
  CombTooth<D> t;
  t.base = jet.point(u);
  t.tip = t.base - scale * jet.curvatureVector(u).value_or(Vec<D>(0.0));
  t.kappa = jet.curvature(u).value_or(0.0);
  return t;
}

}  // namespace

template <int D>
Comb<D> curvatureComb(const BezierSpline<D>& s, double scale, int density) {
  assert(density >= 1);
  Comb<D> comb;
  comb.base.reserve(s.segments.size() * (density + 1));
  comb.tip.reserve(s.segments.size() * (density + 1));
  for (int i = 0; i < s.segmentCount(); ++i) {
    const auto& seg = s.segments[i];
    const SegmentJet<D> jet(seg);
    comb.segmentStart.push_back(static_cast<int>(comb.base.size()));
    for (int j = 0; j <= density; ++j) {
      const double u = definedParameter(jet, static_cast<double>(j) / density);
      const Vec<D> x = jet.point(u);
      const Vec<D> k = jet.curvatureVector(u).value_or(Vec<D>(0.0));
      comb.base.push_back(x);
      comb.tip.push_back(x - scale * k);
    }
    if (i > 0) comb.jointTicks.push_back(seg.p.front());
  }
  comb.segmentStart.push_back(static_cast<int>(comb.base.size()));
  if (s.closed) comb.jointTicks.insert(comb.jointTicks.begin(), s.segments.front().p.front());
  return comb;
}

double autoCombScaleOf(double controlExtent, double maxKappa, double fraction) {
  if (maxKappa <= 0.0) return fraction * controlExtent * controlExtent;
  return fraction * controlExtent / maxKappa;
}

template <int D>
double autoCombScale(const BezierSpline<D>& s, int density, double fraction) {
  double maxKappa = 0.0;  // At the comb's own teeth (no arc lengths needed).
  for (const auto& seg : s.segments) {
    const SegmentJet<D> jet(seg);
    for (int j = 0; j <= density; ++j) maxKappa = std::max(maxKappa, std::abs(toothCurvature(jet, density, j)));
  }
  return autoCombScaleOf(controlBounds(s).extent(), maxKappa, fraction);
}

template <int D>
void appendCombTeeth(const Bezier<D>& segment, double scale, int density, std::vector<CombTooth<D>>& out) {
  assert(density >= 1);
  const SegmentJet<D> jet(segment);
  for (int j = 0; j <= density; ++j) out.push_back(toothOf(jet, scale, density, j));
}

template <int D>
CombTooth<D> combTooth(const Bezier<D>& segment, double scale, int density, int j) {
  assert(density >= 1 && j >= 0 && j <= density);
  return toothOf(SegmentJet<D>(segment), scale, density, j);
}

template <int D>
ToothCurvatures combToothCurvatures(const Bezier<D>& segment, int density) {
  assert(density >= 1);
  const SegmentJet<D> jet(segment);
  ToothCurvatures c;
  c.first = c.min = c.max = toothCurvature(jet, density, 0);
  for (int j = 1; j <= density; ++j) {
    const double kappa = toothCurvature(jet, density, j);
    if (kappa < c.min) {
      c.min = kappa;
      c.argMin = j;
    }
    if (kappa > c.max) {
      c.max = kappa;
      c.argMax = j;
    }
    c.last = kappa;
  }
  return c;
}

std::vector<double> inflections(const Bezier<2>& b) {
  if (b.degree() < 3) return {};  // x' x x'' is constant for a quadratic, zero for a line.
  const Bezier<2> v = hodograph(b), a = hodograph(v);
  const Bernstein cross =
      addScaled(multiply(coordinate(v, 0), coordinate(a, 1)), -1.0, multiply(coordinate(v, 1), coordinate(a, 0)));
  // Rounding of x' x x'' is about 1e-16 |x'| |x''|; anything within 1e-12 of that scale is zero (a
  // straight segment has no inflections).
  const double zero = 1e-12 * maxNorm(v) * maxNorm(a);
  return signChanges(cross, roots(cross, zero));
}

template <int D>
std::vector<double> curvatureExtrema(const Bezier<D>& b) {
  if (b.degree() < 2) return {};
  const Bezier<D> v = hodograph(b), a = hodograph(v), j = hodograph(a);
  const double vmax = maxNorm(v), amax = maxNorm(a), jmax = maxNorm(j);
  const Bernstein vv = dot(v, v), va = dot(v, a);
  Bernstein numerator;
  if constexpr (D == 2) {
    // d kappa / du = (c' vv - 3 c va) / |v|^5 with c = v x a.
    const Bernstein c =
        addScaled(multiply(coordinate(v, 0), coordinate(a, 1)), -1.0, multiply(coordinate(v, 1), coordinate(a, 0)));
    numerator = addScaled(multiply(derivative(c), vv), -3.0, multiply(c, va));
  } else {
    // d kappa^2 / du = (ww' vv - 3 ww vv') / |v|^8 with w = v x a, vv' = 2 v.a.
    Bernstein ww{{0.0}};
    for (int k = 0; k < 3; ++k) {
      const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
      const Bernstein wk = addScaled(multiply(coordinate(v, k1), coordinate(a, k2)), -1.0,
                                     multiply(coordinate(v, k2), coordinate(a, k1)));
      ww = addScaled(ww, 1.0, multiply(wk, wk));
    }
    numerator = addScaled(multiply(derivative(ww), vv), -6.0, multiply(ww, va));
  }
  // A bound on the magnitude of the terms of the numerator; below 1e-11 of it the numerator is rounding
  // (a circle-like arc or a straight segment has no meaningful extrema).
  double bound = vmax * vmax * (vmax * jmax + amax * amax) + 3.0 * vmax * vmax * amax * amax;
  if constexpr (D == 3) bound *= 2.0 * vmax * amax;
  return signChanges(numerator, roots(numerator, 1e-11 * bound));
}

#define CONTINUUM_INSTANTIATE_CURVATURE(D)                                                          \
  template std::optional<double> curvature(const Bezier<D>&, double);                               \
  template std::optional<Vec<D>> curvatureVector(const Bezier<D>&, double);                         \
  template std::vector<CurvatureSample<D>> sampleCurvatureUniform(const BezierSpline<D>&, int);     \
  template std::vector<CurvatureSample<D>> sampleCurvatureByArcLength(const BezierSpline<D>&, int); \
  template double parameterAtArcLength(const Bezier<D>&, double, double, double);                   \
  template Comb<D> curvatureComb(const BezierSpline<D>&, double, int);                              \
  template double autoCombScale(const BezierSpline<D>&, int, double);                               \
  template void appendCombTeeth(const Bezier<D>&, double, int, std::vector<CombTooth<D>>&);         \
  template CombTooth<D> combTooth(const Bezier<D>&, double, int, int);                              \
  template ToothCurvatures combToothCurvatures(const Bezier<D>&, int);                              \
  template std::vector<double> curvatureExtrema(const Bezier<D>&);

CONTINUUM_INSTANTIATE_CURVATURE(2)
CONTINUUM_INSTANTIATE_CURVATURE(3)

}  // namespace continuum::core
