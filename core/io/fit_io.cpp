#include "core/io/fit_io.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "core/excerpt.hpp"
#include "core/io/json_util.hpp"
#include "core/parameterization.hpp"
#include "core/tolerances.hpp"

namespace continuum::core {

using nlohmann::json;
using namespace io_detail;

namespace {

template <int D>
std::vector<Vec<D>> readPoints(const json& array) {
  std::vector<Vec<D>> pts;
  pts.reserve(array.size());
  for (std::size_t i = 0; i < array.size(); ++i) {
    const json& p = array[i];
    if (!p.is_array() || p.size() != static_cast<std::size_t>(D)) {
      if (i == 0) fail("points must be 2D or 3D; points[0] is " + describe(p));
      fail("points[" + std::to_string(i) + "] must have " + std::to_string(D) +
           " coordinates like points[0] (points must be all 2D or all 3D), got " + describe(p));
    }
    Vec<D> v;
    for (int k = 0; k < D; ++k) {
      // Fast path for the common case; readNumber builds the message when something is wrong.
      const json& c = p[k];
      if (c.is_number() && !c.is_boolean() && isAcceptableNumber(c.get<double>())) {
        v[k] = c.get<double>();
      } else {
        v[k] = readNumber(c, "points[" + std::to_string(i) + "][" + std::to_string(k) + "]");
      }
    }
    pts.push_back(v);
  }
  return pts;
}

std::vector<double> readNumbers(const json& value, const std::string& what) {
  if (!value.is_array()) fail(what + " must be an array of numbers (got " + describe(value) + ")");
  std::vector<double> out;
  out.reserve(value.size());
  for (std::size_t i = 0; i < value.size(); ++i)
    out.push_back(readNumber(value[i], what + "[" + std::to_string(i) + "]"));
  return out;
}

EndCondition readEnd(const json& value, const std::string& what) {
  const std::string s = readString(value, what);
  if (auto e = parseEndCondition(s)) return *e;
  fail("unknown end condition '" + excerpt(s) + "' in " + what +
       " (known: natural, bessel, clamped, not-a-knot, quadratic)");
}

}  // namespace

template <int D>
Result<std::array<EndSpec<D>, 2>> fitEnds(const FitInput& input, const FitSettings& s) {
  std::array<EndSpec<D>, 2> ends;
  const std::optional<std::vector<double>>* tangents[2] = {&input.startTangent, &input.endTangent};
  const char* names[2] = {"start_tangent", "end_tangent"};
  for (int e = 0; e < 2; ++e) {
    ends[e].condition = s.end[e];
    if (s.closed || s.end[e] != EndCondition::Clamped) continue;
    if (!*tangents[e])
      return Error{std::string("clamped ") + (e == 0 ? "start" : "end") + " needs " + names[e] + " (dx/dt)"};
    const auto& raw = **tangents[e];
    if (raw.size() != static_cast<std::size_t>(D))
      return Error{std::string(names[e]) + " has " + std::to_string(raw.size()) + " coordinates; the points have " +
                   std::to_string(D)};
    Vec<D> v;
    for (int k = 0; k < D; ++k) v[k] = raw[k];
    ends[e].tangent = v;
  }
  return ends;
}

template Result<std::array<EndSpec<2>, 2>> fitEnds<2>(const FitInput&, const FitSettings&);
template Result<std::array<EndSpec<3>, 2>> fitEnds<3>(const FitInput&, const FitSettings&);

namespace {

/// Below this magnitude of every coordinate, squared distances (and the solver's products) underflow: points
/// 1e-200 apart would "coincide". Such inputs are fitted scaled up by a power of two, exactly.
constexpr double kTinyInput = 1e-100;

template <int D>
Result<CubicSpline<D>> solvePoints(const std::vector<Vec<D>>& pts, const FitInput& input, const FitSettings& s);

/// The fit of points whose coordinates are all below kTinyInput: the same fit of the points times 2^e (e even,
/// bringing them near 1), scaled back. Powers of two scale every step exactly, as long as nothing underflows,
/// which is the point. Knots scale as the parameterization does with the points (chordal and Foley by 2^e,
/// centripetal by 2^(e/2), uniform, affine and given knots not at all), and clamped tangents dx/dt by what the
/// points scale by over what the knots scale by.
template <int D>
Result<CubicSpline<D>> fitScaledUp(const std::vector<Vec<D>>& pts, int e, const FitInput& input, const FitSettings& s) {
  int knotExponent = 0;
  if (!s.knots) {
    if (s.parameterization == Parameterization::Chordal || s.parameterization == Parameterization::Foley)
      knotExponent = e;
    if (s.parameterization == Parameterization::Centripetal) knotExponent = e / 2;
  }
  std::vector<Vec<D>> scaled(pts.size());  // Each coordinate by ldexp: 2^e itself may be beyond a double.
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (int k = 0; k < D; ++k) scaled[i][k] = std::ldexp(pts[i][k], e);
  FitInput scaledInput = input;
  for (auto* tangent : {&scaledInput.startTangent, &scaledInput.endTangent})
    if (*tangent)
      for (double& x : **tangent) x = std::ldexp(x, e - knotExponent);
  auto result = solvePoints<D>(scaled, scaledInput, s);
  if (!result) return result;
  for (auto& p : result->points)
    for (int k = 0; k < D; ++k) p[k] = std::ldexp(p[k], -e);
  for (double& t : result->knots) t = std::ldexp(t, -knotExponent);
  return result;
}

/// The fit without the check of its output's range.
template <int D>
Result<CubicSpline<D>> solvePoints(const std::vector<Vec<D>>& pts, const FitInput& input, const FitSettings& s) {
  const int m = static_cast<int>(pts.size());
  if (m < 2) return Error{"at least 2 points are needed, got " + std::to_string(m)};
  Box<D> box;
  for (const auto& p : pts) box.add(p);
  const double extent = box.extent();
  if (s.closed) {
    if (glm::length(pts.back() - pts.front()) <= kFitCoincidentRelative * extent)
      return Error{"closed input repeats its first point; list each knot once"};
    // Three distinct points are needed for a closed curve.
    int distinct = 1;
    Vec<D> second = pts[0];
    for (const auto& p : pts) {
      if (distinct == 1 && glm::length(p - pts[0]) > kFitCoincidentRelative * extent) {
        second = p;
        distinct = 2;
      } else if (distinct == 2 && glm::length(p - pts[0]) > kFitCoincidentRelative * extent &&
                 glm::length(p - second) > kFitCoincidentRelative * extent) {
        distinct = 3;
        break;
      }
    }
    if (distinct < 3) return Error{"a closed curve needs at least 3 distinct points"};
  }
  auto ends = fitEnds<D>(input, s);
  if (!ends) return ends.error();
  auto result = [&]() -> Result<CubicSpline<D>> {
    if (s.knots) return interpolateCubic<D>(pts, *s.knots, (*ends)[0], (*ends)[1], s.closed);  // Verbatim.
    auto delta = parameterIntervals<D>(pts, s.parameterization, s.closed);
    if (!delta) return delta.error();
    return interpolateCubicIntervals<D>(pts, *delta, (*ends)[0], (*ends)[1], s.closed);
  }();
  return result;
}

template <int D>
Result<CubicSpline<D>> fitPoints(const std::vector<Vec<D>>& pts, const FitInput& input, const FitSettings& s) {
  double magnitude = 0.0;
  for (const auto& p : pts)
    for (int k = 0; k < D; ++k) magnitude = std::max(magnitude, std::abs(p[k]));
  const bool tiny = magnitude > 0.0 && magnitude < kTinyInput;
  const int e = tiny ? -2 * (std::ilogb(magnitude) / 2) : 0;  // Even, so that centripetal knots scale exactly.
  auto result = tiny ? fitScaledUp<D>(pts, e, input, s) : solvePoints<D>(pts, input, s);
  if (!result) return result;
  // The output must be readable by `check` (FORMAT.md "Numbers"): chord sums and handle overshoot of input
  // near +-1e15 can leave the accepted range.
  for (std::size_t i = 0; i < result->knots.size(); ++i)
    if (!isAcceptableNumber(result->knots[i]))
      return Error{"the fitted knots leave +-1e15 (knot " + std::to_string(i) + " = " + formatNumber(result->knots[i]) +
                   "); scale the input down"};
  for (std::size_t i = 0; i < result->points.size(); ++i)
    for (int k = 0; k < D; ++k)
      if (!isAcceptableNumber(result->points[i][k]))
        return Error{"the fitted control points leave +-1e15 (control point " + std::to_string(i) +
                     "); scale the input down"};
  return result;
}

}  // namespace

Result<FitInput> parseFitInput(std::string_view text) {
  auto parsed = parseJson(text);
  if (!parsed) return parsed.error();
  const DismantleOnExit guard(*parsed);
  return fitInputFromJson(*parsed);
}

Result<FitInput> io_detail::fitInputFromJson(const json& root) {
  try {
    if (!root.is_object()) fail("a fit input must be a JSON object with a points array");
    FitInput in;
    const json& pts = required(root, "points", "fit input");
    if (!pts.is_array()) fail("points must be an array of points (got " + describe(pts) + ")");
    const std::size_t dim = !pts.empty() && pts[0].is_array() ? pts[0].size() : 2;
    if (dim == 3) {
      in.points = readPoints<3>(pts);
    } else {
      in.points = readPoints<2>(pts);
    }
    if (const json* p = member(root, "parameterization"); p && !p->is_null()) {
      const std::string s = readString(*p, "parameterization");
      in.parameterization = parseParameterization(s);
      if (!in.parameterization)
        fail("unknown parameterization '" + excerpt(s) +
             "' (known: uniform, chordal, centripetal, foley, affine, nielson)");
    }
    if (const json* e = member(root, "end"); e && !e->is_null()) {
      if (e->is_array()) {
        if (e->size() != 2) fail("end must be a name or a pair [start, end] (got " + describe(*e) + ")");
        in.end[0] = readEnd((*e)[0], "end[0]");
        in.end[1] = readEnd((*e)[1], "end[1]");
      } else {
        in.end[0] = in.end[1] = readEnd(*e, "end");
      }
    }
    if (const json* c = member(root, "closed"); c && !c->is_null()) in.closed = readBool(*c, "closed");
    if (const json* k = member(root, "knots"); k && !k->is_null()) in.knots = readNumbers(*k, "knots");
    if (const json* t = member(root, "start_tangent"); t && !t->is_null())
      in.startTangent = readNumbers(*t, "start_tangent");
    if (const json* t = member(root, "end_tangent"); t && !t->is_null()) in.endTangent = readNumbers(*t, "end_tangent");
    return in;
  } catch (const InputError& e) {
    return Error{e.message};
  }
}

Result<std::variant<CubicSpline<2>, CubicSpline<3>>> fit(const FitInput& input, const FitSettings& settings) {
  if (input.points.index() == 0) {
    auto r = fitPoints<2>(std::get<0>(input.points), input, settings);
    if (!r) return r.error();
    return std::variant<CubicSpline<2>, CubicSpline<3>>(std::move(*r));
  }
  auto r = fitPoints<3>(std::get<1>(input.points), input, settings);
  if (!r) return r.error();
  return std::variant<CubicSpline<2>, CubicSpline<3>>(std::move(*r));
}

template <int D>
std::string splineJson(const CubicSpline<D>& c) {
  std::string out;
  out.reserve(64 + c.points.size() * D * 24 + c.knots.size() * 24);
  out += "{\"degree\": 3, \"knots\": [";
  for (std::size_t i = 0; i < c.knots.size(); ++i) {
    if (i) out += ", ";
    out += formatNumber(c.knots[i]);
  }
  out += "], \"control_points\": [";
  for (std::size_t i = 0; i < c.points.size(); ++i) {
    out += i ? ", [" : "[";
    for (int k = 0; k < D; ++k) {
      if (k) out += ", ";
      out += formatNumber(c.points[i][k]);
    }
    out += "]";
  }
  out += "], \"closed\": ";
  out += c.closed ? "true" : "false";
  out += "}";
  return out;
}

template std::string splineJson(const CubicSpline<2>&);
template std::string splineJson(const CubicSpline<3>&);

}  // namespace continuum::core
