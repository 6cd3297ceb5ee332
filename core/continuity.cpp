#include "core/continuity.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace continuum::core {
namespace {

double crossNorm(const Vec2& a, const Vec2& b) {
  return std::abs(a.x * b.y - a.y * b.x);
}
double crossNorm(const Vec3& a, const Vec3& b) {
  return glm::length(glm::cross(a, b));
}

/// Index of the first control point, counted from the given end, that does not coincide with that end
/// point (kCoincidentRelative of the curve's control extent); -1 when all coincide.
template <int D>
int firstDistinctFromEnd(const Bezier<D>& b, bool atEnd) {
  const double eps = kCoincidentRelative * controlBounds(b).extent();
  const int d = b.degree();
  const Vec<D>& end = atEnd ? b.p[d] : b.p[0];
  for (int step = 1; step <= d; ++step) {
    const int j = atEnd ? d - step : step;
    if (glm::length(b.p[j] - end) > eps) return j;
  }
  return -1;
}

template <int D>
bool retractedAt(const Bezier<D>& b, bool atEnd) {
  const int j = firstDistinctFromEnd(b, atEnd);
  return j != (atEnd ? b.degree() - 1 : 1);
}

/// Curvature vector from velocity v and acceleration a (v != 0).
template <int D>
Vec<D> curvatureVectorOf(const Vec<D>& v, const Vec<D>& a) {
  const double vv = glm::dot(v, v);
  return (a - (glm::dot(a, v) / vv) * v) / vv;
}

}  // namespace

template <int D>
std::optional<Vec<D>> endTangent(const Bezier<D>& b, bool atEnd) {
  const int j = firstDistinctFromEnd(b, atEnd);
  if (j < 0) return std::nullopt;
  return atEnd ? glm::normalize(b.p[b.degree()] - b.p[j]) : glm::normalize(b.p[j] - b.p[0]);
}

template <int D>
JointReport classifyJoint(const Bezier<D>& left, double dtLeft, const Bezier<D>& right, double dtRight,
                          double tolerance) {
  // Work in units where the control points are O(1) and the two intervals have geometric mean 1, so that
  // neither tiny nor huge coordinates or knot intervals overflow or underflow (x^(k) = y^(k) / Delta^k alone
  // would overflow for Delta = 1e-100). The tests of FORMAT.md are homogeneous in both scalings:
  // multiplying the C^k test by h^k gives |B_k - A_k| <= T max(|A_k|, |B_k|, S) with
  // A_k = y-^(k) (Delta+ / Delta-)^(k/2) and B_k = y+^(k) (Delta- / Delta+)^(k/2).
  double magnitude = 0.0;
  for (const auto* b : {&left, &right})
    for (const auto& p : b->p)
      for (int k = 0; k < D; ++k) magnitude = std::max(magnitude, std::abs(p[k]));
  // A power of two, so that scaling is exact.
  const double scale = magnitude > 0.0 ? std::exp2(std::round(std::log2(magnitude))) : 1.0;
  Bezier<D> l = left, r = right;
  for (auto& p : l.p) p /= scale;
  for (auto& p : r.p) p /= scale;
  Box<D> box = controlBounds(l);
  box.add(controlBounds(r));
  const double extent = box.extent();
  // (Delta+ / Delta-)^(1/2) as a quotient of square roots, finite for any two positive doubles (1e-300 and
  // 1e15 would overflow the quotient itself).
  const double ratio = std::sqrt(dtRight) / std::sqrt(dtLeft);

  Vec<D> minus[3], plus[3];  // y-^(k) and y+^(k): A_k = minus[k] ratio^k, B_k = plus[k] / ratio^k.
  for (int k = 0; k < 3; ++k) {
    minus[k] = derivative(l, 1.0, k);
    plus[k] = derivative(r, 0.0, k);
  }
  // The C^k test with both sides divided by max(ratio, 1/ratio)^k, so that with very uneven intervals the
  // larger side stays finite and the smaller one underflows harmlessly instead of overflowing to infinity
  // (inf <= T inf would pass).
  auto orderHolds = [&](int k) {
    const double up = std::pow(std::min(ratio, 1.0 / ratio), k);  // <= 1
    const Vec<D> a = ratio >= 1.0 ? minus[k] : minus[k] * (up * up);
    const Vec<D> b = ratio >= 1.0 ? plus[k] * (up * up) : plus[k];
    const double jump = glm::length(b - a);
    return std::isfinite(jump) && jump <= tolerance * std::max({glm::length(a), glm::length(b), extent * up});
  };

  JointReport report;
  report.positionGap = glm::length(plus[0] - minus[0]) * scale;
  report.C = -1;
  for (int k = 0; k <= 2 && orderHolds(k); ++k) report.C = k;

  const bool retractedLeft = retractedAt(l, true), retractedRight = retractedAt(r, false);
  report.retracted = retractedLeft || retractedRight;
  const auto tangentLeft = endTangent(l, true), tangentRight = endTangent(r, false);
  std::optional<double> angle;
  if (tangentLeft && tangentRight)
    angle = std::atan2(crossNorm(*tangentLeft, *tangentRight), glm::dot(*tangentLeft, *tangentRight));
  report.tangentAngle = angle;
  // |x'+| / |x'-| = (|y'+| / Delta+) / (|y'-| / Delta-); none where it is not a finite number.
  const double speedLeft = glm::length(minus[1]);
  if (!retractedLeft && speedLeft > 0.0) {
    const double speedRatio = glm::length(plus[1]) / speedLeft / (ratio * ratio);
    if (std::isfinite(speedRatio)) report.speedRatio = speedRatio;
  }
  // Curvature vectors from the u-derivatives (curvature does not depend on the parameterization); unbounded
  // at a retracted handle, so none there.
  double curvatureFloor = 0.0;
  if (!report.retracted) {
    const Vec<D> kMinus = curvatureVectorOf(derivative(l, 1.0, 1), derivative(l, 1.0, 2));
    const Vec<D> kPlus = curvatureVectorOf(derivative(r, 0.0, 1), derivative(r, 0.0, 2));
    report.curvatureJump = glm::length(kPlus - kMinus);
    curvatureFloor = std::max({glm::length(kMinus), glm::length(kPlus), extent > 0 ? 1.0 / extent : 0.0});
  }
  if (report.C < 0) {
    report.G = -1;
  } else {
    // C^r with non-zero velocity implies G^r (MATH.md §1). The G tests measure normalized quantities that
    // amplify rounding (a correct fit with very uneven spacing has relative curvature residuals of a few
    // 1e-8), so a joint that passes the C test is granted the looser tolerance sqrt(T) for the same order
    // of G; a real geometric break (a corner with tiny handles, a curvature jump hidden by the C floors)
    // lies far beyond it and is still reported.
    const double loose = std::sqrt(tolerance);
    const bool g1 = angle && (*angle <= tolerance || (report.C >= 1 && !report.retracted && *angle <= loose));
    report.G = g1 ? 1 : 0;
    if (g1 && report.curvatureJump) {
      const double jump = *report.curvatureJump;
      if (jump <= tolerance * curvatureFloor || (report.C >= 2 && jump <= loose * curvatureFloor)) report.G = 2;
    }
  }
  // The floors of the C test may accept tiny velocities at a corner (the orders are tested separately, and a
  // corner with 1e-10 handles at a right angle is C^1 by them), but never non-zero velocities that point away
  // from each other: a curve that turns back on itself (tangent angle beyond pi/2, up to the reversal at pi)
  // is not C^1 however short its handles. (Zero velocities, retracted handles, are equal: C^1 holds there.)
  if (report.C >= 1 && !report.retracted && angle && *angle > 0.5 * std::acos(-1.0)) report.C = 0;
  if (report.curvatureJump) *report.curvatureJump /= scale;
  return report;
}

template <int D>
std::vector<JointReport> classifyJoints(const BezierSpline<D>& s, double tolerance) {
  std::vector<JointReport> joints;
  const int n = s.segmentCount();
  joints.reserve(static_cast<std::size_t>(std::max(n, 1)));
  if (s.closed) {
    joints.push_back(classifyJoint(s.segments[n - 1], s.delta(n - 1), s.segments[0], s.delta(0), tolerance));
    joints.back().index = 0;
  }
  for (int j = 1; j < n; ++j) {
    joints.push_back(classifyJoint(s.segments[j - 1], s.delta(j - 1), s.segments[j], s.delta(j), tolerance));
    joints.back().index = j;
  }
  return joints;
}

#define CONTINUUM_INSTANTIATE_CONTINUITY(D)                                                       \
  template JointReport classifyJoint(const Bezier<D>&, double, const Bezier<D>&, double, double); \
  template std::vector<JointReport> classifyJoints(const BezierSpline<D>&, double);               \
  template std::optional<Vec<D>> endTangent(const Bezier<D>&, bool);

CONTINUUM_INSTANTIATE_CONTINUITY(2)
CONTINUUM_INSTANTIATE_CONTINUITY(3)

}  // namespace continuum::core
