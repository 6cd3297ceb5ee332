// Basic value types shared by all of core/: points and vectors of dimension 2 or 3 in world units,
// double precision. Must never include GL, GLFW, glad or ImGui headers.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace continuum::core {

/// A point or vector in world units. D is 2 or 3.
template <int D>
using Vec = glm::vec<D, double, glm::defaultp>;

using Vec2 = Vec<2>;
using Vec3 = Vec<3>;

/// Axis-aligned box in world units. An empty box has lo > hi.
template <int D>
struct Box {
  Vec<D> lo{1e300};
  Vec<D> hi{-1e300};

  bool empty() const { return lo.x > hi.x; }
  void add(const Vec<D>& p);
  void add(const Box& b);
  /// Length of the diagonal; 0 for an empty box or a single point.
  double extent() const;
};

/// The view that frames `bounds`: the box grown on every side by a twentieth (5 %) of its larger side, or by
/// 1 world unit when it is a single point, clamped to the coordinates a document may hold (±1e15) and never
/// empty. An empty box stays empty. The one rule behind the editor's fit all, `render`'s default view and
/// the view of an imported input.
Box<2> withViewMargin(const Box<2>& bounds);

}  // namespace continuum::core
