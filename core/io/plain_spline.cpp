#include "core/io/plain_spline.hpp"

#include <charconv>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/io/json_util.hpp"

namespace continuum::core::io_detail {

namespace {

bool isDigit(char c) {
  return c >= '0' && c <= '9';
}

/// A cursor over the text. Every method returns false at the first thing it does not expect; the reader
/// then gives up (the general reader takes over), so nothing here needs to explain itself.
class Scanner {
 public:
  explicit Scanner(std::string_view text) : p_(text.data()), end_(text.data() + text.size()) {}

  bool take(char c) {
    skipSpace();
    if (p_ == end_ || *p_ != c) return false;
    ++p_;
    return true;
  }
  bool peek(char c) {
    skipSpace();
    return p_ != end_ && *p_ == c;
  }
  bool atEnd() {
    skipSpace();
    return p_ == end_;
  }
  bool word(std::string_view w) {
    skipSpace();
    if (static_cast<std::size_t>(end_ - p_) < w.size() || std::string_view(p_, w.size()) != w) return false;
    p_ += w.size();
    return true;
  }
  /// A string without escapes or control characters.
  bool key(std::string_view& out) {
    if (!take('"')) return false;
    const char* start = p_;
    while (p_ != end_ && *p_ != '"') {
      if (*p_ == '\\' || static_cast<unsigned char>(*p_) < 0x20) return false;
      ++p_;
    }
    if (p_ == end_) return false;
    out = std::string_view(start, static_cast<std::size_t>(p_ - start));
    ++p_;
    return true;
  }
  /// A JSON number that readNumber accepts (finite, |x| <= 1e15), with the value the general reader
  /// gives: an integer literal is read as an integer and converted ("-0" is +0, as an integer zero is), any
  /// other literal is rounded correctly, as strtod rounds it.
  bool number(double& x) {
    skipSpace();
    const char* start = p_;
    if (p_ != end_ && *p_ == '-') ++p_;
    if (p_ == end_) return false;
    if (*p_ == '0') {
      ++p_;
    } else if (isDigit(*p_)) {
      while (p_ != end_ && isDigit(*p_)) ++p_;
    } else {
      return false;
    }
    bool integral = true;
    if (p_ != end_ && *p_ == '.') {
      integral = false;
      ++p_;
      if (p_ == end_ || !isDigit(*p_)) return false;
      while (p_ != end_ && isDigit(*p_)) ++p_;
    }
    if (p_ != end_ && (*p_ == 'e' || *p_ == 'E')) {
      integral = false;
      ++p_;
      if (p_ != end_ && (*p_ == '+' || *p_ == '-')) ++p_;
      if (p_ == end_ || !isDigit(*p_)) return false;
      while (p_ != end_ && isDigit(*p_)) ++p_;
    }
    if (integral) {
      if (p_ - start > 17) return false;  // Beyond 1e15 (16 digits and a sign): refused, by the general reader.
      std::int64_t v = 0;
      const auto [end, ec] = std::from_chars(start, p_, v);
      if (ec != std::errc() || end != p_) return false;
      x = static_cast<double>(v);
    } else {
      const auto [end, ec] = std::from_chars(start, p_, x, std::chars_format::general);
      if (ec != std::errc() || end != p_) return false;  // Overflow and underflow among them.
    }
    return isAcceptableNumber(x);
  }

 private:
  void skipSpace() {
    while (p_ != end_ && (*p_ == ' ' || *p_ == '\t' || *p_ == '\n' || *p_ == '\r')) ++p_;
  }

  const char* p_;
  const char* end_;
};

/// Points, flattened: `dim` (2 or 3, the same for all) numbers each.
struct Points {
  std::vector<double> flat;
  int dim = 0;
  std::size_t count() const { return dim == 0 ? 0 : flat.size() / static_cast<std::size_t>(dim); }
};

bool readPoint(Scanner& s, Points& points) {
  if (!s.take('[')) return false;
  int k = 0;
  do {
    double x = 0.0;
    if (k == 3 || !s.number(x)) return false;
    points.flat.push_back(x);
    ++k;
  } while (s.take(','));
  if (!s.take(']') || k < 2) return false;
  if (points.dim == 0) points.dim = k;
  return points.dim == k;
}

/// A non-empty array of points.
bool readPointArray(Scanner& s, Points& points) {
  if (!s.take('[')) return false;
  do {
    if (!readPoint(s, points)) return false;
  } while (s.take(','));
  return s.take(']');
}

/// Segment i of the spline holds the points range(i) = {first, count} of `points`.
template <int D, class Range>
BezierSpline<D> build(const Points& points, std::size_t segments, const Range& range, std::vector<double> knots,
                      bool closed) {
  BezierSpline<D> s;
  s.knots = std::move(knots);
  s.closed = closed;
  s.segments.resize(segments);
  for (std::size_t i = 0; i < segments; ++i) {
    const auto [first, count] = range(i);
    std::vector<Vec<D>>& p = s.segments[i].p;
    p.resize(count);
    for (std::size_t j = 0; j < count; ++j) {
      const double* q = points.flat.data() + (first + j) * D;
      for (int k = 0; k < D; ++k) p[j][k] = q[k];
    }
  }
  return s;
}

template <class Range>
AnySpline build(const Points& points, std::size_t segments, const Range& range, std::vector<double> knots,
                bool closed) {
  if (points.dim == 3) return build<3>(points, segments, range, std::move(knots), closed);
  return build<2>(points, segments, range, std::move(knots), closed);
}

}  // namespace

std::optional<AnySpline> readPlainSpline(std::string_view text) {
  Scanner s(text);
  if (!s.take('{') || s.peek('}')) return std::nullopt;
  std::optional<double> degree;
  std::optional<bool> closed;
  std::optional<std::vector<double>> knots;
  Points points;
  bool controlPoints = false;
  std::vector<std::size_t> segmentStarts;  // segments form: where each segment's points start, and the end.
  bool segments = false;
  do {
    std::string_view key;
    if (!s.key(key) || !s.take(':')) return std::nullopt;
    if (key == "degree" && !degree) {
      double d = 0.0;
      if (!s.number(d) || !(d >= 1.0) || d != static_cast<double>(static_cast<std::int64_t>(d))) return std::nullopt;
      degree = d;
    } else if (key == "closed" && !closed) {
      if (s.word("true")) {
        closed = true;
      } else if (s.word("false")) {
        closed = false;
      } else {
        return std::nullopt;
      }
    } else if (key == "knots" && !knots) {
      knots.emplace();
      if (!s.take('[')) return std::nullopt;
      do {
        double t = 0.0;
        if (!s.number(t) || (!knots->empty() && !(t > knots->back()))) return std::nullopt;
        knots->push_back(t);
      } while (s.take(','));
      if (!s.take(']') || knots->size() < 2) return std::nullopt;
    } else if (key == "control_points" && !controlPoints && !segments) {
      controlPoints = true;
      if (!readPointArray(s, points)) return std::nullopt;
    } else if (key == "segments" && !segments && !controlPoints) {
      segments = true;
      if (!s.take('[')) return std::nullopt;
      segmentStarts.push_back(0);
      do {
        if (!readPointArray(s, points)) return std::nullopt;
        if (points.count() - segmentStarts.back() < 2) return std::nullopt;
        segmentStarts.push_back(points.count());
      } while (s.take(','));
      if (!s.take(']')) return std::nullopt;
    } else {
      return std::nullopt;  // Another key, or one given twice.
    }
  } while (s.take(','));
  if (!s.take('}') || !s.atEnd() || !knots) return std::nullopt;

  const std::size_t n = knots->size() - 1;
  if (controlPoints) {
    if (!degree || *degree > 1e15) return std::nullopt;
    const auto d = static_cast<std::size_t>(*degree);
    const std::size_t count = points.count();
    if (count == 0 || (count - 1) % d != 0 || (count - 1) / d != n) return std::nullopt;
    // Segment i: points i d ... (i + 1) d; consecutive segments share their end points.
    auto range = [d](std::size_t i) { return std::pair<std::size_t, std::size_t>{i * d, d + 1}; };
    return build(points, n, range, std::move(*knots), closed.value_or(false));
  }
  if (!segments || segmentStarts.size() - 1 != n) return std::nullopt;
  auto range = [&](std::size_t i) {
    return std::pair<std::size_t, std::size_t>{segmentStarts[i], segmentStarts[i + 1] - segmentStarts[i]};
  };
  return build(points, n, range, std::move(*knots), closed.value_or(false));
}

}  // namespace continuum::core::io_detail
