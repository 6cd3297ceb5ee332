#include "core/types.hpp"

#include <algorithm>

#include <glm/geometric.hpp>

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

}  // namespace continuum::core
