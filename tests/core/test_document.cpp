// Tests of the document model (core/document.hpp): enum names, ids, and the spline of a curve.
#include <gtest/gtest.h>

#include "core/document.hpp"

namespace continuum::core {
namespace {

TEST(DocumentEnums, NamesReadBack) {
  for (KnotMode m : {KnotMode::C0, KnotMode::G1, KnotMode::C1, KnotMode::G2, KnotMode::C2}) {
    EXPECT_EQ(parseKnotMode(name(m)), m) << name(m);
  }
  for (CurveKind k : {CurveKind::Handles, CurveKind::Interpolate}) EXPECT_EQ(parseCurveKind(name(k)), k);
  for (Parameterization p : {Parameterization::Uniform, Parameterization::Chordal, Parameterization::Centripetal,
                             Parameterization::Foley, Parameterization::Affine}) {
    EXPECT_EQ(parseParameterization(name(p)), p) << name(p);
  }
  for (EndCondition e : {EndCondition::Natural, EndCondition::Bessel, EndCondition::Clamped, EndCondition::NotAKnot,
                         EndCondition::Quadratic}) {
    EXPECT_EQ(parseEndCondition(name(e)), e) << name(e);
  }
}

TEST(DocumentEnums, FileNamesAndAliases) {
  EXPECT_STREQ(name(KnotMode::G2), "g2");
  EXPECT_STREQ(name(CurveKind::Interpolate), "interpolate");
  EXPECT_STREQ(name(Parameterization::Affine), "affine");
  EXPECT_STREQ(name(EndCondition::NotAKnot), "not-a-knot");
  EXPECT_EQ(parseParameterization("nielson"), Parameterization::Affine);
  EXPECT_EQ(parseEndCondition("not_a_knot"), EndCondition::NotAKnot);
  EXPECT_EQ(parseKnotMode("C1"), std::nullopt);  // names are lower case
  EXPECT_EQ(parseKnotMode("c3"), std::nullopt);
  EXPECT_EQ(parseCurveKind(""), std::nullopt);
  EXPECT_EQ(parseEndCondition("periodic"), std::nullopt);
}

TEST(DocumentIds, NextIdIsOneMoreThanTheLargestOfCurvesAndKnots) {
  Document d;
  EXPECT_EQ(d.nextId(), 1);
  Curve c;
  c.id = 3;
  c.knots.push_back(Knot{.id = 7});
  c.knots.push_back(Knot{.id = 2});
  d.curves.push_back(c);
  EXPECT_EQ(d.nextId(), 8);
  d.curves[0].id = 12;
  EXPECT_EQ(d.nextId(), 13);
}

Curve threeKnots(bool closed) {
  Curve c;
  c.closed = closed;
  c.knots = {Knot{.id = 1, .p = {0, 0}, .in = {-1, 0}, .out = {1, 0}, .t = 0},
             Knot{.id = 2, .p = {3, 1}, .in = {2, 1}, .out = {4, 1}, .t = 2},
             Knot{.id = 3, .p = {6, 0}, .in = {5, -1}, .out = {7, 1}, .t = 5}};
  c.tClose = 9;
  return c;
}

TEST(DocumentToSpline, OpenCurveSegmentsRunKnotOutInKnot) {
  const BezierSpline2 s = toSpline(threeKnots(false));
  EXPECT_FALSE(s.closed);
  ASSERT_EQ(s.segments.size(), 2u);
  EXPECT_EQ(s.knots, (std::vector<double>{0, 2, 5}));
  EXPECT_EQ(s.segments[0].p, (std::vector<Vec2>{{0, 0}, {1, 0}, {2, 1}, {3, 1}}));
  EXPECT_EQ(s.segments[1].p, (std::vector<Vec2>{{3, 1}, {4, 1}, {5, -1}, {6, 0}}));
}

TEST(DocumentToSpline, ClosedCurveAddsTheClosingSegment) {
  const BezierSpline2 s = toSpline(threeKnots(true));
  EXPECT_TRUE(s.closed);
  ASSERT_EQ(s.segments.size(), 3u);
  EXPECT_EQ(s.knots, (std::vector<double>{0, 2, 5, 9}));
  EXPECT_EQ(s.segments[2].p, (std::vector<Vec2>{{6, 0}, {7, 1}, {-1, 0}, {0, 0}}));
}

TEST(DocumentToSpline, TooFewKnotsGiveNoSegments) {
  Curve c;
  c.knots = {Knot{.id = 1, .t = 0}};
  EXPECT_TRUE(toSpline(c).segments.empty());
  EXPECT_TRUE(toSpline(Curve{}).segments.empty());
}

TEST(DocumentValue, CopiesCompareEqual) {
  Document d;
  d.curves.push_back(threeKnots(true));
  Document e = d;
  EXPECT_EQ(d, e);
  e.curves[0].knots[1].mode = KnotMode::G2;
  EXPECT_NE(d, e);
}

}  // namespace
}  // namespace continuum::core
