#include "core/incremental_spline.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "core/detail/velocity_system.hpp"
#include "core/parameterization.hpp"
#include "core/tolerances.hpp"

namespace continuum::core {

template <int D>
Result<IncrementalSpline<D>> IncrementalSpline<D>::create(std::vector<Vec<D>> points, Parameterization p,
                                                          EndSpec<D> start, EndSpec<D> end, bool closed) {
  auto delta = parameterIntervals<D>(points, p, closed);
  if (!delta) return delta.error();
  // interpolateCubicIntervals checks counts, finiteness and clamped tangents; solveFully below redoes the
  // solve into this object's own buffers.
  auto checked = interpolateCubicIntervals<D>(points, *delta, start, end, closed);
  if (!checked) return checked.error();
  IncrementalSpline s;
  s.param_ = p;
  s.start_ = start;
  s.end_ = end;
  s.closed_ = closed;
  s.delta_ = std::move(*delta);
  Box<D> box;
  for (const auto& q : points) box.add(q);
  s.extent_ = box.extent();
  s.k_ = std::move(points);
  s.b_.resize(3 * s.delta_.size() + 1);
  s.solveFully();
  return s;
}

template <int D>
void IncrementalSpline<D>::solveFully() {
  if (closed_) {
    detail::solveClosed<D>(k_, delta_, work_, b_.data());
  } else {
    detail::solveOpen<D>(k_, delta_, start_, end_, work_, b_.data());
  }
  m_ = work_.velocity;
}

template <int D>
std::vector<double> IncrementalSpline<D>::knots() const {
  std::vector<double> t(delta_.size() + 1, 0.0);
  for (size_t i = 0; i < delta_.size(); ++i) t[i + 1] = t[i] + delta_[i];
  return t;
}

template <int D>
void IncrementalSpline<D>::writeSegments(int first, int count) {
  const int n = segmentCount(), m = static_cast<int>(k_.size());
  for (int c = 0; c < count; ++c) {
    const int i = ((first + c) % n + n) % n;
    detail::writeSegment(b_.data(), i, k_[i], k_[(i + 1) % m], delta_[i], m_[i], m_[(i + 1) % m_.size()]);
  }
  b_[3 * n] = closed_ ? k_[0] : k_[n];
}

template <int D>
Result<typename IncrementalSpline<D>::Update> IncrementalSpline<D>::moveKnot(int j, const Vec<D>& p) {
  const int m = static_cast<int>(k_.size());
  const int n = segmentCount();
  assert(j >= 0 && j < m);
  for (int c = 0; c < D; ++c)
    if (!std::isfinite(p[c])) return Error{"knot " + std::to_string(j) + ": position is not finite"};

  // The intervals this move changes (indices of delta_, possibly wrapping when closed).
  int firstDelta = j, lastDelta = j - 1;  // Uniform: none.
  if (param_ == Parameterization::Chordal || param_ == Parameterization::Centripetal) {
    firstDelta = j - 1;
    lastDelta = j;
  } else if (param_ == Parameterization::Foley) {
    firstDelta = j - 2;
    lastDelta = j + 1;
  }
  auto validDelta = [&](int i) { return closed_ ? ((i % n) + n) % n : i; };
  auto inRange = [&](int i) { return closed_ || (i >= 0 && i < n); };

  const double extent = std::max(extent_, glm::length(p - k_[0]));
  if (param_ != Parameterization::Uniform) {
    const double eps = kFitCoincidentRelative * extent;
    for (int nb : {j - 1, j + 1}) {
      if (!closed_ && (nb < 0 || nb >= m)) continue;
      const int q = (nb + m) % m;
      if (q != j && glm::length(k_[q] - p) <= eps)
        return Error{"knots " + std::to_string(std::min(j, q)) + " and " + std::to_string(std::max(j, q)) +
                     " would coincide"};
    }
  }
  k_[j] = p;
  extent_ = extent;

  Update up;
  if (param_ == Parameterization::Affine) {
    auto t = parameterIntervals<D>(k_, param_, closed_);
    if (!t) return t.error();  // Unreachable after the checks above, kept for safety.
    delta_ = std::move(*t);
    solveFully();
    up.full = true;
    up.segmentCount = n;
    up.rows = static_cast<int>(m_.size());
    return up;
  }
  for (int i = firstDelta; i <= lastDelta; ++i)
    if (inRange(i)) delta_[validDelta(i)] = parameterInterval<D>(k_, param_, closed_, validDelta(i));

  // Rows whose coefficients changed: j - 1 ... j + 1 for the moved knot, plus those of the changed intervals.
  const int rowsLo = std::min(j - 1, firstDelta), rowsHi = std::max(j + 1, lastDelta + 1);
  const int unknowns = static_cast<int>(m_.size());
  const double tolerance = kIncrementalEdgeRelative * extent_;
  auto index = [&](int i) { return closed_ ? ((i % unknowns) + unknowns) % unknowns : i; };
  auto mAt = [&](int i) -> Vec<D>& { return m_[index(i)]; };
  auto row = [&](int i) {
    if (!closed_) return detail::openRow<D>(k_.data(), delta_.data(), n, start_, end_, i);
    const int c = index(i), cp = index(i - 1);
    return detail::interiorRow(k_[cp], k_[c], k_[index(i + 1)], delta_[cp], delta_[c]);
  };
  // The longer interval next to knot i: m_i moves the handles on both sides by Delta |dm| / 3.
  auto handleScale = [&](int i) {
    double d = 0.0;
    if (closed_ || i > 0) d = std::max(d, delta_[index(i - 1)]);
    if (closed_ || i < n) d = std::max(d, delta_[index(i)]);
    return d / 3.0;
  };

  // Solve windows of half-width w, 2w, 4w, ... with the velocities outside held at their old values. The
  // difference between two successive windows bounds the error of the smaller one (the neglected change
  // decays monotonically beyond its edges), so when it is below the tolerance the larger one is accepted.
  int prevLo = 0, prevHi = -1;
  for (int w = 4;; w *= 2) {
    int lo = rowsLo - w, hi = rowsHi + w;
    const bool coversAll = closed_ ? hi - lo + 1 >= unknowns - 2 : (lo <= 0 && hi >= n);
    if (coversAll) {
      for (int i = prevLo; i <= prevHi; ++i) mAt(i) = saved_[i - prevLo];
      solveFully();
      up.full = true;
      up.firstSegment = 0;
      up.segmentCount = n;
      up.rows += unknowns;
      return up;
    }
    if (!closed_) {
      lo = std::max(lo, 0);
      hi = std::min(hi, n);
    }
    // Keep the previous window's solution, put back the old velocities, save them over the new window.
    previous_.assign(prevHi - prevLo + 1, Vec<D>(0.0));
    for (int i = prevLo; i <= prevHi; ++i) {
      previous_[i - prevLo] = mAt(i);
      mAt(i) = saved_[i - prevLo];
    }
    const int size = hi - lo + 1;
    saved_.resize(size);
    cp_.resize(size);
    dp_.resize(size);
    for (int i = lo; i <= hi; ++i) saved_[i - lo] = mAt(i);
    detail::thomasSweep<D>(row, mAt, lo, hi, cp_.data(), dp_.data());
    up.rows += size;
    if (prevHi >= prevLo) {
      // Compare over the whole new window: inside the previous window with its solution, outside it with the
      // old velocities (which the previous window held fixed). Long intervals near the new window's edges
      // turn small velocity changes into large handle motions, so every row is weighed by its handles.
      double change = 0.0;
      for (int i = lo; i <= hi; ++i) {
        const Vec<D>& before = i >= prevLo && i <= prevHi ? previous_[i - prevLo] : saved_[i - lo];
        change = std::max(change, glm::length(mAt(i) - before) * handleScale(i));
      }
      if (change <= tolerance) {
        up.firstSegment = closed_ ? lo - 1 : std::max(lo - 1, 0);
        const int last = closed_ ? hi : std::min(hi, n - 1);
        up.segmentCount = last - up.firstSegment + 1;
        writeSegments(up.firstSegment, up.segmentCount);
        if (closed_) up.firstSegment = ((up.firstSegment % n) + n) % n;
        return up;
      }
    }
    prevLo = lo;
    prevHi = hi;
  }
}

template class IncrementalSpline<2>;
template class IncrementalSpline<3>;

}  // namespace continuum::core
