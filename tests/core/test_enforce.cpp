// enforce (MATH.md §4): after a drag every joint shows at least its mode's orders by the classifier, unless a
// degradation names the knot (then at least the level it reports); the dragged point stays bit for bit;
// nothing is non-finite. Then each rule by hand: G1 rotation, the C1 ratio, the G2 length formula against
// the curvature of the result, its no-solution cases, C2 runs against an independent interpolation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <random>

#include <glm/geometric.hpp>

#include "core/continuity.hpp"
#include "core/curvature.hpp"
#include "core/edit.hpp"
#include "core/interpolation.hpp"
#include "mode_orders.hpp"

namespace continuum::core {
namespace {

/// Fewer iterations in unoptimized or sanitized builds (the suite runs the core tests under ASan in Debug).
int scaled(int iterations) {
#if defined(NDEBUG) && !defined(__SANITIZE_ADDRESS__)
  return iterations;
#else
  return std::max(1, iterations / 8);
#endif
}

const char* modeName(KnotMode m) {
  return name(m);
}

/// The joint at knot j of the curve: closing joint 0 or interior joint j.
std::map<int, JointReport> jointsByKnot(const Curve& c) {
  std::map<int, JointReport> out;
  for (const JointReport& r : classifyJoints(toSpline(c))) out[r.index] = r;
  return out;
}

bool finiteCurve(const Curve& c) {
  auto ok = [](double x) { return std::isfinite(x) && std::abs(x) <= 1e15; };
  for (const Knot& k : c.knots)
    for (double x : {k.p.x, k.p.y, k.in.x, k.in.y, k.out.x, k.out.y, k.t})
      if (!ok(x)) return false;
  return !c.closed || ok(c.tClose);
}

enum class Spacing { Even, Uneven };

/// A random curve: knots along a wandering path (half the curves turn one way only, so that their joints are
/// no inflections), or round a loop when closed; even spacing has Δ = 1 and unit steps, uneven spacing has Δ
/// spread over three decades with steps proportional to Δ. Handles along the direction of p_{i+1} - p_{i-1}
/// with noise in direction and length.
Curve randomCurve(std::mt19937& rng, int n, bool closed, Spacing spacing, const std::vector<KnotMode>& modes) {
  std::uniform_real_distribution<double> uni(-1.0, 1.0), turn(-1.2, 1.2), decade(0.0, 3.0);
  Curve c;
  c.id = 1;
  c.closed = closed;
  const bool oneWay = rng() % 2 == 0;
  std::vector<double> dt(n);
  for (double& d : dt) d = spacing == Spacing::Even ? 1.0 : 1e-2 * std::pow(10.0, decade(rng));
  std::vector<Vec2> pts(n);
  double heading = 0.0;
  Vec2 p(0.0);
  double total = 0.0;
  for (int i = 0; i < n; ++i) total += spacing == Spacing::Even ? 1.0 : dt[i];
  for (int i = 0; i < n; ++i) {
    if (closed) {
      const double a = 2.0 * M_PI * i / n;
      pts[i] = Vec2(std::cos(a), std::sin(a)) * (total / (2.0 * M_PI)) + 0.02 * total / n * Vec2(uni(rng), uni(rng));
    } else {
      pts[i] = p;
      heading += oneWay ? 0.1 + 0.8 * std::abs(turn(rng)) : turn(rng);
      p += (spacing == Spacing::Even ? 1.0 : dt[i]) * Vec2(std::cos(heading), std::sin(heading));
    }
  }
  double t = 0.0;
  for (int i = 0; i < n; ++i) {
    const Vec2 before = i > 0 ? pts[i - 1] : (closed ? pts[n - 1] : pts[i]);
    const Vec2 after = i + 1 < n ? pts[i + 1] : (closed ? pts[0] : pts[i]);
    const Vec2 chord = after - before;
    const double a = std::atan2(chord.y, chord.x);
    const Vec2 u(std::cos(a + 0.15 * uni(rng)), std::sin(a + 0.15 * uni(rng)));
    const Vec2 v(std::cos(a + 0.15 * uni(rng)), std::sin(a + 0.15 * uni(rng)));
    Knot k;
    k.id = i + 2;
    k.t = t;
    k.p = pts[i];
    k.in = k.p - (0.3 + 0.1 * uni(rng)) * glm::length(k.p - before) * u;
    k.out = k.p + (0.3 + 0.1 * uni(rng)) * glm::length(after - k.p) * v;
    k.mode = modes[rng() % modes.size()];
    c.knots.push_back(k);
    t += dt[i];
  }
  c.tClose = t;
  c.interpolation.end[0] = EndCondition::Natural;
  c.interpolation.end[1] = EndCondition::Bessel;
  return c;
}

struct Stats {
  int drags = 0, joints = 0, degraded = 0, fresh = 0;
  std::map<std::string, int> reasons;
};

using Known = std::map<std::int64_t, Degradation>;

/// Checks the post-condition of enforce on `after`: every joint holds its mode, or is named by `now` (then
/// holds the reached level), or was named by an earlier enforce (`known`, untouched since) and still holds the
/// level reported then. Updates `known`.
void expectModesHold(const Curve& after, const std::vector<Degradation>& now, Known& known, const std::string& what,
                     Stats& stats) {
  auto find = [](const std::vector<Degradation>& list, std::int64_t id) -> const Degradation* {
    for (const auto& g : list)
      if (g.knot == id) return &g;
    return nullptr;
  };
  for (const auto& [index, r] : jointsByKnot(after)) {
    const Knot& k = after.knots[index];
    ++stats.joints;
    if (const Degradation* g = find(now, k.id)) {
      ++stats.degraded;
      if (!known.count(k.id)) {  // Count only what this change degraded, not what stays degraded.
        ++stats.fresh;
        ++stats.reasons[g->why];
      }
      if (g->why.find("inflection") != std::string::npos) {
        // The reason, checked independently: the curvatures on the two sides have opposite signs.
        const BezierSpline2 spline = toSpline(after);
        const int left = index > 0 ? index - 1 : static_cast<int>(after.knots.size()) - 1;
        const auto kl = curvature(spline.segments[left], 1.0), kr = curvature(spline.segments[index], 0.0);
        EXPECT_TRUE(kl && kr && *kl * *kr < 0.0) << what << ": knot " << k.id << " reported an inflection, kappa "
                                                 << (kl ? *kl : NAN) << " and " << (kr ? *kr : NAN);
      }
      known[k.id] = *g;
      continue;
    }
    if (modeHolds(k.mode, r)) {
      known.erase(k.id);
      continue;
    }
    const auto before = known.find(k.id);
    EXPECT_TRUE(before != known.end()) << what << ": knot " << k.id << " (index " << index << ", " << modeName(k.mode)
                                       << ") C=" << r.C << " G=" << r.G << " without a degradation";
    if (before != known.end()) {
      EXPECT_TRUE(modeHolds(before->second.reached, r)) << what << ": knot " << k.id << " lost its reported level";
    }
  }
}

void propertyRun(const std::vector<KnotMode>& modes, const std::string& label, unsigned seed, Stats& stats) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  const int curves = scaled(200);
  for (int ci = 0; ci < curves; ++ci) {
    const bool closed = ci % 2 == 1;
    const Spacing spacing = (ci / 2) % 2 == 0 ? Spacing::Even : Spacing::Uneven;
    const int n = 4 + static_cast<int>(rng() % 9);
    Curve c = randomCurve(rng, n, closed, spacing, modes);
    const std::string where = label + (closed ? " closed" : " open") +
                              (spacing == Spacing::Even ? " even" : " uneven") + " curve " + std::to_string(ci);
    auto setup = enforce(c, {});
    ASSERT_TRUE(setup.ok()) << where << ": " << setup.error().message;
    ASSERT_TRUE(finiteCurve(c)) << where;
    Known known;
    Stats setupStats;  // The set-up degrades what random handles make impossible; only drags are counted.
    expectModesHold(c, setup->degradations, known, where + " setup", setupStats);
    for (int drag = 0; drag < 10; ++drag) {
      ++stats.drags;
      Curve moved = c;
      const int count = drag % 5 == 4 ? 2 + static_cast<int>(rng() % 2) : 1;  // sometimes a selection
      std::vector<MovedPoint> list;
      std::vector<std::pair<MovedPoint, Vec2>> targets;
      for (int m = 0; m < count; ++m) {
        const int i = static_cast<int>(rng() % n);
        const KnotPart part = static_cast<KnotPart>(rng() % 3);
        bool duplicate = false;
        for (const auto& l : list) duplicate |= l.index == i;
        if (duplicate) continue;
        Knot& k = moved.knots[i];
        const double scale = glm::length(moved.knots[(i + 1) % n].p - k.p) * 0.3 + 1e-3;
        const Vec2 offset = scale * Vec2(uni(rng), uni(rng));
        Vec2 target;
        if (part == KnotPart::Point) {
          target = k.p + offset;
          k.in += target - k.p;
          k.out += target - k.p;
          k.p = target;
        } else {
          Vec2& h = part == KnotPart::In ? k.in : k.out;
          target = h + offset;
          h = target;
        }
        list.push_back({i, part});
        targets.push_back({{i, part}, target});
      }
      const std::string what = where + " drag " + std::to_string(drag);
      Curve after = moved;
      auto r = enforce(after, list);
      ASSERT_TRUE(r.ok()) << what << ": " << r.error().message;
      ASSERT_TRUE(finiteCurve(after)) << what;
      for (const auto& [m, target] : targets) {
        const Knot& k = after.knots[m.index];
        const Vec2 got = m.part == KnotPart::Point ? k.p : m.part == KnotPart::In ? k.in : k.out;
        EXPECT_EQ(got, target) << what << ": the dragged point moved";
      }
      for (std::size_t i = 0; i < after.knots.size(); ++i) {
        EXPECT_EQ(after.knots[i].p, moved.knots[i].p) << what << ": enforce moved knot " << i;
        EXPECT_EQ(after.knots[i].t, moved.knots[i].t) << what << ": enforce changed t of knot " << i;
      }
      // Modes change only by a derived-handle drag of a C2 knot (to C1), and are reported.
      for (std::size_t i = 0; i < after.knots.size(); ++i) {
        if (after.knots[i].mode == moved.knots[i].mode) continue;
        EXPECT_EQ(moved.knots[i].mode, KnotMode::C2) << what;
        EXPECT_EQ(after.knots[i].mode, KnotMode::C1) << what;
        EXPECT_NE(std::find(r->modesChanged.begin(), r->modesChanged.end(), after.knots[i].id), r->modesChanged.end());
      }
      Known knownNow = known;  // Each drag starts from the set-up curve.
      expectModesHold(after, r->degradations, knownNow, what, stats);
    }
  }
}

void printStats(const std::string& label, const Stats& s) {
  std::printf("%s: %d drags, %d joints checked, %d degraded (%.2f %%), %d of them newly (%.2f %%):\n", label.c_str(),
              s.drags, s.joints, s.degraded, s.joints ? 100.0 * s.degraded / s.joints : 0.0, s.fresh,
              s.joints ? 100.0 * s.fresh / s.joints : 0.0);
  for (const auto& [why, count] : s.reasons) std::printf("    %6d  %s\n", count, why.c_str());
}

TEST(EnforceProperty, EveryModeHoldsAfterRandomDrags) {
  using M = KnotMode;
  const std::vector<std::pair<std::string, std::vector<KnotMode>>> configs{
      {"C0", {M::C0}},          {"G1", {M::G1}}, {"C1", {M::C1}},
      {"G2", {M::G2}},          {"C2", {M::C2}}, {"mixed", {M::C0, M::G1, M::C1, M::G2, M::C2}},
      {"G2+C2", {M::G2, M::C2}}};
  unsigned seed = 1000;
  for (const auto& [label, modes] : configs) {
    Stats stats;
    propertyRun(modes, label, seed++, stats);
    printStats(label, stats);
  }
}

// ---- Each rule by hand ----------------------------------------------------------------------------------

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

Curve curveOf(std::vector<Knot> knots, bool closed = false, double tClose = 0.0) {
  Curve c;
  c.id = 1;
  c.closed = closed;
  c.knots = std::move(knots);
  c.tClose = tClose;
  return c;
}

/// Drags one point of a curve the way movePoints does (a knot carries its handles) and enforces.
Result<EditReport> drag(Curve& c, int i, KnotPart part, Vec2 to) {
  Knot& k = c.knots[i];
  if (part == KnotPart::Point) {
    const Vec2 d = to - k.p;
    k.p = to;
    k.in += d;
    k.out += d;
  } else {
    (part == KnotPart::In ? k.in : k.out) = to;
  }
  const MovedPoint m{i, part};
  return enforce(c, std::span<const MovedPoint>(&m, 1));
}

JointReport jointOf(const Curve& c, int knot) {
  const auto joints = jointsByKnot(c);
  const auto it = joints.find(knot);
  EXPECT_NE(it, joints.end()) << "no joint at knot " << knot;
  return it != joints.end() ? it->second : JointReport{};
}

double crossOf(Vec2 a, Vec2 b) {
  return a.x * b.y - a.y * b.x;
}

TEST(EnforceRules, G1RotatesTheOppositeHandleKeepingItsLength) {
  Curve c = curveOf({knotAt(2, {0, 0}, {0, 0}, {0.5, 0.5}, 0, KnotMode::C0),
                     knotAt(3, {1, 0}, {0.5, 0}, {1.3, 0}, 1, KnotMode::G1),
                     knotAt(4, {2, 0}, {1.6, 0.3}, {2, 0}, 2, KnotMode::C0)});
  auto r = drag(c, 1, KnotPart::Out, {1.3, 0.4});  // |m| = 0.5 along (0.6, 0.8)
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_TRUE(r->degradations.empty());
  EXPECT_EQ(c.knots[1].out, Vec2(1.3, 0.4));
  // By hand: in = p - 0.5 (0.6, 0.8) = (0.7, -0.4), the old length 0.5 kept.
  EXPECT_NEAR(c.knots[1].in.x, 0.7, 1e-15);
  EXPECT_NEAR(c.knots[1].in.y, -0.4, 1e-15);
  EXPECT_GE(jointOf(c, 1).G, 1);
}

TEST(EnforceRules, C1SetsTheOppositeLengthByTheIntervalRatio) {
  // Delta_in = 2, Delta_out = 0.5.
  Curve c = curveOf({knotAt(2, {0, 0}, {0, 0}, {0.5, 0.5}, 0, KnotMode::C0),
                     knotAt(3, {2, 0}, {1.5, 0}, {2.1, 0}, 2, KnotMode::C1),
                     knotAt(4, {3, 0}, {2.8, 0.3}, {3, 0}, 2.5, KnotMode::C0)});
  auto r = drag(c, 1, KnotPart::Out, {2.3, 0.4});
  ASSERT_TRUE(r.ok()) << r.error().message;
  // By hand: in = p - (0.3, 0.4) * 2 / 0.5 = (0.8, -1.6).
  EXPECT_NEAR(c.knots[1].in.x, 0.8, 1e-14);
  EXPECT_NEAR(c.knots[1].in.y, -1.6, 1e-14);
  // The velocities in t agree: y'(1) / Delta_0 = y'(0) / Delta_1 (MATH.md §2).
  const BezierSpline2 s = toSpline(c);
  const Vec2 left = derivative(s.segments[0], 1.0, 1) / 2.0, right = derivative(s.segments[1], 0.0, 1) / 0.5;
  EXPECT_NEAR(glm::length(left - right), 0.0, 1e-14);
  EXPECT_GE(jointOf(c, 1).C, 1);
}

/// A G2 knot at (2, 0) with its tangent along x: the far point behind (out of knot 0) at height e_minus, the
/// far point ahead (in of knot 2) at height e_plus.
Curve g2Joint(double eMinus, double ePlus) {
  return curveOf({knotAt(2, {0, 0}, {0, 0}, {0.5, eMinus}, 0, KnotMode::C0),
                  knotAt(3, {2, 0}, {1.5, 0}, {2.4, 0}, 1, KnotMode::G2),
                  knotAt(4, {4, 1}, {3.2, ePlus}, {4, 1}, 2, KnotMode::C0)});
}

TEST(EnforceRules, G2SetsTheOppositeLengthFromTheCurvature) {
  Curve c = g2Joint(0.6, 1.0);
  // Drag the in handle: the out handle turns onto the line, then its length becomes sqrt(2 e / (3 |kappa-|)).
  auto r = drag(c, 1, KnotPart::In, {1.6, -0.1});
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_TRUE(r->degradations.empty()) << r->degradations.front().why;
  const Knot& k = c.knots[1];
  EXPECT_EQ(k.in, Vec2(1.6, -0.1));
  const BezierSpline2 s = toSpline(c);
  const double kappaMinus = *curvature(s.segments[0], 1.0);  // core/curvature, from the result
  const Vec2 tangent = glm::normalize(k.p - k.in);
  const double e = std::abs(crossOf(tangent, c.knots[2].in - k.p));  // far point from the tangent line
  const double expected = std::sqrt(2.0 * e / (3.0 * std::abs(kappaMinus)));
  std::printf("G2 length: |out| = %.17g, formula %.17g\n", glm::length(k.out - k.p), expected);
  EXPECT_NEAR(glm::length(k.out - k.p), expected, 1e-13 * expected);
  EXPECT_NEAR(*curvature(s.segments[1], 0.0), kappaMinus, 1e-12 * std::abs(kappaMinus));
  EXPECT_NEAR(crossOf(tangent, glm::normalize(k.out - k.p)), 0.0, 1e-15);  // G1: on the line
  EXPECT_GE(jointOf(c, 1).G, 2);
}

TEST(EnforceRules, MovingAKnotRestoresG2OnTheOutSideAndItsNeighboursOnTheFarSides) {
  std::vector<Knot> knots;
  for (int i = 0; i < 5; ++i) {
    const double a = 0.5 * i;  // a left-turning arc: G2 is reachable everywhere
    const Vec2 p(3 * std::sin(a), 3 - 3 * std::cos(a)), t(std::cos(a), std::sin(a));
    knots.push_back(knotAt(i + 2, p, p - 0.4 * t, p + 0.45 * t, i, KnotMode::G2));
  }
  Curve c = curveOf(knots);
  ASSERT_TRUE(enforce(c, {}).ok());
  const Curve before = c;
  auto r = drag(c, 2, KnotPart::Point, before.knots[2].p + Vec2(0.05, -0.1));
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_TRUE(r->degradations.empty());
  const Vec2 d = c.knots[2].p - before.knots[2].p;
  EXPECT_EQ(c.knots[2].in, before.knots[2].in + d);  // carried, not restored
  // Knot 1 keeps the handle towards the move and restores its in handle; knot 3 the other way round.
  EXPECT_EQ(c.knots[1].out, before.knots[1].out);
  EXPECT_NE(c.knots[1].in, before.knots[1].in);
  EXPECT_EQ(c.knots[3].in, before.knots[3].in);
  EXPECT_NE(c.knots[3].out, before.knots[3].out);
  for (int j = 1; j <= 3; ++j) EXPECT_GE(jointOf(c, j).G, 2) << "knot " << j;
}

TEST(EnforceRules, G2WithoutSolutionKeepsG1AndSaysWhy) {
  struct Case {
    double eMinus, ePlus;
    const char* says;
  };
  // Opposite sides (an inflection), the far point on the tangent (h would be 0), the fixed side straight
  // (h would be endless), and a tiny curvature behind (h beyond 10x the chord).
  for (const Case& k : {Case{0.6, -1.0, "opposite ways"}, Case{0.6, 0.0, "length 0"}, Case{0.0, 1.0, "endless"},
                        Case{1e-5, 1.0, "10x the chord"}}) {
    Curve c = g2Joint(k.eMinus, k.ePlus);
    const double oldLength = glm::length(c.knots[1].out - c.knots[1].p);
    auto r = drag(c, 1, KnotPart::In, {1.5, 0.0});
    ASSERT_TRUE(r.ok()) << r.error().message;
    ASSERT_EQ(r->degradations.size(), 1u) << k.says;
    const Degradation& g = r->degradations.front();
    EXPECT_EQ(g.knot, 3);
    EXPECT_EQ(g.asked, KnotMode::G2);
    EXPECT_NE(g.why.find(k.says), std::string::npos) << g.why;
    EXPECT_TRUE(modeHolds(g.reached, jointOf(c, 1)));
    EXPECT_GE(jointOf(c, 1).G, 1) << k.says;
    EXPECT_NEAR(glm::length(c.knots[1].out - c.knots[1].p), oldLength, 1e-15) << k.says;  // old length kept
  }
  // Both far points on the tangent line: any length is G2 (kappa = 0 on both sides); the old one stays.
  Curve flat = g2Joint(0.0, 0.0);
  flat.knots[2].p = Vec2(4, 0);
  const Vec2 out = flat.knots[1].out;
  auto r = drag(flat, 1, KnotPart::In, {1.4, 0.0});
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r->degradations.empty());
  EXPECT_NEAR(glm::length(flat.knots[1].out - out), 0.0, 1e-15);
  EXPECT_EQ(jointOf(flat, 1).G, 2);
}

TEST(EnforceRules, C2RunIsTheClampedInterpolationOfItsKnots) {
  // knots 1..3 are C2, clamped by knot 0's out handle and knot 4's in handle; uneven t.
  Curve c = curveOf({knotAt(2, {0, 0}, {0, 0}, {0.4, 0.3}, 0, KnotMode::C1),
                     knotAt(3, {1, 0.5}, {0.8, 0.5}, {1.2, 0.5}, 1, KnotMode::C2),
                     knotAt(4, {2, -0.2}, {1.8, -0.2}, {2.2, -0.2}, 2.5, KnotMode::C2),
                     knotAt(5, {3, 0.4}, {2.8, 0.4}, {3.2, 0.4}, 3, KnotMode::C2),
                     knotAt(6, {4, 0}, {3.6, -0.2}, {4.4, 0}, 4.2, KnotMode::C1)});
  auto r = drag(c, 2, KnotPart::Point, {2.1, 0.1});
  ASSERT_TRUE(r.ok()) << r.error().message;
  // Independently: interpolateCubic of the five knots with the clamped velocities 3 (out - p) / Delta.
  std::vector<Vec2> pts;
  std::vector<double> t;
  for (const Knot& k : c.knots) {
    pts.push_back(k.p);
    t.push_back(k.t);
  }
  EndSpec<2> a{EndCondition::Clamped, 3.0 * (c.knots[0].out - c.knots[0].p) / (t[1] - t[0])};
  EndSpec<2> b{EndCondition::Clamped, 3.0 * (c.knots[4].p - c.knots[4].in) / (t[4] - t[3])};
  auto expected = interpolateCubic<2>(pts, t, a, b, false);
  ASSERT_TRUE(expected.ok());
  for (int i = 1; i <= 3; ++i) {
    EXPECT_NEAR(glm::length(c.knots[i].out - expected->points[3 * i + 1]), 0.0, 1e-13) << "knot " << i;
    EXPECT_NEAR(glm::length(c.knots[i].in - expected->points[3 * i - 1]), 0.0, 1e-13) << "knot " << i;
    EXPECT_EQ(jointOf(c, i).C, 2) << "knot " << i;
  }
  // The clamping handles do not move.
  EXPECT_EQ(c.knots[0].out, Vec2(0.4, 0.3));
  EXPECT_EQ(c.knots[4].in, Vec2(3.6, -0.2));
}

TEST(EnforceRules, C2RunAtAnOpenEndUsesTheEndCondition) {
  Curve c = curveOf({knotAt(2, {0, 0}, {0, 0}, {0.3, 0.3}, 0, KnotMode::C2),
                     knotAt(3, {1, 0.5}, {0.8, 0.5}, {1.2, 0.5}, 1, KnotMode::C2),
                     knotAt(4, {2, -0.2}, {1.8, -0.2}, {2.2, -0.2}, 3, KnotMode::C2),
                     knotAt(5, {3, 0.4}, {2.7, 0.2}, {3.2, 0.4}, 3.5, KnotMode::G1)});
  c.interpolation.end[0] = EndCondition::Natural;
  auto r = drag(c, 1, KnotPart::Point, {1.1, 0.6});
  ASSERT_TRUE(r.ok()) << r.error().message;
  std::vector<Vec2> pts;
  std::vector<double> t;
  for (const Knot& k : c.knots) {
    pts.push_back(k.p);
    t.push_back(k.t);
  }
  EndSpec<2> b{EndCondition::Clamped, 3.0 * (c.knots[3].p - c.knots[3].in) / (t[3] - t[2])};
  auto expected = interpolateCubic<2>(pts, t, EndSpec<2>{EndCondition::Natural, {}}, b, false);
  ASSERT_TRUE(expected.ok());
  for (int i = 0; i <= 2; ++i) {
    EXPECT_NEAR(glm::length(c.knots[i].out - expected->points[3 * i + 1]), 0.0, 1e-13) << "knot " << i;
    if (i > 0) {
      EXPECT_NEAR(glm::length(c.knots[i].in - expected->points[3 * i - 1]), 0.0, 1e-13) << "knot " << i;
    }
  }
}

TEST(EnforceRules, WholeClosedC2CurveIsPeriodic) {
  std::vector<Knot> knots;
  for (int i = 0; i < 6; ++i) {
    const double a = i * 1.0;
    knots.push_back(
        knotAt(i + 2, {std::cos(a) * (1 + 0.1 * i), std::sin(a)}, {0, 0}, {0, 0}, i * (1 + 0.2 * i), KnotMode::C2));
  }
  Curve c = curveOf(knots, true, 12.0);
  auto r = drag(c, 3, KnotPart::Point, c.knots[3].p + Vec2(0.1, 0.05));
  ASSERT_TRUE(r.ok()) << r.error().message;
  std::vector<Vec2> pts;
  std::vector<double> t;
  for (const Knot& k : c.knots) {
    pts.push_back(k.p);
    t.push_back(k.t);
  }
  t.push_back(c.tClose);
  auto expected = interpolateCubic<2>(pts, t, {}, {}, true);
  ASSERT_TRUE(expected.ok());
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(glm::length(c.knots[i].out - expected->points[3 * i + 1]), 0.0, 1e-13) << "knot " << i;
    EXPECT_NEAR(glm::length(c.knots[i].in - expected->points[(3 * i + 17) % 18]), 0.0, 1e-13) << "knot " << i;
  }
}

TEST(EnforceRules, DraggingADerivedHandleMakesTheKnotC1) {
  Curve c = curveOf({knotAt(2, {0, 0}, {0, 0}, {0.4, 0.3}, 0, KnotMode::C1),
                     knotAt(3, {1, 0.5}, {0.8, 0.5}, {1.2, 0.5}, 1, KnotMode::C2),
                     knotAt(4, {2, -0.2}, {1.8, -0.2}, {2.2, -0.2}, 2, KnotMode::C2),
                     knotAt(5, {3, 0.4}, {2.8, 0.4}, {3.2, 0.4}, 4, KnotMode::C2),
                     knotAt(6, {4, 0}, {3.6, -0.2}, {4.4, 0}, 5, KnotMode::C1)});
  ASSERT_TRUE(enforce(c, {}).ok());
  auto r = drag(c, 2, KnotPart::Out, {2.5, 0.2});
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(c.knots[2].mode, KnotMode::C1);
  EXPECT_EQ(r->modesChanged, std::vector<std::int64_t>{4});
  EXPECT_EQ(c.knots[2].out, Vec2(2.5, 0.2));
  // C1 by the ratio Delta_in / Delta_out = 1 / 2.
  const Vec2 expectedIn = c.knots[2].p - 0.5 * (c.knots[2].out - c.knots[2].p);
  EXPECT_NEAR(glm::length(c.knots[2].in - expectedIn), 0.0, 1e-15);
  EXPECT_GE(jointOf(c, 2).C, 1);
  // The runs on either side (knots 1 and 3 alone now) are re-solved: C2 there.
  EXPECT_EQ(jointOf(c, 1).C, 2);
  EXPECT_EQ(jointOf(c, 3).C, 2);
}

TEST(EnforceRules, DegenerateCasesDegradeWithoutNaN) {
  // A G1 handle dragged onto its knot gives no direction.
  Curve c = curveOf({knotAt(2, {0, 0}, {0, 0}, {0.5, 0.5}, 0, KnotMode::C0),
                     knotAt(3, {1, 0}, {0.5, 0}, {1.3, 0}, 1, KnotMode::G1),
                     knotAt(4, {2, 0}, {1.6, 0.3}, {2, 0}, 2, KnotMode::C0)});
  auto r = drag(c, 1, KnotPart::Out, {1, 0});
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r->degradations.size(), 1u);
  EXPECT_NE(r->degradations[0].why.find("on the knot"), std::string::npos) << r->degradations[0].why;
  EXPECT_EQ(c.knots[1].in, Vec2(0.5, 0));
  EXPECT_TRUE(finiteCurve(c));
  // A G2 knot whose next knot coincides with it: no length to choose.
  Curve g = g2Joint(0.6, 1.0);
  g.knots[2].p = g.knots[1].p;
  g.knots[2].in = g.knots[1].p;
  r = drag(g, 1, KnotPart::In, {1.6, 0.0});
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(finiteCurve(g));
  ASSERT_FALSE(r->degradations.empty());
  EXPECT_NE(r->degradations[0].why.find("coincident"), std::string::npos) << r->degradations[0].why;
}

TEST(EnforceRules, ResultsBeyondTheLimitAreRefusedAndChangeNothing) {
  // Delta_in / Delta_out = 1e10: a C1 in handle 1e10 times the dragged out handle.
  Curve c = curveOf({knotAt(2, {0, 0}, {0, 0}, {1, 0}, 0, KnotMode::C0),
                     knotAt(3, {2, 0}, {1, 0}, {2, 0}, 1e10, KnotMode::C1),
                     knotAt(4, {3, 0}, {3, 0}, {3, 0}, 1e10 + 1, KnotMode::C0)});
  c.knots[1].out = Vec2(2.0 + 1e6, 0.0);
  const Curve before = c;
  const MovedPoint m{1, KnotPart::Out};
  auto r = enforce(c, std::span<const MovedPoint>(&m, 1));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("knot 3"), std::string::npos) << r.error().message;
  EXPECT_EQ(c, before);
}

TEST(EnforceRules, EndsOfAnOpenCurveHaveNothingToEnforce) {
  Curve c = curveOf({knotAt(2, {0, 0}, {-0.5, 0.2}, {0.5, 0}, 0, KnotMode::G1),
                     knotAt(3, {1, 0}, {0.6, 0}, {1.4, 0}, 1, KnotMode::C1),
                     knotAt(4, {2, 0}, {1.6, 0}, {2.3, 0.1}, 2, KnotMode::G2)});
  const Curve before = c;
  auto r = drag(c, 0, KnotPart::Out, {0.4, 0.4});
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r->degradations.empty());
  EXPECT_EQ(c.knots[0].in, before.knots[0].in);  // the unused handle of the first knot
  EXPECT_EQ(c.knots[1], before.knots[1]);        // C1 does not involve the far points
  EXPECT_EQ(c.knots[2], before.knots[2]);
}

TEST(EnforceRules, EnforceOfACurveWhoseModesHoldChangesNothing) {
  Curve c = curveOf({knotAt(2, {0, 0}, {0, 0}, {0.5, 0.5}, 0, KnotMode::C0),
                     knotAt(3, {1, 0}, {0.5, 0}, {1.5, 0}, 1, KnotMode::C1),
                     knotAt(4, {2, 1}, {1.8, 0.8}, {2.4, 1.4}, 2, KnotMode::G1),
                     knotAt(5, {3, 0}, {2.5, 0.5}, {3, 0}, 3, KnotMode::C0)});
  const Curve before = c;
  auto r = enforce(c, {});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(c, before);
}

TEST(EnforceRules, ClosedRingOfG2KnotsReachesItsFixedPoint) {
  std::vector<Knot> knots;
  const int n = 8;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * i / n;
    const Vec2 p(2 * std::cos(a), std::sin(a)), t = glm::normalize(Vec2(-2 * std::sin(a), std::cos(a)));
    knots.push_back(knotAt(i + 2, p, p - 0.3 * t, p + 0.35 * t, i, KnotMode::G2));
  }
  Curve c = curveOf(knots, true, n);
  auto setup = enforce(c, {});
  ASSERT_TRUE(setup.ok());
  EXPECT_TRUE(setup->degradations.empty());
  for (KnotPart part : {KnotPart::Point, KnotPart::In, KnotPart::Out}) {
    Curve d = c;
    const Vec2 to = (part == KnotPart::Point ? d.knots[3].p
                     : part == KnotPart::In  ? d.knots[3].in
                                             : d.knots[3].out) +
                    Vec2(0.05, 0.04);
    auto r = drag(d, 3, part, to);
    ASSERT_TRUE(r.ok());
    EXPECT_TRUE(r->degradations.empty()) << static_cast<int>(part) << ": " << r->degradations.front().why;
    for (const auto& [j, rep] : jointsByKnot(d)) EXPECT_EQ(rep.G, 2) << "knot " << j;
  }
}

TEST(EnforceRules, G2NextToAC2RunSolvesWithTheRunsResponse) {
  // Knot 1 is G2 between a C0 knot and a run of C2 knots clamped by knot 1's out handle: the far point is the
  // run's first in handle, which moves with the length (along the tangent only).
  Curve c = curveOf({knotAt(2, {0, 0}, {0, 0}, {0.4, 0.5}, 0, KnotMode::C0),
                     knotAt(3, {1.5, 1}, {1.1, 1}, {1.9, 1}, 1, KnotMode::G2),
                     knotAt(4, {3, 0.8}, {2.8, 0.9}, {3.2, 0.7}, 2, KnotMode::C2),
                     knotAt(5, {4, 0}, {3.8, 0.2}, {4.2, -0.2}, 3, KnotMode::C2),
                     knotAt(6, {5, -0.5}, {4.6, -0.4}, {5, -0.5}, 4, KnotMode::C1)});
  ASSERT_TRUE(enforce(c, {}).ok());
  auto r = drag(c, 1, KnotPart::In, {1.1, 0.95});
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_TRUE(r->degradations.empty()) << r->degradations.front().why;
  EXPECT_GE(jointOf(c, 1).G, 2);
  EXPECT_EQ(jointOf(c, 2).C, 2);
  EXPECT_EQ(jointOf(c, 3).C, 2);
}

TEST(EnforceRules, InterpolateCurveIsReDerived) {
  Curve c =
      curveOf({knotAt(2, {0, 0}, {0, 0}, {0, 0}, 5, KnotMode::C2), knotAt(3, {1, 1}, {1, 1}, {1, 1}, 6, KnotMode::C2),
               knotAt(4, {2, 0}, {2, 0}, {2, 0}, 7, KnotMode::C2)});
  c.kind = CurveKind::Interpolate;
  ASSERT_TRUE(enforce(c, {}).ok());
  EXPECT_EQ(c.knots[0].t, 5.0);  // t0 kept
  EXPECT_NEAR(c.knots[1].t, 5.0 + std::sqrt(2.0), 1e-15);
  EXPECT_EQ(jointOf(c, 1).C, 2);
}

}  // namespace
}  // namespace continuum::core
