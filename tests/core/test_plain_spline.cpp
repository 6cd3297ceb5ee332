// The plain-spline fast path (core/io/plain_spline.hpp) against the general reader (the JSON tree of
// nlohmann-json, io_detail::splineFromJson): on every text the fast path accepts, the splines must be equal
// bit for bit; on anything unusual it must decline, so that the general reader decides and words the
// message (the messages themselves are tested through parseSpline in test_spline_io.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/io/json_util.hpp"
#include "core/io/plain_spline.hpp"

namespace continuum::core {
namespace {

using io_detail::readPlainSpline;

/// The general reader alone.
Result<AnySpline> generalRead(std::string_view text) {
  auto root = io_detail::parseJson(text);
  if (!root) return root.error();
  return io_detail::splineFromJson(*root);
}

template <int D>
bool sameBits(const BezierSpline<D>& a, const BezierSpline<D>& b, std::string& why) {
  auto same = [](double x, double y) { return std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y); };
  if (a.closed != b.closed) return why = "closed", false;
  if (a.knots.size() != b.knots.size() || a.segments.size() != b.segments.size()) return why = "sizes", false;
  for (std::size_t i = 0; i < a.knots.size(); ++i)
    if (!same(a.knots[i], b.knots[i])) return why = "knot " + std::to_string(i), false;
  for (std::size_t i = 0; i < a.segments.size(); ++i) {
    if (a.segments[i].p.size() != b.segments[i].p.size()) return why = "degree of " + std::to_string(i), false;
    for (std::size_t j = 0; j < a.segments[i].p.size(); ++j)
      for (int k = 0; k < D; ++k)
        if (!same(a.segments[i].p[j][k], b.segments[i].p[j][k]))
          return why = "segment " + std::to_string(i) + " point " + std::to_string(j), false;
  }
  return true;
}

/// Both readers accept `text` and agree bit for bit.
void expectSameSpline(const std::string& text) {
  const auto plain = readPlainSpline(text);
  const auto general = generalRead(text);
  ASSERT_TRUE(general.ok()) << general.error().message << "\n" << text.substr(0, 300);
  ASSERT_TRUE(plain.has_value()) << "declined a plain spline: " << text.substr(0, 300);
  ASSERT_EQ(plain->index(), general->index()) << "dimension";
  std::string why;
  const bool same = plain->index() == 0 ? sameBits(std::get<0>(*plain), std::get<0>(*general), why)
                                        : sameBits(std::get<1>(*plain), std::get<1>(*general), why);
  EXPECT_TRUE(same) << why << "\n" << text.substr(0, 300);
}

/// Numbers in the many ways JSON can spell them: integers, -0, fractions, exponents of either case and
/// sign, the bounds of the accepted range, long digit strings, subnormal-free tiny values.
std::string spell(double x, std::mt19937& rng) {
  char buffer[64];
  switch (rng() % 6) {
    case 0:
      std::snprintf(buffer, sizeof buffer, "%.17g", x);
      break;
    case 1:
      std::snprintf(buffer, sizeof buffer, "%.3e", x);
      break;
    case 2:
      std::snprintf(buffer, sizeof buffer, "%.6E", x);
      break;
    case 3:
      std::snprintf(buffer, sizeof buffer, "%.0f", std::round(x));  // An integer literal ("-0" among them).
      break;
    case 4:
      std::snprintf(buffer, sizeof buffer, "%.25f", x);  // More digits than a double holds.
      break;
    default:
      std::snprintf(buffer, sizeof buffer, "%.12g", x);
      break;
  }
  return buffer;
}

double randomCoordinate(std::mt19937& rng) {
  const double special[] = {0.0, -0.0, 1.0, -1.0, 1e15, -1e15, 999999999999999.9, 1e-300, -2.5e-7, 0.1, 1e14 + 0.5};
  if (rng() % 8 == 0) return special[rng() % std::size(special)];
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return u(rng) * std::pow(10.0, static_cast<int>(rng() % 24) - 12);
}

std::string space(std::mt19937& rng) {
  const char* spaces[] = {"", " ", "\n  ", "\t", "\r\n"};
  return spaces[rng() % std::size(spaces)];
}

std::string randomSplineText(std::mt19937& rng, bool controlPointsForm) {
  const int dim = rng() % 3 == 0 ? 3 : 2;
  const int segments = 1 + static_cast<int>(rng() % 7);
  const int degree = 1 + static_cast<int>(rng() % 5);
  auto point = [&] {
    std::string p = "[";
    p += space(rng);
    for (int k = 0; k < dim; ++k) {
      if (k > 0) p += ",";
      p += space(rng);
      p += spell(randomCoordinate(rng), rng);
    }
    p += space(rng);
    p += "]";
    return p;
  };
  std::string knots = "[";
  double t = -static_cast<double>(rng() % 1000);
  for (int i = 0; i <= segments; ++i) {
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", t);  // Quarters: exact, and strictly increasing.
    if (i > 0) knots += ", ";
    knots += b;
    t += 0.25 * static_cast<double>(1 + rng() % 400);
  }
  knots += "]";
  std::vector<std::string> fields;
  fields.push_back("\"knots\":");
  fields.back() += space(rng);
  fields.back() += knots;
  if (controlPointsForm) {
    std::string points = "\"control_points\": [";
    for (int i = 0; i < segments * degree + 1; ++i) {
      if (i > 0) points += ",";
      points += space(rng);
      points += point();
    }
    points += "]";
    fields.push_back(points);
    fields.push_back("\"degree\": ");
    fields.back() += std::to_string(degree);
    if (rng() % 2) fields.back() += ".0";
  } else {
    std::string segs = "\"segments\": [";
    for (int i = 0; i < segments; ++i) {
      const int d = 1 + static_cast<int>(rng() % 5);
      if (i > 0) segs += ", ";
      segs += "[";
      for (int j = 0; j <= d; ++j) {
        if (j > 0) segs += ",";
        segs += point();
      }
      segs += "]";
    }
    segs += "]";
    fields.push_back(segs);
  }
  if (rng() % 2) fields.push_back(rng() % 2 ? "\"closed\": true" : "\"closed\": false");
  std::shuffle(fields.begin(), fields.end(), rng);
  std::string text = space(rng);
  text += "{";
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) text += ",";
    text += space(rng);
    text += fields[i];
  }
  text += space(rng);
  text += "}";
  text += space(rng);
  return text;
}

TEST(PlainSpline, AgreesWithTheGeneralReaderBitForBit) {
  std::mt19937 rng(2024);
  for (int i = 0; i < 400; ++i) expectSameSpline(randomSplineText(rng, i % 2 == 0));
}

TEST(PlainSpline, AgreesOnTheSpellingsOfZeroAndOfTheBounds) {
  // "-0" is an integer literal: the general reader holds it as the integer 0, i.e. +0.0; "-0.0" is -0.0.
  expectSameSpline(R"({"degree": 1, "knots": [-0, 1], "control_points": [[-0, -0.0], [1e15, -1E+15]]})");
  expectSameSpline(R"({"degree": 1, "knots": [0, 1e-300], "control_points": [[0.1, 1.0000000000000002], [3, 4]]})");
  expectSameSpline(R"({"knots":[0,1],"segments":[[[0,0,0],[1,2,3]]],"closed":false})");
  const auto zero = readPlainSpline(R"({"degree": 1, "knots": [0, 1], "control_points": [[-0, -0.0], [1, 1]]})");
  ASSERT_TRUE(zero.has_value());
  const Vec2 p = std::get<BezierSpline2>(*zero).segments[0].p[0];
  EXPECT_FALSE(std::signbit(p.x));
  EXPECT_TRUE(std::signbit(p.y));
}

TEST(PlainSpline, UnderflowIsReadAsTheGeneralReaderReadsItOrDeclined) {
  // 1e-400 underflows: strtod (the general reader) gives 0; the fast path may decline it or agree.
  for (const char* text : {R"({"degree": 1, "knots": [0, 1], "control_points": [[0,1e-400],[1,1]]})",
                           R"({"degree": 1, "knots": [0, 1], "control_points": [[0,4.9e-324],[1,-0e-5000]]})"}) {
    if (readPlainSpline(text)) expectSameSpline(text);
    EXPECT_TRUE(generalRead(text).ok()) << text;
  }
}

TEST(PlainSpline, DeclinesAnythingUnusual) {
  const char* texts[] = {
      // Other kinds of input and unknown or repeated keys (the general reader ignores unknown keys).
      R"({"format": "continuum-document", "version": 1, "curves": []})",
      R"({"points": [[0,0],[1,1]]})",
      R"({"degree": 1, "knots": [0, 1], "control_points": [[0,0],[1,1]], "note": "x"})",
      R"({"degree": 1, "knots": [0, 1], "knots": [0, 2], "control_points": [[0,0],[1,1]]})",
      R"({"degree": 1, "knots": [0, 1], "control_points": [[0,0],[1,1]], "segments": [[[0,0],[1,1]]]})",
      R"({"degr\u0065e": 1, "knots": [0, 1], "control_points": [[0,0],[1,1]]})",
      // Values the rules refuse.
      R"({"degree": 0, "knots": [0, 1], "control_points": [[0,0],[1,1]]})",
      R"({"degree": 1.5, "knots": [0, 1], "control_points": [[0,0],[1,1]]})",
      R"({"degree": "1", "knots": [0, 1], "control_points": [[0,0],[1,1]]})",
      R"({"knots": [0, 1], "control_points": [[0,0],[1,1]]})",
      R"({"degree": 1, "knots": [0, 0], "control_points": [[0,0],[1,1]]})",
      R"({"degree": 1, "knots": [0], "control_points": [[0,0]]})",
      R"({"degree": 1, "knots": [0, 1, 2], "control_points": [[0,0],[1,1]]})",
      R"({"degree": 1, "knots": [0, 1], "control_points": [[0,0],[1,1,1]]})",
      R"({"degree": 1, "knots": [0, 1], "control_points": [[0],[1]]})",
      R"({"degree": 1, "knots": [0, 1], "control_points": [[0,0,0,0],[1,1,1,1]]})",
      R"({"degree": 1, "knots": [0, 1], "control_points": []})",
      R"({"degree": 1, "knots": [0, 1], "control_points": [[0,1e16],[1,1]]})",
      R"({"degree": 1, "knots": [0, 1], "control_points": [[0,1e400],[1,1]]})",
      R"({"degree": 1, "knots": [0, 1], "control_points": [[0,null],[1,1]]})",
      R"({"degree": 1, "knots": [0, 1], "control_points": [[0,NaN],[1,1]]})",
      R"({"degree": 1, "knots": [0, 1], "control_points": [[0,"1"],[1,1]]})",
      R"({"knots": [0, 1], "segments": [[[0,0]]]})",
      R"({"knots": [0, 1, 2], "segments": [[[0,0],[1,1]]]})",
      R"({"knots": [0, 1], "segments": []})",
      R"({"knots": [0, 1], "segments": [[[0,0],[1,1]]], "closed": 1})",
      // Malformed JSON, or JSON numbers spelled in ways JSON does not allow.
      R"({"degree": 1, "knots": [0, 1], "control_points": [[0,0],[1,1]],})",
      R"({"degree": 1, "knots": [0, 1], "control_points": [[0,0],[1,1]]} x)",
      R"({"degree": 1, "knots": [0, 1], "control_points": [[0,0],[1,1]])",
      R"({"degree": 1, "knots": [0, 1], "control_points": [[01,0],[1,1]]})",
      R"({"degree": 1, "knots": [0, 1], "control_points": [[+1,0],[1,1]]})",
      R"({"degree": 1, "knots": [0, 1], "control_points": [[.5,0],[1,1]]})",
      R"({"degree": 1, "knots": [0, 1], "control_points": [[1.,0],[1,1]]})",
      R"({"degree": 1, "knots": [0, 1], "control_points": [[1e,0],[1,1]]})",
      R"({"degree": 1, "knots": [0, 1], "control_points": [[-,0],[1,1]]})",
      "\xef\xbb\xbf{\"degree\": 1, \"knots\": [0, 1], \"control_points\": [[0,0],[1,1]]}",
      R"([1, 2])",
      R"({})",
      "",
  };
  for (const char* text : texts) EXPECT_FALSE(readPlainSpline(text).has_value()) << text;
}

TEST(PlainSpline, ReadsWhatFitWritesForTenThousandSegments) {
  // The output of `fit` (io/fit_io.cpp's splineJson) is the shape this reader exists for.
  std::string text = "{\"degree\": 3, \"closed\": false, \"knots\": [";
  const int n = 10000;
  for (int i = 0; i <= n; ++i) {
    if (i > 0) text += ", ";
    text += std::to_string(i);
    text += ".25";
  }
  text += "], \"control_points\": [";
  std::mt19937 rng(9);
  for (int i = 0; i <= 3 * n; ++i) {
    char b[80];
    std::snprintf(b, sizeof b, "%s[%.17g, %.17g]", i ? ", " : "", randomCoordinate(rng), randomCoordinate(rng));
    text += b;
  }
  text += "]}";
  expectSameSpline(text);
}

}  // namespace
}  // namespace continuum::core
