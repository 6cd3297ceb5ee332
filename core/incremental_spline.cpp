#include "core/incremental_spline.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "core/detail/velocity_system.hpp"
#include "core/parameterization.hpp"
#include "core/tolerances.hpp"

namespace continuum::core {
namespace {

/// A cubic's handle stands Delta m / 3 from its knot (3 = the degree), so a velocity change dm moves the
/// handles next to it by Delta |dm| / 3.
constexpr double kDegree = 3.0;
/// Open curves: the change is carried outwards until it moves no handle by more than this times the
/// extent, below half a unit in the last place of coordinates of that size (2^-53 = 1.1e-16).
constexpr double kCarryRelative = 1e-16;
/// Open curves: within this many rows of an end the change is carried all the way to it, because an end row
/// (Bessel, not-a-knot) may amplify what reaches it, and so few rows cost less than bounding by how much.
constexpr int kCarriedToTheEnd = 16;
/// Open curves: an end row reads the knots and intervals up to this many rows in (three knots and two
/// intervals for Bessel and not-a-knot), so changed rows this close to an end change the end row too.
constexpr int kEndRowReach = 2;
/// Closed curves: the first window reaches this many rows beyond the changed ones on each side. Small, since
/// each retry doubles it: any width needed is reached in log2 steps, and a move that needs little stays cheap.
constexpr int kFirstWindowReach = 4;
/// Closed curves: a window leaving this few rows or fewer outside it is not tried; it would nearly wrap onto
/// itself (the rows next to its ends are held fixed), and the full solve costs about the same and is exact.
constexpr int kRowsOutsideAWindow = 2;

}  // namespace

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
  if (!closed_) {
    const int n = segmentCount();
    cF_.resize(n + 1);
    gF_.resize(n + 1);
    cB_.resize(n + 1);
    gB_.resize(n + 1);
    for (int i = 0; i <= n; ++i) forwardRow(i);
    for (int i = n; i >= 0; --i) backwardRow(i);
    fwdValid_ = n;
    bwdValid_ = 0;
    maxDelta_ = *std::max_element(delta_.begin(), delta_.end());
  }
}

template <int D>
void IncrementalSpline<D>::forwardRow(int i) {
  const detail::Row<D> r = detail::openRow<D>(k_.data(), delta_.data(), segmentCount(), start_, end_, i);
  const double inv = 1.0 / (r.diag - (i > 0 ? r.lower * cF_[i - 1] : 0.0));
  cF_[i] = r.upper * inv;
  gF_[i] = (r.rhs - (i > 0 ? r.lower * gF_[i - 1] : Vec<D>(0.0))) * inv;
}

template <int D>
void IncrementalSpline<D>::backwardRow(int i) {
  const int n = segmentCount();
  const detail::Row<D> r = detail::openRow<D>(k_.data(), delta_.data(), n, start_, end_, i);
  const double inv = 1.0 / (r.diag - (i < n ? r.upper * cB_[i + 1] : 0.0));
  cB_[i] = r.lower * inv;
  gB_[i] = (r.rhs - (i < n ? r.upper * gB_[i + 1] : Vec<D>(0.0))) * inv;
}

template <int D>
typename IncrementalSpline<D>::Update IncrementalSpline<D>::moveOpen(int lo, int hi) {
  const int n = segmentCount();
  Update up;
  // Bring the factors up to date next to the changed rows (work only when another knot moved last).
  for (int i = fwdValid_ + 1; i < lo; ++i, ++up.rows) forwardRow(i);
  for (int i = bwdValid_ - 1; i > hi; --i, ++up.rows) backwardRow(i);
  // Rows lo..hi, closed off by forward row lo - 1 and backward row hi + 1: exact, whatever lies outside.
  const int size = hi - lo + 1;
  cp_.resize(size);
  dp_.resize(size);
  for (int i = lo; i <= hi; ++i) {
    detail::Row<D> r = detail::openRow<D>(k_.data(), delta_.data(), n, start_, end_, i);
    if (i == lo && i > 0) {
      r.diag -= r.lower * cF_[i - 1];
      r.rhs -= r.lower * gF_[i - 1];
    }
    if (i == hi && i < n) {
      r.diag -= r.upper * cB_[i + 1];
      r.rhs -= r.upper * gB_[i + 1];
    }
    const int q = i - lo;
    const double lower = q > 0 ? r.lower : 0.0;
    const double inv = 1.0 / (r.diag - (q > 0 ? lower * cp_[q - 1] : 0.0));
    cp_[q] = i == hi ? 0.0 : r.upper * inv;
    dp_[q] = (r.rhs - (q > 0 ? lower * dp_[q - 1] : Vec<D>(0.0))) * inv;
  }
  m_[hi] = dp_[size - 1];
  for (int i = hi - 1; i >= lo; --i) m_[i] = dp_[i - lo] - cp_[i - lo] * m_[i + 1];
  up.rows += size;
  // The change travels outwards exactly as dm_i = -cF_i dm_{i+1} (below) and dm_i = -cB_i dm_{i-1} (above),
  // shrinking by more than 2 per interior row; carried until it moves no handle by more than kCarryRelative x
  // extent (within kCarriedToTheEnd rows of an end, to the end).
  // A change |dm| at a row bounds every later one, and moves a handle by at most maxDelta_ |dm| / 3.
  for (int i = lo - 1; i <= hi; ++i)
    if (i >= 0 && i < n) maxDelta_ = std::max(maxDelta_, delta_[i]);
  const double tolerance = kCarryRelative * extent_ / (maxDelta_ / kDegree);
  int first = std::max(lo - 1, 0), last = std::min(hi, n - 1);
  for (int i = lo - 1; i >= 0; --i, ++up.rows) {
    const Vec<D> v = gF_[i] - cF_[i] * m_[i + 1];
    const double change = glm::length(v - m_[i]);
    m_[i] = v;
    first = std::max(i - 1, 0);
    if (change <= tolerance && i > kCarriedToTheEnd) break;
  }
  for (int i = hi + 1; i <= n; ++i, ++up.rows) {
    const Vec<D> v = gB_[i] - cB_[i] * m_[i - 1];
    const double change = glm::length(v - m_[i]);
    m_[i] = v;
    last = std::min(i, n - 1);
    if (change <= tolerance && i < n - kCarriedToTheEnd) break;
  }
  fwdValid_ = lo - 1;  // Refreshed up to lo - 1; stale from lo on.
  bwdValid_ = hi + 1;
  up.firstSegment = first;
  up.segmentCount = last - first + 1;
  writeSegments(first, up.segmentCount);
  return up;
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
    // Every interval depends on every point.
    auto t = parameterIntervals<D>(k_, param_, closed_);
    if (!t) return t.error();  // Unreachable after the checks above, kept for safety.
    delta_ = std::move(*t);
  } else {
    const auto [rowsLo, rowsHi] = updateIntervals(j);
    // Three points with not-a-knot at both ends are the parabola, not a system to factor: solved outright.
    const bool parabola =
        n == 2 && start_.condition == EndCondition::NotAKnot && end_.condition == EndCondition::NotAKnot;
    if (!closed_ && !parabola) return moveOpen(std::max(rowsLo, 0), std::min(rowsHi, n));
    if (closed_ && moveClosed(rowsLo, rowsHi, up)) return up;
  }
  // The one full re-solve: every interval under the affine parameterization, the parabola, or a closed
  // curve whose window would wrap onto itself.
  solveFully();
  up.full = true;
  up.firstSegment = 0;
  up.segmentCount = n;
  up.rows += static_cast<int>(m_.size());
  return up;
}

template <int D>
std::pair<int, int> IncrementalSpline<D>::updateIntervals(int j) {
  const int n = segmentCount();
  // The intervals a move of knot j changes (indices of delta_, possibly wrapping when closed).
  int firstDelta = j, lastDelta = j - 1;  // Uniform: none.
  if (param_ == Parameterization::Chordal || param_ == Parameterization::Centripetal) {
    firstDelta = j - 1;
    lastDelta = j;
  } else if (param_ == Parameterization::Foley) {
    firstDelta = j - 2;
    lastDelta = j + 1;
  }
  const auto validDelta = [&](int i) { return closed_ ? ((i % n) + n) % n : i; };
  const auto inRange = [&](int i) { return closed_ || (i >= 0 && i < n); };
  for (int i = firstDelta; i <= lastDelta; ++i)
    if (inRange(i)) delta_[validDelta(i)] = parameterInterval<D>(k_, param_, closed_, validDelta(i));

  // Rows whose coefficients changed: j - 1 ... j + 1 for the moved knot, plus those of the changed intervals.
  int rowsLo = std::min(j - 1, firstDelta), rowsHi = std::max(j + 1, lastDelta + 1);
  // An open curve's end rows read three knots and two intervals (Bessel, not-a-knot).
  if (!closed_ && rowsLo <= kEndRowReach) rowsLo = 0;
  if (!closed_ && rowsHi >= n - kEndRowReach) rowsHi = n;
  return {rowsLo, rowsHi};
}

template <int D>
bool IncrementalSpline<D>::moveClosed(int rowsLo, int rowsHi, Update& up) {
  // Windows of rows around the knot, indices mod n, with the velocities outside held fixed.
  const int unknowns = static_cast<int>(m_.size());
  const double tolerance = kIncrementalEdgeRelative * extent_;
  auto index = [&](int i) { return ((i % unknowns) + unknowns) % unknowns; };
  auto mAt = [&](int i) -> Vec<D>& { return m_[index(i)]; };
  auto row = [&](int i) {
    const int c = index(i), cp = index(i - 1);
    return detail::interiorRow(k_[cp], k_[c], k_[index(i + 1)], delta_[cp], delta_[c]);
  };
  // The longer interval next to knot i: m_i moves the handles on both sides by Delta |dm| / 3.
  auto handleScale = [&](int i) { return std::max(delta_[index(i - 1)], delta_[index(i)]) / kDegree; };

  // Solve windows of reach w, 2w, 4w, ... with the velocities outside held at their old values. The
  // difference between two successive windows bounds the error of the smaller one (the neglected change
  // decays monotonically beyond its edges), so when it is below the tolerance the larger one is accepted.
  int prevLo = 0, prevHi = -1;
  for (int w = kFirstWindowReach;; w *= 2) {
    const int lo = rowsLo - w, hi = rowsHi + w;
    if (unknowns - (hi - lo + 1) <= kRowsOutsideAWindow) {
      for (int i = prevLo; i <= prevHi; ++i) mAt(i) = saved_[i - prevLo];  // The velocities as they were.
      return false;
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
        up.segmentCount = hi - lo + 2;  // Segments lo - 1 ... hi.
        writeSegments(lo - 1, up.segmentCount);
        up.firstSegment = index(lo - 1);
        return true;
      }
    }
    prevLo = lo;
    prevHi = hi;
  }
}

template class IncrementalSpline<2>;
template class IncrementalSpline<3>;

}  // namespace continuum::core
