#include "core/parameterization.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include <glm/geometric.hpp>
#include <glm/mat2x2.hpp>
#include <glm/mat3x3.hpp>

#include "core/tolerances.hpp"

namespace continuum::core {
namespace {

template <int D>
using Mat = glm::mat<D, D, double, glm::defaultp>;

/// Eigen-decomposition of a symmetric D x D matrix by cyclic Jacobi rotations (D <= 3, converges in a few
/// sweeps to rounding). Returns the pseudo-inverse with eigenvalues <= floor * max dropped.
template <int D>
Mat<D> pseudoInverse(Mat<D> a, double relativeFloor) {
  Mat<D> v(1.0);
  for (int sweep = 0; sweep < 50; ++sweep) {
    double off = 0.0;
    for (int p = 0; p < D; ++p)
      for (int q = p + 1; q < D; ++q) off += a[q][p] * a[q][p];
    if (off < 1e-300) break;
    for (int p = 0; p < D; ++p) {
      for (int q = p + 1; q < D; ++q) {
        const double apq = a[q][p];
        if (apq == 0.0) continue;
        const double theta = (a[q][q] - a[p][p]) / (2.0 * apq);
        const double t = (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        Mat<D> j(1.0);
        j[p][p] = c;
        j[q][q] = c;
        j[q][p] = s;   // column q, row p
        j[p][q] = -s;  // column p, row q
        a = glm::transpose(j) * a * j;
        v = v * j;
      }
    }
  }
  double lmax = 0.0;
  for (int i = 0; i < D; ++i) lmax = std::max(lmax, a[i][i]);
  Mat<D> inv(0.0);
  for (int i = 0; i < D; ++i) {
    const double l = a[i][i];
    if (l <= relativeFloor * lmax) continue;
    const Vec<D> e = v[i];  // Column i is the eigenvector.
    inv += (1.0 / l) * glm::outerProduct(e, e);
  }
  return inv;
}

/// Interior angle at b of the points a, b, c, in [0, pi].
template <int D>
double interiorAngle(const Vec<D>& a, const Vec<D>& b, const Vec<D>& c) {
  const Vec<D> u = a - b, w = c - b;
  const double nu = glm::length(u), nw = glm::length(w);
  const double cosine = std::clamp(glm::dot(u, w) / (nu * nw), -1.0, 1.0);
  return std::acos(cosine);
}

}  // namespace

template <int D>
double parameterInterval(std::span<const Vec<D>> points, Parameterization p, bool closed, int i) {
  const int m = static_cast<int>(points.size());
  const int n = closed ? m : m - 1;
  auto chord = [&](int j) { return glm::length(points[(j + 1) % m] - points[j]); };
  switch (p) {
    case Parameterization::Uniform:
      return 1.0;
    case Parameterization::Chordal:
      return chord(i);
    case Parameterization::Centripetal:
      return std::sqrt(chord(i));
    case Parameterization::Foley: {
      // alphaHat_j = min(pi - alpha_j, pi/2) at knot j; zero at open ends (MATH.md §6).
      auto alphaHat = [&](int j) {
        if (!closed && (j == 0 || j == m - 1)) return 0.0;
        const double alpha = interiorAngle(points[(j + m - 1) % m], points[j], points[(j + 1) % m]);
        return std::min(std::numbers::pi - alpha, std::numbers::pi / 2);
      };
      const double d = chord(i);
      double f = 1.0;
      if (closed || i > 0) {
        const double dPrev = chord((i + n - 1) % n);
        f += 1.5 * alphaHat(i) * dPrev / (dPrev + d);
      }
      if (closed || i + 1 < n) {
        const double dNext = chord((i + 1) % n);
        f += 1.5 * alphaHat((i + 1) % m) * dNext / (d + dNext);
      }
      return d * f;
    }
    case Parameterization::Affine:
      break;
  }
  assert(false && "the affine parameterization depends on every point: use parameterIntervals");
  return 0.0;
}

template <int D>
Result<std::vector<double>> parameterIntervals(std::span<const Vec<D>> points, Parameterization p, bool closed) {
  std::vector<double> delta;
  auto st = parameterIntervalsInto(points, p, closed, delta);
  if (!st) return st.error();
  return delta;
}

template <int D>
Status parameterIntervalsInto(std::span<const Vec<D>> points, Parameterization p, bool closed,
                              std::vector<double>& delta) {
  const int m = static_cast<int>(points.size());
  const int n = closed ? m : m - 1;  // Number of intervals.
  if (n < 1) return Error{"at least 2 points are needed"};
  auto next = [&](int i) { return (i + 1) % m; };
  auto coincidentError = [](int i, bool closing) {
    if (closing) return Error{"points " + std::to_string(i) + " and 0 coincide (a closed curve lists each knot once)"};
    return Error{"points " + std::to_string(i) + " and " + std::to_string(i + 1) + " coincide"};
  };
  if (p == Parameterization::Chordal || p == Parameterization::Centripetal) {
    // The hot path of large fits: chords, bounds and the shortest chord in one pass without modulo or calls;
    // the coincidence check afterwards (a second pass only on failure, for the first offending index).
    delta.resize(n);
    const bool root = p == Parameterization::Centripetal;
    Vec<D> lo = points[0], hi = points[0];
    double shortest = std::numeric_limits<double>::infinity();
    for (int i = 0; i + 1 < m; ++i) {
      const Vec<D> q = points[i + 1];
      const double d = glm::length(q - points[i]);
      shortest = std::min(shortest, d);
      lo = glm::min(lo, q);
      hi = glm::max(hi, q);
      delta[i] = d;
    }
    if (closed) {
      delta[n - 1] = glm::length(points[0] - points[m - 1]);
      shortest = std::min(shortest, delta[n - 1]);
    }
    const double eps = kFitCoincidentRelative * glm::length(hi - lo);
    if (!(shortest > eps))
      for (int i = 0; i < n; ++i)
        if (!(delta[i] > eps)) return coincidentError(i, closed && i == n - 1);
    if (root)
      for (double& d : delta) d = std::sqrt(d);
    return Ok{};
  }
  Box<D> box;
  for (const auto& q : points) box.add(q);
  const double eps = kFitCoincidentRelative * box.extent();
  if (p == Parameterization::Foley || p == Parameterization::Affine) {
    for (int i = 0; i < n; ++i)
      if (glm::length(points[next(i)] - points[i]) <= eps) return coincidentError(i, closed && i == n - 1);
  }
  delta.resize(n);
  if (p == Parameterization::Uniform) {
    std::fill(delta.begin(), delta.end(), 1.0);
    return Ok{};
  }
  if (p == Parameterization::Foley) {
    for (int i = 0; i < n; ++i) delta[i] = parameterInterval(points, p, closed, i);
    return Ok{};
  }
  Vec<D> mean(0.0);
  for (const auto& q : points) mean += q;
  mean /= static_cast<double>(m);
  Mat<D> cov(0.0);
  for (const auto& q : points) cov += glm::outerProduct(q - mean, q - mean);
  cov *= 1.0 / m;
  const Mat<D> metric = pseudoInverse<D>(cov, kAffineEigenFloor);
  double largest = 0.0;
  for (int i = 0; i < n; ++i) {
    const Vec<D> d = points[next(i)] - points[i];
    delta[i] = std::sqrt(std::max(0.0, glm::dot(d, metric * d)));
    largest = std::max(largest, delta[i]);
  }
  if (largest == 0.0) return Error{"all points coincide"};
  for (int i = 0; i < n; ++i)
    if (!(delta[i] > 1e-14 * largest))
      return Error{"points " + std::to_string(i) + " and " + std::to_string(next(i)) +
                   " coincide in the affine metric"};
  return Ok{};
}

template <int D>
Result<std::vector<double>> parameterize(std::span<const Vec<D>> points, Parameterization p, bool closed) {
  auto delta = parameterIntervals(points, p, closed);
  if (!delta) return delta.error();
  std::vector<double> t(delta->size() + 1);
  t[0] = 0.0;
  for (size_t i = 0; i < delta->size(); ++i) t[i + 1] = t[i] + (*delta)[i];
  return t;
}

template Status parameterIntervalsInto<2>(std::span<const Vec2>, Parameterization, bool, std::vector<double>&);
template Status parameterIntervalsInto<3>(std::span<const Vec3>, Parameterization, bool, std::vector<double>&);
template Result<std::vector<double>> parameterIntervals<2>(std::span<const Vec2>, Parameterization, bool);
template Result<std::vector<double>> parameterIntervals<3>(std::span<const Vec3>, Parameterization, bool);
template double parameterInterval<2>(std::span<const Vec2>, Parameterization, bool, int);
template double parameterInterval<3>(std::span<const Vec3>, Parameterization, bool, int);
template Result<std::vector<double>> parameterize<2>(std::span<const Vec2>, Parameterization, bool);
template Result<std::vector<double>> parameterize<3>(std::span<const Vec3>, Parameterization, bool);

}  // namespace continuum::core
