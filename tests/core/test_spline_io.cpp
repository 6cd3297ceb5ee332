// Tests of the `check` spline JSON (parseSpline) and of check's report (checkReportJson), FORMAT.md `check`.
// Expected values are written out by hand from the inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include "core/io/spline_io.hpp"

namespace continuum::core {
namespace {

std::string errorOf(std::string_view text) {
  const auto r = parseSpline(text);
  EXPECT_FALSE(r.ok()) << "accepted: " << text;
  if (r.ok()) return "";
  // The CLI prefixes the verb; the library's messages never carry it.
  EXPECT_NE(r.error().message.rfind("check:", 0), 0u) << r.error().message;
  return r.error().message;
}

TEST(SplineIoParse, ControlPointsFormSharesEndPoints) {
  const auto r = parseSpline(
      R"({"degree": 3, "knots": [0, 1, 3], "control_points": [[0,0],[1,1],[2,1],[3,0],[4,-1],[5,-1],[6,0]]})");
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_TRUE(std::holds_alternative<BezierSpline2>(*r));
  const auto& s = std::get<BezierSpline2>(*r);
  EXPECT_FALSE(s.closed);  // `closed` defaults to false
  ASSERT_EQ(s.segments.size(), 2u);
  EXPECT_EQ(s.knots, (std::vector<double>{0, 1, 3}));
  EXPECT_EQ(s.segments[0].p, (std::vector<Vec2>{{0, 0}, {1, 1}, {2, 1}, {3, 0}}));
  EXPECT_EQ(s.segments[1].p, (std::vector<Vec2>{{3, 0}, {4, -1}, {5, -1}, {6, 0}}));
}

TEST(SplineIoParse, ControlPointsFormLinearClosed) {
  const auto r = parseSpline(R"({"degree": 1, "knots": [0, 1, 2, 3], "control_points": [[0,0],[1,0],[0,1],[0,0]],
                                 "closed": true})");
  ASSERT_TRUE(r.ok()) << r.error().message;
  const auto& s = std::get<BezierSpline2>(*r);
  EXPECT_TRUE(s.closed);
  ASSERT_EQ(s.segments.size(), 3u);
  EXPECT_EQ(s.segments[2].p, (std::vector<Vec2>{{0, 1}, {0, 0}}));
}

TEST(SplineIoParse, SegmentsFormMixedDegreesAndGaps) {
  const auto r = parseSpline(R"({"knots": [0, 0.5, 2], "segments": [[[0,0],[1,2],[2,0]], [[2.5,0],[3,1],[4,1],[5,0]]],
                                 "extra": "ignored"})");
  ASSERT_TRUE(r.ok()) << r.error().message;
  const auto& s = std::get<BezierSpline2>(*r);
  ASSERT_EQ(s.segments.size(), 2u);
  EXPECT_EQ(s.segments[0].degree(), 2);
  EXPECT_EQ(s.segments[1].degree(), 3);
  EXPECT_EQ(s.segments[1].p[0], Vec2(2.5, 0));
  EXPECT_EQ(s.knots, (std::vector<double>{0, 0.5, 2}));
}

TEST(SplineIoParse, ThreeDimensionalPoints) {
  const auto r = parseSpline(R"({"degree": 2, "knots": [0, 1], "control_points": [[0,0,0],[1,1,1],[2,0,3]]})");
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_TRUE(std::holds_alternative<BezierSpline3>(*r));
  EXPECT_EQ(std::get<BezierSpline3>(*r).segments[0].p[2], Vec3(2, 0, 3));
}

TEST(SplineIoParse, IntegralNumbersWithFractionReadTheSame) {
  const auto a = parseSpline(R"({"degree": 1, "knots": [0, 1], "control_points": [[0,0],[1,2]]})");
  const auto b = parseSpline(R"({"degree": 1.0, "knots": [0.0, 1.0], "control_points": [[0.0,0.0],[1.0,2.0]]})");
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(std::get<BezierSpline2>(*a).segments, std::get<BezierSpline2>(*b).segments);
  EXPECT_EQ(std::get<BezierSpline2>(*a).knots, std::get<BezierSpline2>(*b).knots);
}

TEST(SplineIoErrors, ControlPointCountMismatchNamesTheCounts) {
  // 3 knots = 2 segments of degree 3 need 7 points; 8 are given.
  const std::string m = errorOf(
      R"({"degree": 3, "knots": [0, 1, 2], "control_points": [[0,0],[1,1],[2,1],[3,0],[4,-1],[5,-1],[6,0],[7,0]]})");
  EXPECT_NE(m.find("8 points"), std::string::npos) << m;
  EXPECT_NE(m.find("degree 3"), std::string::npos) << m;
  EXPECT_NE(m.find("3 knots"), std::string::npos) << m;
  EXPECT_NE(m.find("= 7"), std::string::npos) << m;
}

TEST(SplineIoErrors, SegmentsKnotCountMismatch) {
  const std::string m = errorOf(R"({"knots": [0, 1, 2], "segments": [[[0,0],[1,1]]]})");
  EXPECT_NE(m.find("knots has 3 entries"), std::string::npos) << m;
  EXPECT_NE(m.find("1 segments need 2"), std::string::npos) << m;
}

TEST(SplineIoErrors, NonIncreasingKnotsNameTheIndex) {
  const std::string m = errorOf(R"({"degree": 1, "knots": [0, 1.5, 1.5], "control_points": [[0,0],[1,1],[2,0]]})");
  EXPECT_NE(m.find("knots[2]"), std::string::npos) << m;
  EXPECT_NE(m.find("does not increase"), std::string::npos) << m;
  const std::string d = errorOf(R"({"degree": 1, "knots": [2, 1], "control_points": [[0,0],[1,1]]})");
  EXPECT_NE(d.find("knots[1] = 1 does not increase (after 2)"), std::string::npos) << d;
}

TEST(SplineIoErrors, OverflowingNumberIsRefused) {
  // 1e400 does not fit a double: parsers turn it into infinity (nlohmann refuses it while parsing).
  const std::string m = errorOf(R"({"degree": 1, "knots": [0, 1], "control_points": [[0,0],[1e400,1]]})");
  EXPECT_NE(m.find("1e400"), std::string::npos) << m;
  EXPECT_NE(m.find("line 1, column 58"), std::string::npos) << m;  // where the literal starts
}

TEST(SplineIoErrors, NullWhereANumberBelongs) {
  const std::string m = errorOf(R"({"degree": 1, "knots": [0, 1], "control_points": [[0,0],[null,1]]})");
  EXPECT_NE(m.find("control_points[1][0]"), std::string::npos) << m;
  EXPECT_NE(m.find("null"), std::string::npos) << m;
  const std::string k = errorOf(R"({"degree": 1, "knots": [0, null], "control_points": [[0,0],[1,1]]})");
  EXPECT_NE(k.find("knots[1]"), std::string::npos) << k;
}

TEST(SplineIoErrors, NumbersBeyondTheLimitAreRefused) {
  const std::string m = errorOf(R"({"knots": [0, 1], "segments": [[[0,0],[2e15,1]]]})");
  EXPECT_NE(m.find("segments[0][1][0]"), std::string::npos) << m;
  EXPECT_NE(m.find("1e15"), std::string::npos) << m;
  errorOf(R"({"knots": [0, 1], "segments": [[[0,0],["1",1]]]})");
  errorOf(R"({"knots": [0, 1], "segments": [[[0,0],[true,1]]]})");
}

TEST(SplineIoErrors, MixedDimensionsNameBothPoints) {
  const std::string m = errorOf(R"({"degree": 1, "knots": [0, 1, 2], "control_points": [[0,0],[1,1],[2,0,1]]})");
  EXPECT_NE(m.find("control_points[2] has 3 coordinates but control_points[0] has 2"), std::string::npos) << m;
  const std::string s = errorOf(R"({"knots": [0, 1, 2], "segments": [[[0,0,0],[1,1,1]], [[1,1],[2,2]]]})");
  EXPECT_NE(s.find("segments[1][0]"), std::string::npos) << s;
}

TEST(SplineIoErrors, DegreeMustBeAPositiveInteger) {
  EXPECT_NE(errorOf(R"({"degree": 0, "knots": [0, 1], "control_points": [[0,0]]})").find("degree"), std::string::npos);
  EXPECT_NE(errorOf(R"({"degree": 2.5, "knots": [0, 1], "control_points": [[0,0],[1,1]]})").find("degree"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"knots": [0, 1], "control_points": [[0,0],[1,1]]})").find("missing field degree"),
            std::string::npos);
}

TEST(SplineIoErrors, SegmentNeedsTwoPoints) {
  const std::string m = errorOf(R"({"knots": [0, 1, 2], "segments": [[[0,0],[1,1]], [[1,1]]]})");
  EXPECT_NE(m.find("segments[1] has 1 point"), std::string::npos) << m;
}

TEST(SplineIoErrors, ShapeOfTheInput) {
  EXPECT_NE(errorOf(R"({"knots": [0, 1]})").find("control_points or segments"), std::string::npos);
  EXPECT_NE(errorOf(R"({"knots": [0, 1], "segments": [], "control_points": []})").find("not both"), std::string::npos);
  EXPECT_NE(errorOf(R"([1, 2])").find("object"), std::string::npos);
  EXPECT_NE(errorOf(R"({"knots": [0], "segments": [[[0,0],[1,1]]]})").find("at least 2"), std::string::npos);
  EXPECT_NE(errorOf(R"({"degree": 1, "knots": [0, 1], "control_points": [[0,0],[1,1]], "closed": 1})").find("closed"),
            std::string::npos);
  const std::string j = errorOf(R"({"degree": 1, "knots": [0, 1],)");
  EXPECT_NE(j.find("not valid JSON"), std::string::npos) << j;
  EXPECT_NE(j.find("line 1"), std::string::npos) << j;
}

TEST(SplineIoReport, ParsesBackWithNullsForAbsentValues) {
  std::vector<JointReport> joints(2);
  joints[0].index = 0;
  joints[0].C = -1;
  joints[0].G = -1;
  joints[0].positionGap = 0.1;  // not exactly representable: must still read back to the same double
  joints[1].index = 1;
  joints[1].C = 1;
  joints[1].G = 2;
  joints[1].positionGap = 0.0;
  joints[1].tangentAngle = 1e-300;
  joints[1].speedRatio = 2.0 / 3.0;
  joints[1].curvatureJump = 3.5;
  const std::string text = checkReportJson(1e-8, joints);
  const auto j = nlohmann::json::parse(text);
  EXPECT_EQ(j.at("tolerance").get<double>(), 1e-8);
  ASSERT_EQ(j.at("joints").size(), 2u);
  const auto& a = j["joints"][0];
  EXPECT_EQ(a.at("index"), 0);
  EXPECT_EQ(a.at("C"), -1);
  EXPECT_EQ(a.at("G"), -1);
  EXPECT_EQ(a.at("position_gap").get<double>(), 0.1);
  ASSERT_TRUE(a.contains("tangent_angle"));
  EXPECT_TRUE(a["tangent_angle"].is_null());
  ASSERT_TRUE(a.contains("speed_ratio"));
  EXPECT_TRUE(a["speed_ratio"].is_null());
  ASSERT_TRUE(a.contains("curvature_jump"));
  EXPECT_TRUE(a["curvature_jump"].is_null());
  const auto& b = j["joints"][1];
  EXPECT_EQ(b.at("index"), 1);
  EXPECT_EQ(b.at("C"), 1);
  EXPECT_EQ(b.at("G"), 2);
  EXPECT_EQ(b.at("position_gap").get<double>(), 0.0);
  EXPECT_EQ(b.at("tangent_angle").get<double>(), 1e-300);
  EXPECT_EQ(b.at("speed_ratio").get<double>(), 2.0 / 3.0);
  EXPECT_EQ(b.at("curvature_jump").get<double>(), 3.5);
}

TEST(SplineIoReport, KeysInOrderAndNoJoints) {
  std::vector<JointReport> joints(1);
  joints[0].index = 1;
  joints[0].C = 2;
  joints[0].G = 2;
  joints[0].positionGap = 0.5;
  joints[0].tangentAngle = 0.0;
  joints[0].speedRatio = 1.0;
  joints[0].curvatureJump = 0.25;
  EXPECT_EQ(checkReportJson(1e-8, joints),
            "{\"tolerance\": 1e-08, \"joints\": [\n  {\"index\": 1, \"C\": 2, \"G\": 2, \"position_gap\": 0.5, "
            "\"tangent_angle\": 0, \"speed_ratio\": 1, \"curvature_jump\": 0.25}\n]}");
  const auto empty = nlohmann::json::parse(checkReportJson(0.5, {}));
  EXPECT_EQ(empty.at("tolerance").get<double>(), 0.5);
  EXPECT_TRUE(empty.at("joints").is_array());
  EXPECT_TRUE(empty.at("joints").empty());
}

TEST(SplineIoReport, NonFiniteMeasurementsBecomeNull) {
  // A measurement that overflowed (knots 1e-300 apart) is written as undefined, never as invalid JSON.
  std::vector<JointReport> joints(1);
  joints[0].index = 1;
  joints[0].speedRatio = std::numeric_limits<double>::infinity();
  joints[0].curvatureJump = std::numeric_limits<double>::quiet_NaN();
  const auto j = nlohmann::json::parse(checkReportJson(1e-8, joints));
  EXPECT_TRUE(j["joints"][0]["speed_ratio"].is_null());
  EXPECT_TRUE(j["joints"][0]["curvature_jump"].is_null());
}

}  // namespace
}  // namespace continuum::core
