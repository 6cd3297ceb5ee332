#include "core/io/spline_io.hpp"

#include <array>
#include <cmath>

#include <nlohmann/json.hpp>

#include "core/io/json_util.hpp"

namespace continuum::core {

using nlohmann::json;
using namespace io_detail;

namespace {

using RawPoint = std::array<double, 3>;

/// Reads the points of the input, all of one dimension (2 or 3), fixed by the first point read.
class PointReader {
 public:
  /// `what()` names the point ("control_points[7]"); it is called only for a message or the first point.
  template <class What>
  RawPoint read(const json& value, const What& what) {
    if (!value.is_array() || (value.size() != 2 && value.size() != 3)) {
      fail(what() + " must be a point [x, y] or [x, y, z] (got " + describe(value) + ")");
    }
    const int dim = static_cast<int>(value.size());
    if (dimension_ == 0) {
      dimension_ = dim;
      first_ = what();
    } else if (dim != dimension_) {
      fail(what() + " has " + std::to_string(dim) + " coordinates but " + first_ + " has " +
           std::to_string(dimension_) + " (points must be all 2D or all 3D)");
    }
    RawPoint p{0.0, 0.0, 0.0};
    for (int k = 0; k < dim; ++k) {
      p[k] = readNumberNamed(value[k], [&] { return what() + "[" + std::to_string(k) + "]"; });
    }
    return p;
  }
  int dimension() const { return dimension_; }

 private:
  int dimension_ = 0;
  std::string first_;
};

std::vector<double> readKnots(const json& root) {
  const json& knots = required(root, "knots", "spline");
  if (!knots.is_array()) fail("knots must be an array of numbers (got " + describe(knots) + ")");
  std::vector<double> t;
  t.reserve(knots.size());
  for (std::size_t i = 0; i < knots.size(); ++i) {
    const double ti = readNumberNamed(knots[i], [&] { return "knots[" + std::to_string(i) + "]"; });
    if (i > 0 && !(ti > t.back())) {
      fail("knots[" + std::to_string(i) + "] = " + formatNumber(ti) + " does not increase (after " +
           formatNumber(t.back()) + ")");
    }
    t.push_back(ti);
  }
  if (t.size() < 2) fail("knots needs at least 2 entries (got " + std::to_string(t.size()) + ")");
  return t;
}

template <int D>
BezierSpline<D> build(const std::vector<std::vector<RawPoint>>& segments, std::vector<double> knots, bool closed) {
  BezierSpline<D> s;
  s.knots = std::move(knots);
  s.closed = closed;
  s.segments.reserve(segments.size());
  for (const auto& raw : segments) {
    Bezier<D> b;
    b.p.reserve(raw.size());
    for (const RawPoint& r : raw) {
      Vec<D> v{0.0};
      for (int k = 0; k < D; ++k) v[k] = r[k];
      b.p.push_back(v);
    }
    s.segments.push_back(std::move(b));
  }
  return s;
}

AnySpline parseSplineObject(const json& root) {
  if (!root.is_object()) fail("a spline must be a JSON object (got " + describe(root) + ")");
  const json* controlPoints = member(root, "control_points");
  const json* segmentsJson = member(root, "segments");
  if (controlPoints != nullptr && segmentsJson != nullptr) {
    fail("give either control_points or segments, not both");
  }
  if (controlPoints == nullptr && segmentsJson == nullptr) fail("missing field control_points or segments");

  bool closed = false;
  if (const json* c = member(root, "closed")) closed = readBool(*c, "closed");
  std::vector<double> knots = readKnots(root);
  const std::size_t n = knots.size() - 1;  // segments the knots ask for

  PointReader reader;
  std::vector<std::vector<RawPoint>> segments;
  if (controlPoints != nullptr) {
    const std::int64_t degree =
        readInteger(required(root, "degree", "spline"), "degree", 1, static_cast<std::int64_t>(1e15));
    if (!controlPoints->is_array()) {
      fail("control_points must be an array of points (got " + describe(*controlPoints) + ")");
    }
    std::vector<RawPoint> points;
    points.reserve(controlPoints->size());
    for (std::size_t i = 0; i < controlPoints->size(); ++i) {
      points.push_back(reader.read((*controlPoints)[i], [&] { return "control_points[" + std::to_string(i) + "]"; }));
    }
    const auto d = static_cast<std::size_t>(degree);
    // n * d + 1 points, tested without forming n * d (which could overflow for an absurd degree).
    if (points.empty() || (points.size() - 1) % d != 0 || (points.size() - 1) / d != n) {
      fail("control_points has " + std::to_string(points.size()) + " points, but degree " + std::to_string(degree) +
           " with " + std::to_string(knots.size()) + " knots (" + std::to_string(n) + " segments) needs " +
           std::to_string(n) + "*" + std::to_string(degree) +
           "+1 = " + formatNumber(static_cast<double>(n) * static_cast<double>(degree) + 1.0));
    }
    for (std::size_t i = 0; i < n; ++i) {
      segments.emplace_back(points.begin() + static_cast<std::ptrdiff_t>(i * d),
                            points.begin() + static_cast<std::ptrdiff_t>((i + 1) * d + 1));
    }
  } else {
    if (!segmentsJson->is_array()) {
      fail("segments must be an array of segments (got " + describe(*segmentsJson) + ")");
    }
    for (std::size_t i = 0; i < segmentsJson->size(); ++i) {
      const json& seg = (*segmentsJson)[i];
      const auto what = [&] { return "segments[" + std::to_string(i) + "]"; };
      if (!seg.is_array()) fail(what() + " must be an array of points (got " + describe(seg) + ")");
      if (seg.size() < 2) {
        fail(what() + " has " + std::to_string(seg.size()) + " point" + (seg.size() == 1 ? "" : "s") +
             "; a segment needs at least 2 (degree >= 1)");
      }
      std::vector<RawPoint> pts;
      pts.reserve(seg.size());
      for (std::size_t k = 0; k < seg.size(); ++k)
        pts.push_back(reader.read(seg[k], [&] { return what() + "[" + std::to_string(k) + "]"; }));
      segments.push_back(std::move(pts));
    }
    if (segments.empty()) fail("segments is empty; a spline needs at least one segment");
    if (segments.size() != n) {
      fail("knots has " + std::to_string(knots.size()) + " entries, but " + std::to_string(segments.size()) +
           " segments need " + std::to_string(segments.size() + 1));
    }
  }

  if (reader.dimension() == 3) return build<3>(segments, std::move(knots), closed);
  return build<2>(segments, std::move(knots), closed);
}

void appendOptional(std::string& out, const char* key, const std::optional<double>& v) {
  out += ", ";
  out += quote(key);
  out += ": ";
  // Every number written is finite (FORMAT.md "Numbers"); an overflowed measurement reads as undefined.
  out += (v && std::isfinite(*v)) ? formatNumber(*v) : "null";
}

}  // namespace

namespace io_detail {

Result<AnySpline> splineFromJson(const json& root) {
  try {
    return parseSplineObject(root);
  } catch (const InputError& e) {
    return Error{e.message};
  } catch (const json::exception& e) {
    return Error{std::string("malformed spline: ") + e.what()};
  }
}

}  // namespace io_detail

Result<AnySpline> parseSpline(std::string_view text) {
  auto root = parseJson(text);
  if (!root) return root.error();
  const DismantleOnExit guard(*root);
  return splineFromJson(*root);
}

std::string checkReportJson(double tolerance, const std::vector<JointReport>& joints) {
  std::string out = "{\"tolerance\": ";
  out += std::isfinite(tolerance) ? formatNumber(tolerance) : "null";
  out += ", \"joints\": [";
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const JointReport& r = joints[i];
    out += i == 0 ? "\n  " : ",\n  ";
    out += "{\"index\": " + std::to_string(r.index) + ", \"C\": " + std::to_string(r.C) +
           ", \"G\": " + std::to_string(r.G);
    appendOptional(out, "position_gap", r.positionGap);
    appendOptional(out, "tangent_angle", r.tangentAngle);
    appendOptional(out, "speed_ratio", r.speedRatio);
    appendOptional(out, "curvature_jump", r.curvatureJump);
    out += "}";
  }
  out += joints.empty() ? "]}" : "\n]}";  // no final newline: the caller ends the line
  return out;
}

}  // namespace continuum::core
