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

/// The orders a mode asks for, as the test reads MATH.md §4 (independent of the editor's own table).
bool holds(KnotMode m, const JointReport& r) {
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
    if (holds(k.mode, r)) {
      known.erase(k.id);
      continue;
    }
    const auto before = known.find(k.id);
    EXPECT_TRUE(before != known.end()) << what << ": knot " << k.id << " (index " << index << ", " << modeName(k.mode)
                                       << ") C=" << r.C << " G=" << r.G << " without a degradation";
    if (before != known.end()) {
      EXPECT_TRUE(holds(before->second.reached, r)) << what << ": knot " << k.id << " lost its reported level";
    }
  }
}

void propertyRun(const std::vector<KnotMode>& modes, const std::string& label, unsigned seed, Stats& stats) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  const int curves = scaled(60);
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

}  // namespace
}  // namespace continuum::core
