#include "core/kinematics.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include <glm/geometric.hpp>

namespace continuum::core {

namespace {

double cross(Vec2 a, Vec2 b) {
  return a.x * b.y - a.y * b.x;
}

}  // namespace

Kinematics kinematicsAt(const BezierSpline2& s, SplineParam p) {
  assert(p.segment >= 0 && p.segment < s.segmentCount());
  const Bezier2& b = s.segments[static_cast<std::size_t>(p.segment)];
  const double delta = s.delta(p.segment);
  Kinematics k;
  k.segment = p.segment;
  k.u = p.u;
  k.position = evaluate(b, p.u);
  k.velocity = derivative(b, p.u, 1) / delta;
  k.acceleration = derivative(b, p.u, 2) / (delta * delta);
  k.speed = glm::length(k.velocity);
  if (k.speed > 0.0) {
    const double kappa = cross(k.velocity, k.acceleration) / (k.speed * k.speed * k.speed);
    k.curvature = kappa;
    if (kappa != 0.0 && std::isfinite(kappa)) {
      const Vec2 tangent = k.velocity / k.speed;
      const Vec2 normal(-tangent.y, tangent.x);
      k.centre = k.position + normal / kappa;
      k.radius = 1.0 / std::abs(kappa);
    }
  }
  return k;
}

CursorKinematics cursorKinematics(const BezierSpline2& s, double t) {
  assert(s.segmentCount() > 0);
  const std::vector<double>& knots = s.knots;
  const int n = s.segmentCount();
  const double t0 = knots.front(), tn = knots.back();
  const double tolerance = kJointRelative * std::max({std::abs(t0), std::abs(tn), tn - t0});
  if (s.closed) {
    const double period = tn - t0;
    t = t0 + std::fmod(t - t0, period);
    if (t < t0) t += period;
    if (t >= tn) t = t0;
  } else {
    t = std::clamp(t, t0, tn);
  }

  CursorKinematics out;
  out.t = t;
  const auto joint = [&](int knot, int left, int right, double at) {
    out.atJoint = true;
    out.joint = knot;
    out.t = at;
    out.before = kinematicsAt(s, SplineParam{left, 1.0});
    out.after = kinematicsAt(s, SplineParam{right, 0.0});
  };
  // The segment [t_i, t_{i+1}) holding t, and the knot nearest to t.
  const int i =
      std::clamp(static_cast<int>(std::upper_bound(knots.begin(), knots.end(), t) - knots.begin()) - 1, 0, n - 1);
  const int nearest = (t - knots[i] <= knots[i + 1] - t) ? i : i + 1;
  if (std::abs(t - knots[nearest]) <= tolerance) {
    if (nearest > 0 && nearest < n) {
      joint(nearest, nearest - 1, nearest, knots[nearest]);
    } else if (s.closed) {
      joint(0, n - 1, 0, t0);
    } else {
      out.t = knots[nearest];
      out.before = out.after = kinematicsAt(s, SplineParam{nearest == 0 ? 0 : n - 1, nearest == 0 ? 0.0 : 1.0});
    }
  } else {
    out.before = out.after = kinematicsAt(s, SplineParam{i, (t - knots[i]) / s.delta(i)});
  }
  if (out.before.speed > 0.0) out.speedRatio = out.after.speed / out.before.speed;
  return out;
}

DeCasteljau deCasteljau(const Bezier2& b, double u) {
  DeCasteljau out;
  out.levels.reserve(b.p.size());
  out.levels.push_back(b.p);
  while (out.levels.back().size() > 1) {
    const std::vector<Vec2>& above = out.levels.back();
    std::vector<Vec2> level(above.size() - 1);
    for (std::size_t k = 0; k < level.size(); ++k) level[k] = (1.0 - u) * above[k] + u * above[k + 1];
    out.levels.push_back(std::move(level));
  }
  return out;
}

std::vector<Vec2> hodographPolygon(const BezierSpline2& s, int segment) {
  assert(segment >= 0 && segment < s.segmentCount());
  const std::vector<Vec2>& p = s.segments[static_cast<std::size_t>(segment)].p;
  const double d = static_cast<double>(p.size()) - 1.0, delta = s.delta(segment);
  std::vector<Vec2> out;
  out.reserve(p.size() - 1);
  for (std::size_t k = 0; k + 1 < p.size(); ++k) out.push_back(d * (p[k + 1] - p[k]) / delta);
  return out;
}

double signedArea(Vec2 a, Vec2 b, Vec2 c) {
  return 0.5 * cross(b - a, c - a);
}

std::optional<JointConstruction> jointConstruction(const Curve& c, std::size_t knot) {
  const std::size_t n = c.knots.size();
  if (knot >= n || n < 2) return std::nullopt;
  if (!c.closed && (knot == 0 || knot + 1 == n)) return std::nullopt;
  if (c.closed && n < 3) return std::nullopt;
  const Knot& k = c.knots[knot];
  const Knot& prev = c.knots[knot == 0 ? n - 1 : knot - 1];
  const Knot& next = c.knots[knot + 1 == n ? 0 : knot + 1];

  JointConstruction j;
  j.knot = knot;
  j.k = k.p;
  j.before1 = prev.out;
  j.before2 = k.in;
  j.after1 = k.out;
  j.after2 = next.in;
  // The closing segment runs over [t_{n-1}, t_close] (t_close stands for knot 0 reached again).
  j.deltaBefore = knot == 0 ? c.tClose - prev.t : k.t - prev.t;
  j.deltaAfter = knot + 1 == n ? c.tClose - k.t : next.t - k.t;
  j.handleBefore = glm::length(j.k - j.before2);
  j.handleAfter = glm::length(j.after1 - j.k);
  j.intervalRatio = j.deltaBefore / j.deltaAfter;
  if (j.handleAfter > 0.0) j.lengthRatio = j.handleBefore / j.handleAfter;
  j.dBefore = j.before2 + (j.deltaAfter / j.deltaBefore) * (j.before2 - j.before1);
  j.dAfter = j.after1 - (j.deltaBefore / j.deltaAfter) * (j.after2 - j.after1);
  j.dGap = glm::length(j.dBefore - j.dAfter);
  j.areaBefore = signedArea(j.before1, j.before2, j.k);
  j.areaAfter = signedArea(j.k, j.after1, j.after2);
  if (j.areaAfter != 0.0) j.areaRatio = j.areaBefore / j.areaAfter;
  if (j.handleAfter > 0.0) j.cubeRatio = std::pow(j.handleBefore / j.handleAfter, 3.0);
  return j;
}

}  // namespace continuum::core
