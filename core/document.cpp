#include "core/document.hpp"

#include <algorithm>
#include <array>
#include <utility>

namespace continuum::core {

namespace {

template <class E, std::size_t N>
std::optional<E> lookup(const std::array<std::pair<const char*, E>, N>& table, std::string_view s) {
  for (const auto& [text, value] : table) {
    if (s == text) return value;
  }
  return std::nullopt;
}

// The first entry of each value is its file name; later entries for the same value are aliases.
constexpr std::array<std::pair<const char*, KnotMode>, 5> kKnotModes{{
    {"c0", KnotMode::C0},
    {"g1", KnotMode::G1},
    {"c1", KnotMode::C1},
    {"g2", KnotMode::G2},
    {"c2", KnotMode::C2},
}};
constexpr std::array<std::pair<const char*, CurveKind>, 2> kCurveKinds{{
    {"handles", CurveKind::Handles},
    {"interpolate", CurveKind::Interpolate},
}};
constexpr std::array<std::pair<const char*, Parameterization>, 6> kParameterizations{{
    {"uniform", Parameterization::Uniform},
    {"chordal", Parameterization::Chordal},
    {"centripetal", Parameterization::Centripetal},
    {"foley", Parameterization::Foley},
    {"affine", Parameterization::Affine},
    {"nielson", Parameterization::Affine},
}};
constexpr std::array<std::pair<const char*, EndCondition>, 6> kEndConditions{{
    {"natural", EndCondition::Natural},
    {"bessel", EndCondition::Bessel},
    {"clamped", EndCondition::Clamped},
    {"not-a-knot", EndCondition::NotAKnot},
    {"not_a_knot", EndCondition::NotAKnot},
    {"quadratic", EndCondition::Quadratic},
}};

template <class E, std::size_t N>
const char* nameOf(const std::array<std::pair<const char*, E>, N>& table, E value) {
  for (const auto& [text, v] : table) {
    if (v == value) return text;
  }
  return "?";
}

}  // namespace

const char* name(KnotMode m) {
  return nameOf(kKnotModes, m);
}
const char* name(CurveKind k) {
  return nameOf(kCurveKinds, k);
}
const char* name(Parameterization p) {
  return nameOf(kParameterizations, p);
}
const char* name(EndCondition e) {
  return nameOf(kEndConditions, e);
}

std::optional<KnotMode> parseKnotMode(std::string_view s) {
  return lookup(kKnotModes, s);
}
std::optional<CurveKind> parseCurveKind(std::string_view s) {
  return lookup(kCurveKinds, s);
}
std::optional<Parameterization> parseParameterization(std::string_view s) {
  return lookup(kParameterizations, s);
}
std::optional<EndCondition> parseEndCondition(std::string_view s) {
  return lookup(kEndConditions, s);
}

std::int64_t Document::nextId() const {
  std::int64_t largest = 0;
  for (const Curve& c : curves) {
    largest = std::max(largest, c.id);
    for (const Knot& k : c.knots) largest = std::max(largest, k.id);
  }
  return largest + 1;
}

BezierSpline2 toSpline(const Curve& c) {
  BezierSpline2 s;
  s.closed = c.closed;
  const std::size_t n = c.knots.size();
  if (n == 0) return s;
  s.knots.reserve(n + 1);
  for (const Knot& k : c.knots) s.knots.push_back(k.t);
  s.segments.reserve(n);
  for (std::size_t j = 0; j + 1 < n; ++j) {
    const Knot& a = c.knots[j];
    const Knot& b = c.knots[j + 1];
    s.segments.push_back(Bezier2{{a.p, a.out, b.in, b.p}});
  }
  if (c.closed) {
    const Knot& a = c.knots.back();
    const Knot& b = c.knots.front();
    s.segments.push_back(Bezier2{{a.p, a.out, b.in, b.p}});
    s.knots.push_back(c.tClose);
  }
  return s;
}

}  // namespace continuum::core
