// The document operations of core/edit.hpp: what each does by hand (ids, t, the shape kept where it must be,
// velocities kept by the Δ rescalings), the report it fills, and that every refusal leaves the document
// equal to what it was.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include <glm/geometric.hpp>

#include "core/continuity.hpp"
#include "core/edit.hpp"
#include "core/interpolation.hpp"
#include "core/io/document_io.hpp"
#include "core/parameterization.hpp"
#include "mode_orders.hpp"

namespace continuum::core {
namespace {

Knot knotAt(std::int64_t id, Vec2 p, Vec2 in, Vec2 out, double t, KnotMode mode) {
  Knot k;
  k.id = id;
  k.p = p;
  k.in = in;
  k.out = out;
  k.t = t;
  k.mode = mode;
  return k;
}

/// Curve 1 (open, knots 2..6, mixed modes, uneven t) and curve 7 (open, knots 8..10); every mode holds.
Document sampleDocument() {
  Document d;
  Curve a;
  a.id = 1;
  a.knots = {knotAt(2, {0, 0}, {-0.3, 0}, {0.3, 0.3}, 0, KnotMode::C0),
             knotAt(3, {1, 1}, {0.7, 1}, {1.6, 1}, 1, KnotMode::C1),
             knotAt(4, {2.5, 0.5}, {2.2, 0.8}, {2.8, 0.2}, 3, KnotMode::G1),
             knotAt(5, {3.5, -0.5}, {3.2, -0.4}, {4.4, -0.8}, 3.5, KnotMode::C1),
             knotAt(6, {5, 0}, {4.6, -0.3}, {5.3, 0}, 5, KnotMode::C0)};
  Curve b;
  b.id = 7;
  b.knots = {knotAt(8, {0, 3}, {0, 3}, {0.4, 3.2}, 0, KnotMode::C0),
             knotAt(9, {1, 3.5}, {0.7, 3.5}, {1.3, 3.5}, 1, KnotMode::C1),
             knotAt(10, {2, 3}, {1.7, 3.2}, {2, 3}, 2, KnotMode::C0)};
  d.curves = {a, b};
  return d;
}

std::map<int, JointReport> jointsByKnot(const Curve& c) {
  std::map<int, JointReport> out;
  for (const JointReport& r : classifyJoints(toSpline(c))) out[r.index] = r;
  return out;
}

/// Every joint of every curve holds its mode unless the report names its knot.
void expectModesHold(const Document& d, const EditReport& r) {
  for (const Curve& c : d.curves) {
    if (c.kind != CurveKind::Handles) continue;
    for (const auto& [j, rep] : jointsByKnot(c)) {
      bool named = false;
      for (const auto& g : r.degradations) named |= g.knot == c.knots[j].id;
      if (!named) {
        EXPECT_TRUE(modeHolds(c.knots[j].mode, rep)) << "curve " << c.id << " knot " << c.knots[j].id;
      }
    }
  }
}

double extentOf(const Curve& c) {
  Box<2> box;
  for (const Knot& k : c.knots) {
    box.add(k.p);
    box.add(k.in);
    box.add(k.out);
  }
  return box.extent();
}

/// The largest distance between the two curves at `count` parameters evenly spread over [t_first, t_end].
double shapeDistance(const Curve& a, const Curve& b, int count = 1000) {
  const BezierSpline2 sa = toSpline(a), sb = toSpline(b);
  const double t0 = sa.knots.front(), t1 = sa.knots.back();
  double worst = 0.0;
  for (int i = 0; i <= count; ++i) {
    const double t = t0 + (t1 - t0) * i / count;
    worst = std::max(worst, glm::length(evaluate(sa, t) - evaluate(sb, t)));
  }
  return worst;
}

const Curve& curveById(const Document& d, std::int64_t id) {
  return d.curves[*findCurve(d, id)];
}

/// The velocity dx/dt at an end of segment i: y'(u) / Δ (MATH.md §2, core::Bezier derivative).
Vec2 velocity(const Curve& c, int segment, double u) {
  const BezierSpline2 s = toSpline(c);
  return derivative(s.segments[segment], u, 1) / s.delta(segment);
}

// ---- Lookups --------------------------------------------------------------------------------------------

TEST(EditLookup, FindsKnotsAndCurvesAndChecksNumbers) {
  Document d = sampleDocument();
  expectModesHold(d, {});  // the sample itself
  auto loc = findKnot(d, 9);
  ASSERT_TRUE(loc);
  EXPECT_EQ(loc->curve, 1);
  EXPECT_EQ(loc->knot, 1);
  EXPECT_FALSE(findKnot(d, 1));  // a curve id is not a knot
  EXPECT_EQ(findCurve(d, 7), 1);
  EXPECT_FALSE(findCurve(d, 8));
  EXPECT_TRUE(allFinite(d));
  d.curves[0].knots[2].out.x = NAN;
  EXPECT_FALSE(allFinite(d));
  d.curves[0].knots[2].out.x = 2e15;
  EXPECT_FALSE(allFinite(d));
}

// ---- addCurve -------------------------------------------------------------------------------------------

TEST(EditAddCurve, AssignsIdsCurveFirstAndEnforces) {
  Document d = sampleDocument();
  Curve c;
  c.knots = {knotAt(0, {0, -2}, {0, -2}, {0.5, -1.5}, 0, KnotMode::C0),
             knotAt(0, {1, -2}, {0.5, -2.2}, {1.2, -2.3}, 1, KnotMode::G1),  // not aligned: enforce aligns it
             knotAt(0, {2, -2}, {1.6, -2}, {2, -2}, 2, KnotMode::C0)};
  auto r = addCurve(d, c);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->created, (std::vector<std::int64_t>{11, 12, 13, 14}));
  EXPECT_EQ(r->curvesTouched, std::vector<std::int64_t>{11});
  ASSERT_EQ(d.curves.size(), 3u);
  const Curve& added = d.curves.back();  // drawn on top
  EXPECT_EQ(added.id, 11);
  EXPECT_EQ(added.knots[1].id, 13);
  EXPECT_GE(jointsByKnot(added)[1].G, 1);
  EXPECT_TRUE(validateDocument(d).ok());
}

TEST(EditAddCurve, RefusalsChangeNothing) {
  Document d = sampleDocument();
  const Document before = d;
  Curve one;
  one.knots = {knotAt(0, {0, 0}, {0, 0}, {0, 0}, 0, KnotMode::C0)};
  EXPECT_FALSE(addCurve(d, one).ok());
  Curve backwards;
  backwards.knots = {knotAt(0, {0, 0}, {0, 0}, {0, 0}, 1, KnotMode::C0),
                     knotAt(0, {1, 0}, {1, 0}, {1, 0}, 0, KnotMode::C0)};
  EXPECT_FALSE(addCurve(d, backwards).ok());
  Curve closedTwo = backwards;
  closedTwo.closed = true;
  closedTwo.knots[0].t = -1;
  closedTwo.tClose = 3;
  EXPECT_FALSE(addCurve(d, closedTwo).ok());
  Curve badStyle = backwards;
  badStyle.knots[0].t = -1;
  badStyle.style.width = -1;
  EXPECT_FALSE(addCurve(d, badStyle).ok());
  EXPECT_EQ(d, before);
}

// ---- appendKnot (the pen) -------------------------------------------------------------------------------

TEST(EditAppendKnot, ClickAndClickDrag) {
  Document d = sampleDocument();
  // A click: C0, handles on the knot, t = t_prev + chord.
  auto r = appendKnot(d, 7, false, {3, 3}, std::nullopt);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->created, std::vector<std::int64_t>{11});
  const Curve& c = curveById(d, 7);
  ASSERT_EQ(c.knots.size(), 4u);
  EXPECT_EQ(c.knots[3].id, 11);
  EXPECT_EQ(c.knots[3].mode, KnotMode::C0);
  EXPECT_EQ(c.knots[3].in, Vec2(3, 3));
  EXPECT_EQ(c.knots[3].out, Vec2(3, 3));
  EXPECT_EQ(c.knots[3].t, 2.0 + 1.0);
  // A click-drag: C1, out at the handle, in its mirror.
  r = appendKnot(d, 7, false, {4, 4}, Vec2(4.5, 4));
  ASSERT_TRUE(r.ok()) << r.error().message;
  {
    const Knot& k = curveById(d, 7).knots[4];
    EXPECT_EQ(k.mode, KnotMode::C1);
    EXPECT_EQ(k.out, Vec2(4.5, 4));
    EXPECT_EQ(k.in, Vec2(3.5, 4));
    EXPECT_EQ(k.t, 3.0 + std::sqrt(2.0));
  }
  // The next knot: the drawn segment stays bit for bit, the handle towards the new knot gets its C1 length.
  const Curve drawn = curveById(d, 7);
  r = appendKnot(d, 7, false, {6, 4}, std::nullopt);
  ASSERT_TRUE(r.ok()) << r.error().message;
  const Curve& after = curveById(d, 7);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(after.knots[i], drawn.knots[i]) << i;
  EXPECT_EQ(after.knots[4].in, drawn.knots[4].in);
  EXPECT_EQ(after.knots[4].p, drawn.knots[4].p);
  // C1 at knot 4: (p - in) / Δ_in = (out - p) / Δ_out.
  const double dIn = after.knots[4].t - after.knots[3].t, dOut = after.knots[5].t - after.knots[4].t;
  EXPECT_NEAR(dOut, 2.0, 1e-15);
  const Vec2 vIn = (after.knots[4].p - after.knots[4].in) / dIn, vOut = (after.knots[4].out - after.knots[4].p) / dOut;
  EXPECT_NEAR(glm::length(vIn - vOut), 0.0, 1e-15);
  EXPECT_GE(jointsByKnot(after)[4].C, 1);
  expectModesHold(d, *r);
}

TEST(EditAppendKnot, AtStartTheTGoesDown) {
  Document d = sampleDocument();
  auto r = appendKnot(d, 7, true, {-3, -1}, Vec2(-3.5, -1));
  ASSERT_TRUE(r.ok()) << r.error().message;
  const Curve& c = curveById(d, 7);
  EXPECT_EQ(c.knots[0].id, 11);
  EXPECT_EQ(c.knots[0].t, 0.0 - 5.0);        // chord to (0, 3) is 5
  EXPECT_EQ(c.knots[0].in, Vec2(-3.5, -1));  // the side of travel is in when appending at the start
  EXPECT_EQ(c.knots[0].out, Vec2(-2.5, -1));
  EXPECT_EQ(c.knots[1].out, Vec2(0.4, 3.2));  // the drawn side of the old first knot stays
}

TEST(EditAppendKnot, RefusalsChangeNothing) {
  Document d = sampleDocument();
  ASSERT_TRUE(setClosed(d, 1, true).ok());
  const Document before = d;
  auto r = appendKnot(d, 7, false, {2, 3}, std::nullopt);  // coincides with the end knot 10
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("knot 10"), std::string::npos) << r.error().message;
  EXPECT_FALSE(appendKnot(d, 1, false, {9, 9}, std::nullopt).ok());  // closed
  EXPECT_FALSE(appendKnot(d, 99, false, {9, 9}, std::nullopt).ok());
  EXPECT_FALSE(appendKnot(d, 7, false, {NAN, 9}, std::nullopt).ok());
  EXPECT_FALSE(appendKnot(d, 7, false, {9, 9}, Vec2(2e15, 0)).ok());
  EXPECT_EQ(d, before);
}

// ---- insertKnot -----------------------------------------------------------------------------------------

TEST(EditInsertKnot, KeepsTheShapeAndSplitsTheInterval) {
  for (bool closed : {false, true}) {
    Document d = sampleDocument();
    if (closed) {
      ASSERT_TRUE(setClosed(d, 1, true).ok());
    }
    const Curve before = curveById(d, 1);
    const int segment = closed ? 4 : 1;  // the closing segment when closed
    const double u = 0.3;
    auto r = insertKnot(d, 1, segment, u);
    ASSERT_TRUE(r.ok()) << r.error().message;
    const Curve& after = curveById(d, 1);
    ASSERT_EQ(after.knots.size(), before.knots.size() + 1);
    const Knot& k = after.knots[segment + 1];
    EXPECT_EQ(r->created, std::vector<std::int64_t>{k.id});
    const double t0 = before.knots[segment].t;
    const double t1 = closed ? before.tClose : before.knots[segment + 1].t;
    EXPECT_EQ(k.t, t0 + u * (t1 - t0));
    EXPECT_EQ(k.mode, KnotMode::C1);
    const double extent = extentOf(before), distance = shapeDistance(before, after);
    std::printf("insert (%s): shape moved %.3g, bound %.3g\n", closed ? "closed" : "open", distance, 1e-12 * extent);
    EXPECT_LE(distance, 1e-12 * extent);
    expectModesHold(d, *r);
    EXPECT_GE(jointsByKnot(after)[segment + 1].C, 2);  // inside a cubic: C-infinity
  }
}

TEST(EditInsertKnot, BetweenC2KnotsTheNewKnotIsC2) {
  Document d = sampleDocument();
  ASSERT_TRUE(setMode(d, std::vector<std::int64_t>{3, 4, 5}, KnotMode::C2).ok());
  const Curve before = curveById(d, 1);
  auto r = insertKnot(d, 1, 1, 0.5);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(curveById(d, 1).knots[2].mode, KnotMode::C2);
  EXPECT_LE(shapeDistance(before, curveById(d, 1)), 1e-12 * extentOf(before));
}

TEST(EditInsertKnot, RefusalsChangeNothing) {
  Document d = sampleDocument();
  const Document before = d;
  EXPECT_FALSE(insertKnot(d, 1, 0, 0.0).ok());
  EXPECT_FALSE(insertKnot(d, 1, 0, 1.0).ok());
  EXPECT_FALSE(insertKnot(d, 1, 0, NAN).ok());
  EXPECT_FALSE(insertKnot(d, 1, 4, 0.5).ok());  // open: segments 0..3
  EXPECT_FALSE(insertKnot(d, 1, -1, 0.5).ok());
  EXPECT_FALSE(insertKnot(d, 5, 0, 0.5).ok());
  EXPECT_EQ(d, before);
}

// ---- deleteKnots ----------------------------------------------------------------------------------------

TEST(EditDeleteKnots, MergedIntervalKeepsTheNeighboursVelocities) {
  for (KnotMode neighbours : {KnotMode::C1, KnotMode::G2}) {
    Document d = sampleDocument();
    ASSERT_TRUE(setMode(d, std::vector<std::int64_t>{3, 5}, neighbours).ok());
    const Curve before = curveById(d, 1);
    // Velocities leaving knot 3 (index 1) and arriving at knot 5 (index 3), before deleting knot 4.
    const Vec2 leaving = velocity(before, 1, 0.0), arriving = velocity(before, 2, 1.0);
    auto r = deleteKnots(d, std::vector<std::int64_t>{4});
    ASSERT_TRUE(r.ok()) << r.error().message;
    const Curve& after = curveById(d, 1);
    ASSERT_EQ(after.knots.size(), 4u);
    EXPECT_EQ(after.knots[2].t - after.knots[1].t, (3.0 - 1.0) + (3.5 - 3.0));  // merged Δ
    EXPECT_NEAR(glm::length(velocity(after, 1, 0.0) - leaving), 0.0, 1e-14 * glm::length(leaving)) << name(neighbours);
    EXPECT_NEAR(glm::length(velocity(after, 1, 1.0) - arriving), 0.0, 1e-14 * glm::length(arriving))
        << name(neighbours);
    EXPECT_EQ(r->curvesTouched, std::vector<std::int64_t>{1});
    expectModesHold(d, *r);
  }
}

TEST(EditDeleteKnots, EndsDropTheirSegmentAndShortCurvesGoOrOpen) {
  Document d = sampleDocument();
  auto r = deleteKnots(d, std::vector<std::int64_t>{2, 10});  // the first knot of curve 1, the last of curve 7
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(curveById(d, 1).knots.front().id, 3);
  EXPECT_EQ(curveById(d, 1).knots.front().in, Vec2(0.7, 1));  // kept though unused
  EXPECT_EQ(curveById(d, 7).knots.size(), 2u);
  // Curve 7 left with one knot goes.
  r = deleteKnots(d, std::vector<std::int64_t>{9});
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(findCurve(d, 7));
  EXPECT_EQ(r->curvesTouched, std::vector<std::int64_t>{7});
  // A closed curve left with two knots is opened.
  Document e = sampleDocument();
  ASSERT_TRUE(setClosed(e, 1, true).ok());
  r = deleteKnots(e, std::vector<std::int64_t>{3, 4, 5});
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_FALSE(curveById(e, 1).closed);
  EXPECT_EQ(curveById(e, 1).knots.size(), 2u);
  EXPECT_TRUE(validateDocument(e).ok());
}

TEST(EditDeleteKnots, FirstKnotOfAClosedCurve) {
  Document d = sampleDocument();
  ASSERT_TRUE(setClosed(d, 1, true).ok());
  const Curve before = curveById(d, 1);
  const double period = before.tClose - before.knots[0].t;
  const Vec2 leaving = velocity(before, 4, 0.0), arriving = velocity(before, 0, 1.0);  // around knot 2
  auto r = deleteKnots(d, std::vector<std::int64_t>{2});
  ASSERT_TRUE(r.ok()) << r.error().message;
  const Curve& after = curveById(d, 1);
  ASSERT_EQ(after.knots.size(), 4u);
  EXPECT_EQ(after.knots[0].id, 3);
  EXPECT_EQ(after.tClose, after.knots[0].t + period);  // the period is kept
  EXPECT_NEAR(glm::length(velocity(after, 3, 0.0) - leaving), 0.0, 1e-14 * glm::length(leaving));
  EXPECT_NEAR(glm::length(velocity(after, 3, 1.0) - arriving), 0.0, 1e-14 * glm::length(arriving));
}

TEST(EditDeleteKnots, UnknownIdChangesNothing) {
  Document d = sampleDocument();
  const Document before = d;
  auto r = deleteKnots(d, std::vector<std::int64_t>{3, 42});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("knot 42"), std::string::npos);
  EXPECT_EQ(d, before);
}

// ---- setMode --------------------------------------------------------------------------------------------

TEST(EditSetMode, EveryModeHoldsAfterwards) {
  for (KnotMode m : {KnotMode::C0, KnotMode::G1, KnotMode::C1, KnotMode::G2, KnotMode::C2}) {
    Document d = sampleDocument();
    auto r = setMode(d, std::vector<std::int64_t>{3, 4, 5}, m);
    ASSERT_TRUE(r.ok()) << r.error().message;
    for (std::int64_t id : {3, 4, 5}) EXPECT_EQ(d.curves[0].knots[findKnot(d, id)->knot].mode, m);
    EXPECT_EQ(r->curvesTouched, std::vector<std::int64_t>{1});
    expectModesHold(d, *r);
  }
}

TEST(EditSetMode, SmoothingACornerOfRetractedHandlesPullsThemOut) {
  Document d;
  Curve c;
  c.id = 1;
  c.knots = {knotAt(2, {0, 0}, {0, 0}, {0, 0}, 0, KnotMode::C0), knotAt(3, {3, 0}, {3, 0}, {3, 0}, 3, KnotMode::C0),
             knotAt(4, {3, 3}, {3, 3}, {3, 3}, 6, KnotMode::C0)};
  d.curves = {c};
  auto r = setMode(d, std::vector<std::int64_t>{3}, KnotMode::G1);
  ASSERT_TRUE(r.ok());
  const Knot& k = d.curves[0].knots[1];
  // Along the direction of k2 - k0 = (3, 3), a third of each chord.
  const Vec2 dir = glm::normalize(Vec2(1, 1));
  EXPECT_NEAR(glm::length(k.out - (k.p + 1.0 * dir)), 0.0, 1e-15);
  EXPECT_NEAR(glm::length(k.in - (k.p - 1.0 * dir)), 0.0, 1e-15);
  EXPECT_GE(jointsByKnot(d.curves[0])[1].G, 1);
}

TEST(EditSetMode, RefusalsChangeNothing) {
  Document d = sampleDocument();
  ASSERT_TRUE(setKind(d, 7, CurveKind::Interpolate).ok());
  const Document before = d;
  auto r = setMode(d, std::vector<std::int64_t>{3, 9}, KnotMode::G1);  // 9 is on an interpolate curve
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("knot 9"), std::string::npos);
  EXPECT_FALSE(setMode(d, std::vector<std::int64_t>{77}, KnotMode::G1).ok());
  EXPECT_EQ(d, before);
  // A C2 run reaching a clamped end without its tangent cannot be solved.
  d.curves[0].interpolation.end[0] = EndCondition::Clamped;
  const Document clamped = d;
  EXPECT_FALSE(setMode(d, std::vector<std::int64_t>{2, 3}, KnotMode::C2).ok());
  EXPECT_EQ(d, clamped);
}

// ---- breakAt and join -----------------------------------------------------------------------------------

TEST(EditBreak, OpenCurveIntoTwo) {
  Document d = sampleDocument();
  ASSERT_TRUE(setMode(d, std::vector<std::int64_t>{3, 4, 5}, KnotMode::C2).ok());
  const Curve before = curveById(d, 1);
  auto r = breakAt(d, 4);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->created, (std::vector<std::int64_t>{11, 12}));  // the new curve, then the copy of knot 4
  EXPECT_EQ(r->curvesTouched, (std::vector<std::int64_t>{1, 11}));
  EXPECT_EQ(r->modesChanged, std::vector<std::int64_t>{4});  // C2 at an end would change the runs: C1
  ASSERT_EQ(d.curves.size(), 3u);
  const Curve& a = d.curves[0];
  const Curve& b = d.curves[1];
  EXPECT_EQ(b.id, 11);
  ASSERT_EQ(a.knots.size(), 3u);
  ASSERT_EQ(b.knots.size(), 3u);
  EXPECT_EQ(a.knots.back().id, 4);
  EXPECT_EQ(b.knots.front().id, 12);
  EXPECT_EQ(b.knots.front().p, a.knots.back().p);
  EXPECT_EQ(b.knots.front().t, 3.0);
  // The two pieces are the two halves of the old shape, bit for bit.
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(toSpline(a).segments[i], toSpline(before).segments[i]);
    EXPECT_EQ(toSpline(b).segments[i], toSpline(before).segments[i + 2]);
  }
  EXPECT_TRUE(validateDocument(d).ok());
}

TEST(EditBreak, ClosedCurveOpensThere) {
  Document d = sampleDocument();
  ASSERT_TRUE(setClosed(d, 1, true).ok());
  const Curve before = curveById(d, 1);
  auto r = breakAt(d, 4);
  ASSERT_TRUE(r.ok()) << r.error().message;
  const Curve& c = curveById(d, 1);
  EXPECT_FALSE(c.closed);
  ASSERT_EQ(c.knots.size(), 6u);
  EXPECT_EQ(c.knots.front().id, 4);
  EXPECT_EQ(c.knots.back().id, r->created.front());
  EXPECT_EQ(c.knots.back().p, c.knots.front().p);
  const double period = before.tClose - before.knots[0].t;
  EXPECT_EQ(c.knots.back().t, 3.0 + period);
  EXPECT_EQ(c.knots[3].t, 0.0 + period);  // knot 2 after the wrap
  // The same segments in a new order.
  const auto sb = toSpline(before), sc = toSpline(c);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(sc.segments[i], sb.segments[(i + 2) % 5]) << i;
}

TEST(EditBreak, AtAnEndIsRefused) {
  Document d = sampleDocument();
  const Document before = d;
  auto r = breakAt(d, 6);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "knot 6 is an end of an open curve: nothing to break");
  EXPECT_FALSE(breakAt(d, 99).ok());
  EXPECT_EQ(d, before);
}

TEST(EditJoin, BreakThenJoinGivesTheCurveBack) {
  Document d = sampleDocument();
  const Document before = d;
  ASSERT_TRUE(breakAt(d, 4).ok());
  const std::int64_t copy = d.curves[1].knots.front().id;
  auto r = join(d, 4, copy);  // coincident ends merge
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->curvesTouched, (std::vector<std::int64_t>{1, 11}));
  EXPECT_EQ(d, before);
}

TEST(EditJoin, TwoCurvesWithAGapGetAStraightSegment) {
  Document d = sampleDocument();
  // The start of curve 7 (knot 8 at (0, 3)) to the start of curve 1 (knot 2 at (0, 0)): curve 1 is
  // prepended with curve 7 reversed.
  auto r = join(d, 2, 8);
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(d.curves.size(), 1u);
  const Curve& c = d.curves[0];
  EXPECT_EQ(c.id, 1);
  ASSERT_EQ(c.knots.size(), 8u);
  EXPECT_EQ(c.knots[0].id, 10);
  EXPECT_EQ(c.knots[2].id, 8);
  EXPECT_EQ(c.knots[3].id, 2);
  EXPECT_EQ(c.knots[3].t, 0.0);           // the first curve's t stay
  EXPECT_EQ(c.knots[2].t, -3.0);          // the chord (0,3)-(0,0) before it
  EXPECT_EQ(c.knots[2].out, Vec2(0, 2));  // a straight segment at thirds
  EXPECT_EQ(c.knots[3].in, Vec2(0, 1));
  EXPECT_EQ(c.knots[2].mode, KnotMode::C0);  // corners keep it straight
  EXPECT_EQ(c.knots[1].in, Vec2(1.3, 3.5));  // reversed: in and out swapped
  EXPECT_TRUE(validateDocument(d).ok());
  expectModesHold(d, *r);
}

TEST(EditJoin, OneCurveCloses) {
  Document d = sampleDocument();
  auto r = join(d, 6, 2);
  ASSERT_TRUE(r.ok()) << r.error().message;
  const Curve& c = curveById(d, 1);
  EXPECT_TRUE(c.closed);
  EXPECT_EQ(c.tClose, 5.0 + 5.0);  // t_last + chord |(5, 0) - (0, 0)|
  expectModesHold(d, *r);
}

TEST(EditJoin, RefusalsChangeNothing) {
  Document d = sampleDocument();
  const Document before = d;
  EXPECT_FALSE(join(d, 3, 8).ok());  // 3 is interior
  EXPECT_FALSE(join(d, 2, 2).ok());
  EXPECT_FALSE(join(d, 2, 999).ok());
  Document two;
  Curve c;
  c.id = 1;
  c.knots = {knotAt(2, {0, 0}, {0, 0}, {0, 0}, 0, KnotMode::C0), knotAt(3, {1, 0}, {1, 0}, {1, 0}, 1, KnotMode::C0)};
  two.curves = {c};
  const Document twoBefore = two;
  EXPECT_FALSE(join(two, 2, 3).ok());  // two knots cannot close
  EXPECT_EQ(two, twoBefore);
  EXPECT_EQ(d, before);
}

// ---- setClosed ------------------------------------------------------------------------------------------

TEST(EditSetClosed, CloseAndOpen) {
  Document d = sampleDocument();
  const Curve before = curveById(d, 1);
  auto r = setClosed(d, 1, true);
  ASSERT_TRUE(r.ok());
  const Curve& c = curveById(d, 1);
  EXPECT_TRUE(c.closed);
  EXPECT_EQ(c.tClose, 10.0);
  // The closing segment is made of the stored unused handles (both ends are C0 here).
  EXPECT_EQ(c.knots.back().out, before.knots.back().out);
  EXPECT_EQ(c.knots.front().in, before.knots.front().in);
  r = setClosed(d, 1, false);
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(curveById(d, 1).closed);
  EXPECT_EQ(curveById(d, 1).knots, before.knots);
  EXPECT_TRUE(setClosed(d, 1, false)->curvesTouched.empty());  // already open: nothing to do
  Document e = d;
  EXPECT_FALSE(setClosed(e, 12345, true).ok());
  EXPECT_EQ(e, d);
}

TEST(EditSetClosed, C1EndsRestoreTheClosingHandles) {
  Document d = sampleDocument();
  ASSERT_TRUE(setMode(d, std::vector<std::int64_t>{2, 6}, KnotMode::C1).ok());
  const Curve before = curveById(d, 1);
  ASSERT_TRUE(setClosed(d, 1, true).ok());
  const Curve& c = curveById(d, 1);
  EXPECT_EQ(c.knots.front().out, before.knots.front().out);  // drawn sides stay
  EXPECT_EQ(c.knots.back().in, before.knots.back().in);
  EXPECT_GE(jointsByKnot(c)[0].C, 1);
  EXPECT_GE(jointsByKnot(c)[4].C, 1);
}

// ---- movePoints -----------------------------------------------------------------------------------------

TEST(EditMovePoints, ASelectionMovesTogetherBitExact) {
  Document d = sampleDocument();
  const Document before = d;
  const std::vector<PointMove> moves{
      {3, KnotPart::Point, {1.1, 1.2}}, {4, KnotPart::Out, {3.0, 0.1}}, {9, KnotPart::Point, {1.5, 3.75}}};
  auto r = movePoints(d, moves);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->curvesTouched, (std::vector<std::int64_t>{1, 7}));
  EXPECT_EQ(d.curves[0].knots[1].p, Vec2(1.1, 1.2));
  EXPECT_EQ(d.curves[0].knots[2].out, Vec2(3.0, 0.1));
  EXPECT_EQ(d.curves[1].knots[1].p, Vec2(1.5, 3.75));
  // A moved knot carries its handles by the same offset (C1 holds that way).
  const Vec2 offset = Vec2(1.1, 1.2) - before.curves[0].knots[1].p;
  EXPECT_EQ(d.curves[0].knots[1].in, before.curves[0].knots[1].in + offset);
  expectModesHold(d, *r);
}

TEST(EditMovePoints, RefusalsChangeNothing) {
  Document d = sampleDocument();
  ASSERT_TRUE(setKind(d, 7, CurveKind::Interpolate).ok());
  const Document before = d;
  EXPECT_FALSE(movePoints(d, std::vector<PointMove>{{3, KnotPart::Point, {1, 1}}, {9, KnotPart::In, {0, 0}}}).ok());
  EXPECT_FALSE(movePoints(d, std::vector<PointMove>{{3, KnotPart::Point, {NAN, 1}}}).ok());
  EXPECT_FALSE(
      movePoints(d, std::vector<PointMove>{{3, KnotPart::Point, {1, 1}}, {404, KnotPart::Point, {1, 1}}}).ok());
  EXPECT_EQ(d, before);
  // A knot of an interpolate curve moves, and the curve is re-derived.
  auto r = movePoints(d, std::vector<PointMove>{{9, KnotPart::Point, {1, 4}}});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(curveById(d, 7).knots[1].p, Vec2(1, 4));
  EXPECT_EQ(jointsByKnot(curveById(d, 7))[1].C, 2);
}

// ---- setKnotT and setInterval ---------------------------------------------------------------------------

TEST(EditKnotT, VelocitiesStay) {
  Document d = sampleDocument();
  const Curve before = curveById(d, 1);
  auto r = setKnotT(d, 3, 1.5);
  ASSERT_TRUE(r.ok()) << r.error().message;
  const Curve& c = curveById(d, 1);
  EXPECT_EQ(c.knots[1].t, 1.5);
  for (int s : {0, 1})
    for (double u : {0.0, 1.0})
      EXPECT_NEAR(glm::length(velocity(c, s, u) - velocity(before, s, u)), 0.0, 1e-14) << s << " " << u;
  expectModesHold(d, *r);
  const Document kept = d;
  EXPECT_FALSE(setKnotT(d, 3, 3.0).ok());  // not below the next knot's t
  EXPECT_FALSE(setKnotT(d, 3, 0.0).ok());
  EXPECT_FALSE(setKnotT(d, 2, 1.5).ok());  // the first knot stays below the second
  EXPECT_FALSE(setKnotT(d, 3, NAN).ok());
  EXPECT_EQ(d, kept);
  EXPECT_TRUE(setKnotT(d, 2, -4.0).ok());  // an open curve's first knot may go down freely
}

TEST(EditKnotT, FirstKnotOfAClosedCurveMovesTClose) {
  Document d = sampleDocument();
  ASSERT_TRUE(setClosed(d, 1, true).ok());
  const Curve before = curveById(d, 1);
  ASSERT_TRUE(setKnotT(d, 2, 0.25).ok());
  const Curve& c = curveById(d, 1);
  EXPECT_EQ(c.tClose, before.tClose + 0.25);
  EXPECT_NEAR(glm::length(velocity(c, 4, 1.0) - velocity(before, 4, 1.0)), 0.0, 1e-14);
  EXPECT_NEAR(glm::length(velocity(c, 0, 0.0) - velocity(before, 0, 0.0)), 0.0, 1e-14);
}

TEST(EditInterval, ShiftsLaterKnotsAndKeepsVelocities) {
  Document d = sampleDocument();
  const Curve before = curveById(d, 1);
  auto r = setInterval(d, 4, 2.0);  // after knot 4: was 0.5
  ASSERT_TRUE(r.ok()) << r.error().message;
  const Curve& c = curveById(d, 1);
  EXPECT_EQ(c.knots[3].t, 5.0);
  EXPECT_EQ(c.knots[4].t, 6.5);
  EXPECT_EQ(c.knots[1].t, before.knots[1].t);
  for (double u : {0.0, 1.0}) EXPECT_NEAR(glm::length(velocity(c, 2, u) - velocity(before, 2, u)), 0.0, 1e-14);
  const Document kept = d;
  EXPECT_FALSE(setInterval(d, 6, 1.0).ok());  // the last knot of an open curve
  EXPECT_FALSE(setInterval(d, 4, 0.0).ok());
  EXPECT_FALSE(setInterval(d, 4, -1.0).ok());
  EXPECT_FALSE(setInterval(d, 4, INFINITY).ok());
  EXPECT_EQ(d, kept);
}

// ---- setKind, setInterpolation, deriveInterpolation -----------------------------------------------------

TEST(EditKind, InterpolateThenHandlesKeepsTheShapeExactly) {
  Document d = sampleDocument();
  auto r = setKind(d, 1, CurveKind::Interpolate);
  ASSERT_TRUE(r.ok()) << r.error().message;
  const Curve interpolated = curveById(d, 1);
  // Chordal t from t0 = 0, and C2 everywhere.
  std::vector<Vec2> pts;
  for (const Knot& k : interpolated.knots) pts.push_back(k.p);
  auto t = parameterize<2>(pts, Parameterization::Chordal, false);
  ASSERT_TRUE(t.ok());
  for (std::size_t i = 0; i < pts.size(); ++i) EXPECT_NEAR(interpolated.knots[i].t, (*t)[i], 1e-14);
  for (const auto& [j, rep] : jointsByKnot(interpolated)) EXPECT_EQ(rep.C, 2) << j;
  r = setKind(d, 1, CurveKind::Handles);
  ASSERT_TRUE(r.ok());
  const Curve& back = curveById(d, 1);
  EXPECT_EQ(back.kind, CurveKind::Handles);
  for (const Knot& k : back.knots) EXPECT_EQ(k.mode, KnotMode::C2);
  for (std::size_t i = 0; i < back.knots.size(); ++i) {
    EXPECT_EQ(back.knots[i].p, interpolated.knots[i].p);
    EXPECT_EQ(back.knots[i].in, interpolated.knots[i].in);
    EXPECT_EQ(back.knots[i].out, interpolated.knots[i].out);
  }
}

TEST(EditKind, RefusalChangesNothing) {
  Document d = sampleDocument();
  d.curves[0].knots[1].p = d.curves[0].knots[0].p;  // coincident knots cannot be interpolated
  const Document before = d;
  auto r = setKind(d, 1, CurveKind::Interpolate);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "curve 1: knots 2 and 3 coincide");
  EXPECT_FALSE(setKind(d, 2, CurveKind::Interpolate).ok());  // 2 is a knot
  EXPECT_EQ(d, before);
}

TEST(EditInterpolation, SettingsReDeriveAndRefusalsChangeNothing) {
  Document d = sampleDocument();
  ASSERT_TRUE(setKind(d, 7, CurveKind::Interpolate).ok());
  InterpolationSettings s;
  s.parameterization = Parameterization::Uniform;
  s.end[0] = EndCondition::Clamped;
  s.startTangent = Vec2(1, 0);
  auto r = setInterpolation(d, 7, s);
  ASSERT_TRUE(r.ok()) << r.error().message;
  const Curve& c = curveById(d, 7);
  EXPECT_EQ(c.knots[1].t - c.knots[0].t, 1.0);
  // Clamped start: b1 = k0 + Δ0 / 3 * tangent.
  EXPECT_NEAR(glm::length(c.knots[0].out - (c.knots[0].p + Vec2(1.0 / 3.0, 0))), 0.0, 1e-15);
  const Document kept = d;
  s.startTangent.reset();
  r = setInterpolation(d, 7, s);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("curve 7"), std::string::npos) << r.error().message;
  EXPECT_EQ(d, kept);
}

TEST(EditInterpolation, DeriveMatchesTheInterpolationOfTheKnots) {
  Curve c;
  c.id = 1;
  c.kind = CurveKind::Interpolate;
  c.closed = true;
  c.interpolation.parameterization = Parameterization::Centripetal;
  c.knots = {knotAt(2, {0, -1}, {0, 0}, {0, 0}, 10, KnotMode::C2),
             knotAt(3, {1, -0.5}, {0, 0}, {0, 0}, 11, KnotMode::C2),
             knotAt(4, {-1, -0.5}, {0, 0}, {0, 0}, 12, KnotMode::C2)};
  c.tClose = 13;
  ASSERT_TRUE(deriveInterpolation(c).ok());
  const std::vector<Vec2> pts{{0, -1}, {1, -0.5}, {-1, -0.5}};
  auto delta = parameterIntervals<2>(pts, Parameterization::Centripetal, true);
  ASSERT_TRUE(delta.ok());
  auto s = interpolateCubicIntervals<2>(pts, *delta, {}, {}, true);
  ASSERT_TRUE(s.ok());
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(c.knots[i].t, 10.0 + s->knots[i], 1e-14);  // t0 kept
    EXPECT_NEAR(glm::length(c.knots[i].out - s->points[3 * i + 1]), 0.0, 1e-14);
    EXPECT_NEAR(glm::length(c.knots[i].in - s->points[(3 * i + 8) % 9]), 0.0, 1e-14);
  }
  EXPECT_NEAR(c.tClose, 10.0 + s->knots.back(), 1e-14);
  // Coincident knots: an error naming them, nothing changed.
  Curve bad = c;
  bad.knots[2].p = bad.knots[1].p;
  const Curve kept = bad;
  auto st = deriveInterpolation(bad);
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().message, "curve 1: knots 3 and 4 coincide");
  EXPECT_EQ(bad, kept);
}

TEST(EditOpenInput, InterpolateCurvesOfADocumentAreDerived) {
  const std::string text = R"({"format": "continuum-document", "version": 1, "curves": [
    {"id": 1, "kind": "interpolate", "knots": [{"id": 2, "p": [0, 0], "t": 0}, {"id": 3, "p": [3, 4], "t": 1},
      {"id": 4, "p": [6, 0], "t": 2}]}]})";
  auto parsed = parseDocument(text);
  ASSERT_TRUE(parsed.ok());
  EXPECT_EQ(parsed->curves[0].knots[1].in, Vec2(3, 4));  // the reader alone keeps what it read
  auto opened = openInput(text);
  ASSERT_TRUE(opened.ok()) << opened.error().message;
  const Curve& c = opened->document.curves[0];
  EXPECT_EQ(c.knots[1].t, 5.0);  // chordal
  EXPECT_EQ(jointsByKnot(c)[1].C, 2);
  EXPECT_NE(c.knots[1].in, Vec2(3, 4));
  // A document whose interpolate curve cannot be derived does not open.
  const std::string coincide = R"({"format": "continuum-document", "version": 1, "curves": [
    {"id": 1, "kind": "interpolate", "knots": [{"id": 2, "p": [0, 0], "t": 0}, {"id": 3, "p": [0, 0], "t": 1}]}]})";
  auto refused = openInput(coincide);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().message, "curve 1: knots 2 and 3 coincide");
}

// ---- A random sequence of operations ---------------------------------------------------------------------

std::vector<std::int64_t> allKnotIds(const Document& d) {
  std::vector<std::int64_t> ids;
  for (const Curve& c : d.curves)
    for (const Knot& k : c.knots) ids.push_back(k.id);
  return ids;
}

TEST(EditSequence, RandomOperationsKeepTheDocumentValid) {
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  Document d = sampleDocument();
  const int steps =
#if defined(NDEBUG) && !defined(__SANITIZE_ADDRESS__)
      3000;
#else
      400;
#endif
  int refused = 0;
  std::map<std::string, int> done;
  std::map<std::int64_t, Degradation> known;
  for (int step = 0; step < steps; ++step) {
    const Document before = d;
    const auto ids = allKnotIds(d);
    // Mostly ids that exist, sometimes one that does not.
    auto anyKnot = [&]() -> std::int64_t { return ids.empty() || rng() % 20 == 0 ? 999 : ids[rng() % ids.size()]; };
    auto anyCurve = [&]() -> std::int64_t {
      return d.curves.empty() || rng() % 20 == 0 ? 998 : d.curves[rng() % d.curves.size()].id;
    };
    const int op = static_cast<int>(rng() % 13);
    std::string label;
    Result<EditReport> r = Error{"not run"};
    switch (op) {
      case 0: {
        label = "addCurve";
        Curve c;
        const int n = 2 + static_cast<int>(rng() % 4);
        for (int i = 0; i < n; ++i) {
          const Vec2 p(3 * uni(rng), 3 * uni(rng));
          c.knots.push_back(knotAt(0, p, p - 0.2 * Vec2(uni(rng), uni(rng)), p + 0.2 * Vec2(uni(rng), uni(rng)), i,
                                   static_cast<KnotMode>(rng() % 5)));
        }
        r = addCurve(d, c);
        break;
      }
      case 1: {
        label = "appendKnot";
        const std::optional<Vec2> h = rng() % 2 ? std::optional<Vec2>(Vec2(uni(rng), uni(rng))) : std::nullopt;
        r = appendKnot(d, anyCurve(), rng() % 2 == 0, Vec2(3 * uni(rng), 3 * uni(rng)), h);
        break;
      }
      case 2:
        label = "insertKnot";
        r = insertKnot(d, anyCurve(), static_cast<int>(rng() % 5), 0.5 + 0.6 * uni(rng));
        break;
      case 3: {
        label = "deleteKnots";
        const std::vector<std::int64_t> del{anyKnot(), anyKnot()};
        r = deleteKnots(d, del);
        break;
      }
      case 4: {
        label = "setMode";
        const std::vector<std::int64_t> which{anyKnot(), anyKnot()};
        r = setMode(d, which, static_cast<KnotMode>(rng() % 5));
        break;
      }
      case 5:
        label = "breakAt";
        r = breakAt(d, anyKnot());
        break;
      case 6:
        label = "join";
        r = join(d, anyKnot(), anyKnot());
        break;
      case 7:
        label = "setClosed";
        r = setClosed(d, anyCurve(), rng() % 2 == 0);
        break;
      case 8: {
        label = "movePoints";
        const std::vector<PointMove> moves{
            {anyKnot(), static_cast<KnotPart>(rng() % 3), Vec2(3 * uni(rng), 3 * uni(rng))},
            {anyKnot(), static_cast<KnotPart>(rng() % 3), Vec2(3 * uni(rng), 3 * uni(rng))}};
        r = movePoints(d, moves);
        break;
      }
      case 9:
        label = "setKnotT";
        r = setKnotT(d, anyKnot(), 10 * uni(rng));
        break;
      case 10:
        label = "setInterval";
        r = setInterval(d, anyKnot(), 2 * uni(rng) + 1.0);
        break;
      case 11:
        label = "setKind";
        r = setKind(d, anyCurve(), rng() % 3 == 0 ? CurveKind::Interpolate : CurveKind::Handles);
        break;
      case 12: {
        label = "setInterpolation";
        InterpolationSettings s;
        s.parameterization = static_cast<Parameterization>(rng() % 5);
        s.end[0] = static_cast<EndCondition>(rng() % 5);
        s.end[1] = static_cast<EndCondition>(rng() % 5);
        if (rng() % 2) s.startTangent = Vec2(uni(rng), uni(rng));
        if (rng() % 2) s.endTangent = Vec2(uni(rng), uni(rng));
        r = setInterpolation(d, anyCurve(), s);
        break;
      }
    }
    const std::string what = "step " + std::to_string(step) + " " + label;
    if (!r.ok()) {
      ++refused;
      EXPECT_EQ(d, before) << what << ": a refusal changed the document (" << r.error().message << ")";
      EXPECT_FALSE(r.error().message.empty()) << what;
      EXPECT_EQ(r.error().message.find('\n'), std::string::npos) << what;
      continue;
    }
    ++done[label];
    const Status valid = validateDocument(d);
    ASSERT_TRUE(valid.ok()) << what << ": " << valid.error().message;
    ASSERT_TRUE(allFinite(d)) << what;
    for (std::int64_t id : r->created) {
      EXPECT_GE(id, before.nextId()) << what;
      EXPECT_TRUE(findKnot(d, id) || findCurve(d, id)) << what << ": created id " << id << " is not there";
    }
    for (std::int64_t id : r->curvesTouched) EXPECT_TRUE(findCurve(d, id) || findCurve(before, id)) << what;
    // Curves the report does not name are untouched.
    for (const Curve& c : d.curves) {
      if (std::find(r->curvesTouched.begin(), r->curvesTouched.end(), c.id) != r->curvesTouched.end()) continue;
      const auto i = findCurve(before, c.id);
      ASSERT_TRUE(i) << what << ": curve " << c.id << " appeared without being reported";
      EXPECT_EQ(c, before.curves[*i]) << what << ": curve " << c.id << " changed without being reported";
    }
    // Every joint holds its mode, or is reported now, or was reported by an earlier operation and still holds
    // the level reported then (nothing re-examined it since).
    for (const Curve& c : d.curves) {
      if (c.kind != CurveKind::Handles) continue;
      for (const auto& [j, rep] : jointsByKnot(c)) {
        const Knot& k = c.knots[j];
        const Degradation* now = nullptr;
        for (const auto& g : r->degradations)
          if (g.knot == k.id) now = &g;
        if (now) {
          EXPECT_TRUE(modeHolds(now->reached, rep)) << what << ": knot " << k.id;
          known[k.id] = *now;
        } else if (modeHolds(k.mode, rep)) {
          known.erase(k.id);
        } else {
          const auto it = known.find(k.id);
          EXPECT_TRUE(it != known.end()) << what << ": knot " << k.id << " fails " << name(k.mode) << " (C=" << rep.C
                                         << " G=" << rep.G << ") unreported";
          if (it != known.end()) {
            EXPECT_TRUE(modeHolds(it->second.reached, rep)) << what << ": knot " << k.id << " below its reported level";
          }
        }
      }
    }
  }
  std::printf("%d operations, %d refused; done:", steps, refused);
  for (const auto& [label, count] : done) std::printf(" %s %d", label.c_str(), count);
  std::printf("\n");
}

}  // namespace
}  // namespace continuum::core
