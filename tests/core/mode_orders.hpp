// The orders each knot mode asks of its joint, as the tests read MATH.md §4 and FORMAT.md: written here, apart
// from core/enforce.cpp's own table, so that the tests hold enforce (and the examples) to the specification.
#pragma once

#include "core/continuity.hpp"
#include "core/document.hpp"

namespace continuum::core {

/// The joint measured as `r` meets mode `m`: C⁰ a joined position, G¹ one tangent, C¹ one velocity, G² one
/// curvature vector too, C² one acceleration too.
inline bool modeHolds(KnotMode m, const JointReport& r) {
  switch (m) {
    case KnotMode::C0:
      return r.C >= 0;
    case KnotMode::G1:
      return r.G >= 1;
    case KnotMode::C1:
      return r.C >= 1;
    case KnotMode::G2:
      return r.G >= 2;
    case KnotMode::C2:
      return r.C >= 2;
  }
  return false;
}

}  // namespace continuum::core
