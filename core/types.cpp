#include "core/types.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/tolerances.hpp"

namespace continuum::core {

template <int D>
void Box<D>::add(const Vec<D>& p) {
  for (int k = 0; k < D; ++k) {
    lo[k] = std::min(lo[k], p[k]);
    hi[k] = std::max(hi[k], p[k]);
  }
}

template <int D>
void Box<D>::add(const Box& b) {
  if (b.empty()) return;
  add(b.lo);
  add(b.hi);
}

template <int D>
double Box<D>::extent() const {
  return empty() ? 0.0 : glm::length(hi - lo);
}

template struct Box<2>;
template struct Box<3>;

namespace {

/// Dividing by 20 rather than multiplying by 0.05 keeps round sizes round (7 / 20 = 0.35 exactly rounded).
constexpr double kViewMarginDivisor = 20.0;

/// [lo - m, hi + m] clamped to the numbers a document may hold, and never empty.
void expand(double margin, double& lo, double& hi) {
  lo = std::max(lo - margin, -kMaxInputMagnitude);
  hi = std::min(hi + margin, kMaxInputMagnitude);
  if (!(lo < hi)) {  // a zero-size axis at a magnitude where the margin is below rounding
    if (lo > -kMaxInputMagnitude) {
      lo = std::nextafter(lo, -kMaxInputMagnitude);
    } else {
      hi = std::nextafter(hi, kMaxInputMagnitude);
    }
  }
}

}  // namespace

Box<2> withViewMargin(const Box<2>& bounds) {
  if (bounds.empty()) return bounds;
  const double size = std::max(bounds.hi.x - bounds.lo.x, bounds.hi.y - bounds.lo.y);
  const double margin = size > 0.0 ? size / kViewMarginDivisor : 1.0;
  Box<2> framed = bounds;
  expand(margin, framed.lo.x, framed.hi.x);
  expand(margin, framed.lo.y, framed.hi.y);
  return framed;
}

}  // namespace continuum::core
