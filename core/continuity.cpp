#include "core/continuity.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace continuum::core {
namespace {

double crossNorm(const Vec2& a, const Vec2& b) { return std::abs(a.x * b.y - a.y * b.x); }
double crossNorm(const Vec3& a, const Vec3& b) { return glm::length(glm::cross(a, b)); }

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
  Box<D> box = controlBounds(left);
  box.add(controlBounds(right));
  const double extent = box.extent();
  const double h = std::sqrt(dtLeft * dtRight);

  Vec<D> minus[3], plus[3];
  for (int k = 0; k < 3; ++k) {
    minus[k] = derivative(left, 1.0, k) / std::pow(dtLeft, k);
    plus[k] = derivative(right, 0.0, k) / std::pow(dtRight, k);
  }
  auto orderHolds = [&](int k) {
    const double jump = glm::length(plus[k] - minus[k]);
    const double floor = std::max({glm::length(minus[k]), glm::length(plus[k]), extent / std::pow(h, k)});
    return jump <= tolerance * floor;
  };

  JointReport r;
  r.positionGap = glm::length(plus[0] - minus[0]);
  r.C = -1;
  for (int k = 0; k <= 2 && orderHolds(k); ++k) r.C = k;

  const bool retractedLeft = retractedAt(left, true), retractedRight = retractedAt(right, false);
  r.retracted = retractedLeft || retractedRight;
  const auto tangentLeft = endTangent(left, true), tangentRight = endTangent(right, false);
  if (tangentLeft && tangentRight)
    r.tangentAngle = std::atan2(crossNorm(*tangentLeft, *tangentRight), glm::dot(*tangentLeft, *tangentRight));
  const double speedLeft = glm::length(minus[1]);
  if (!retractedLeft && speedLeft > 0.0) r.speedRatio = glm::length(plus[1]) / speedLeft;
  if (!r.retracted) {
    const Vec<D> kMinus = curvatureVectorOf(minus[1], minus[2]), kPlus = curvatureVectorOf(plus[1], plus[2]);
    r.curvatureJump = glm::length(kPlus - kMinus);
    const double floor = std::max({glm::length(kMinus), glm::length(kPlus), extent > 0 ? 1.0 / extent : 0.0});
    const bool g1 = r.tangentAngle && *r.tangentAngle <= tolerance;
    r.G = r.C < 0 ? -1 : (g1 ? (*r.curvatureJump <= tolerance * floor ? 2 : 1) : 0);
    // C^r with non-zero velocity implies G^r (MATH.md §1); the tolerances above are scaled differently, so
    // keep the implication exact rather than let rounding near the floors contradict it.
    if (r.C >= 1) r.G = std::max(r.G, r.C);
  } else {
    // At a retracted handle the curvature is unbounded: at most G^1 (FORMAT.md).
    const bool g1 = r.tangentAngle && *r.tangentAngle <= tolerance;
    r.G = r.C < 0 ? -1 : (g1 ? 1 : 0);
  }
  return r;
}

template <int D>
std::vector<JointReport> classifyJoints(const BezierSpline<D>& s, double tolerance) {
  std::vector<JointReport> joints;
  const int n = s.segmentCount();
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

#define CONTINUUM_INSTANTIATE_CONTINUITY(D)                                                            \
  template JointReport classifyJoint(const Bezier<D>&, double, const Bezier<D>&, double, double);     \
  template std::vector<JointReport> classifyJoints(const BezierSpline<D>&, double);                   \
  template std::optional<Vec<D>> endTangent(const Bezier<D>&, bool);

CONTINUUM_INSTANTIATE_CONTINUITY(2)
CONTINUUM_INSTANTIATE_CONTINUITY(3)

}  // namespace continuum::core
