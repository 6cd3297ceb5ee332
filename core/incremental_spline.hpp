// An interpolating C² cubic spline kept up to date while its knots move one at a time (dragging in the
// editor, `bench drag`). The influence of one knot on the velocities decays geometrically along the curve
// (about x0.27 per segment for even spacing, more slowly for very uneven spacing), so a move touches only the
// rows near the knot, at a cost that does not grow with n:
// - Open curves keep the Thomas factors of the velocity system computed from the top (rows 0..i) and from the
//   bottom (rows i..n). A move changes rows j-1 ... j+1 (Foley: j-2 ... j+2); those are solved exactly against
//   the stored factors (which summarize everything outside), and the change is carried outwards through the
//   factors, one multiply-add per row, until it moves no handle by more than 1e-16 x extent. Factors made
//   stale by a move are refreshed lazily when a knot elsewhere moves next (work proportional to the distance).
// - Closed curves solve a window of rows around the knot with the velocities outside held fixed, doubling
//   the window until two successive windows agree to kIncrementalEdgeRelative of the extent.
// Either way the result equals a full re-solve to 1e-12 x extent (the tests see ~1e-16).
// Intervals Delta_i are stored, not knots t_i, so a move rewrites only the few Delta it changes; t comes
// from prefix sums on demand.
// Under the affine (Nielson) parameterization every Delta depends on every point: a move re-solves fully.
// Must never include GL, GLFW, glad or ImGui headers.
#pragma once

#include <span>
#include <utility>
#include <vector>

#include "core/interpolation.hpp"

namespace continuum::core {

/// Window criterion: two successive windows (half-widths w and 2w) must agree on every velocity to this times
/// the extent, measured in world units as the motion of the handles it sets (Delta |dm| / 3). Ten times below
/// the 1e-12 promise; the larger window's own error is smaller still (the influence decays geometrically).
inline constexpr double kIncrementalEdgeRelative = 1e-13;

template <int D>
class IncrementalSpline {
 public:
  /// What a move recomputed.
  struct Update {
    int firstSegment = 0;  ///< First segment whose Bezier points changed (closed: may wrap past the end).
    int segmentCount = 0;  ///< Number of segments rewritten, starting at firstSegment (mod n when closed).
    bool full = false;     ///< A full re-solve was done.
    int rows = 0;          ///< Rows of the velocity system solved (window size, summed over retries).
  };

  /// Fits `points` (full solve). Errors as parameterIntervals and interpolateCubic.
  static Result<IncrementalSpline> create(std::vector<Vec<D>> points, Parameterization p, EndSpec<D> start,
                                          EndSpec<D> end, bool closed);

  /// Moves knot j to p and brings the spline up to date. Refuses (and changes nothing) a position that makes
  /// consecutive knots coincide under a parameterization other than uniform, or a non-finite one.
  Result<Update> moveKnot(int j, const Vec<D>& p);

  int segmentCount() const { return static_cast<int>(delta_.size()); }
  std::span<const Vec<D>> knotPoints() const { return k_; }
  /// The 3n + 1 Bezier points (closed: the last equals the first).
  std::span<const Vec<D>> bezierPoints() const { return b_; }
  std::span<const double> intervals() const { return delta_; }
  /// t_0 = 0 and t_{i+1} = t_i + Delta_i (O(n)).
  std::vector<double> knots() const;
  bool closed() const { return closed_; }

 private:
  void solveFully();
  void writeSegments(int first, int count);
  /// Rewrites the intervals a move of knot j changed; returns the first and last rows of the velocity system
  /// whose coefficients changed (closed: may lie outside 0 ... n - 1, meant mod n).
  std::pair<int, int> updateIntervals(int j);
  /// Open curves: the move of rows lo..hi by the twisted factorization (see the top of this file).
  Update moveOpen(int lo, int hi);
  /// Closed curves: the move of rows rowsLo..rowsHi by growing windows (see the top of this file), counting
  /// the rows solved in up.rows. False, with the velocities as they were, when the window would wrap onto
  /// itself before two windows agreed: the caller solves fully.
  bool moveClosed(int rowsLo, int rowsHi, Update& up);
  void forwardRow(int i);
  void backwardRow(int i);

  std::vector<Vec<D>> k_, m_, b_;
  std::vector<double> delta_;
  Parameterization param_ = Parameterization::Chordal;
  EndSpec<D> start_, end_;
  bool closed_ = false;
  double extent_ = 0.0;
  InterpolationWorkspace<D> work_;
  std::vector<double> cp_;
  std::vector<Vec<D>> dp_, saved_, previous_;
  // Open curves: forward factors (m_i + cF_i m_{i+1} = gF_i, from rows 0..i), exact for rows <= fwdValid_,
  // and backward factors (cB_i m_{i-1} + m_i = gB_i, from rows i..n), exact for rows >= bwdValid_.
  std::vector<double> cF_, cB_;
  std::vector<Vec<D>> gF_, gB_;
  int fwdValid_ = -1, bwdValid_ = 0;
  double maxDelta_ = 0.0;  ///< An upper bound of every Delta_i (never lowered between full solves).
};

}  // namespace continuum::core
