// Tests of the bundled examples (assets/examples/, docs/examples.md): each opens as the editor opens it, carries
// a one-line caption, and shows what its caption says. The joints of each example are classified as `continuum
// check` classifies them and compared with a table written by hand from the captions and the designs of
// tests/scripts/make_examples.py; the circle, the parameterizations and the unequal intervals are checked against
// their own definitions (MATH.md §3, §5, §6). The handles the generator stored for `interpolate` curves come
// from its own dense solve, so comparing them with the program's derivation checks two solvers against each
// other.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <numbers>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>

#include "core/continuity.hpp"
#include "core/curvature.hpp"
#include "core/document.hpp"
#include "core/edit.hpp"
#include "core/io/document_io.hpp"
#include "core/io/file.hpp"
#include "core/kinematics.hpp"
#include "mode_orders.hpp"

namespace continuum::core {
namespace {

namespace fs = std::filesystem;

/// (C, G) of one joint, in the order classifyJoints reports them (a closed curve's joint 0 first).
using CG = std::pair<int, int>;
const CG kC0{0, 0}, kG1{0, 1}, kC1{1, 1}, kG2notC1{0, 2}, kG2andC1{1, 2}, kC2{2, 2};

std::vector<CG> repeated(CG cg, int n) {
  return std::vector<CG>(static_cast<std::size_t>(n), cg);
}

/// What each example's captions and designs say its joints are, curve by curve. Every file in assets/examples
/// has an entry, and every entry a file.
const std::map<std::string, std::vector<std::vector<CG>>>& expectedJoints() {
  static const std::map<std::string, std::vector<std::vector<CG>>> table = {
      // "an open curve with C⁰, G¹, C¹ and G² knots, left to right" (the G² knot's handles are 1 : 2 over
      // intervals 2 : 1, so it is not C¹), "above a closed C² curve" of six knots.
      {"lecture-continuity", {{kC0, kG1, kC1, kG2notC1}, repeated(kC2, 6)}},
      // Two interpolating arcs of 21 knots each: 19 interior joints, all C².
      {"circle-bessel-vs-natural", {repeated(kC2, 19), repeated(kC2, 19)}},
      // Five interpolating curves through the same 7 points: 5 interior joints each, all C².
      {"parameterizations", std::vector<std::vector<CG>>(5, repeated(kC2, 5))},
      // A closed interpolating curve of 3 knots: 3 joints (the closing one first), all C².
      {"closed-n3", {repeated(kC2, 3)}},
      // "C⁰ corner, G¹ aligned handles of free lengths, C¹ equal handles (equal Δ), G² equal curvature too (C¹,
      // not C²), C² the A-frame".
      {"joint-modes", {{kC0, kG1, kC1, kG2andC1, kC2}}},
      // "C¹ with Δ₀ : Δ₁ = 1 : 2"; "the grey copy below with mirrored handles is only G¹".
      {"c1-unequal", {{kC1}, {kG1}}},
      // "G² without C¹".
      {"g2-not-c1", {{kG2notC1}}},
  };
  return table;
}

struct Example {
  std::string name;   ///< The file name without ".continuum.json".
  std::string text;   ///< The file as it is.
  Document document;  ///< As the editor opens it: the t and handles of `interpolate` curves derived.
};

const std::vector<Example>& examples() {
  static const std::vector<Example> all = [] {
    std::vector<Example> out;
    const std::string suffix = ".continuum.json";
    for (const auto& e : fs::directory_iterator(CONTINUUM_EXAMPLES_DIR)) {
      const std::string file = e.path().filename().string();
      if (file.size() <= suffix.size() || !file.ends_with(suffix)) continue;
      auto text = readFile(e.path().string());
      EXPECT_TRUE(text.ok()) << file << ": " << text.error().message;
      if (!text.ok()) continue;
      auto opened = openInput(*text);
      EXPECT_TRUE(opened.ok()) << file << ": " << opened.error().message;
      if (!opened.ok()) continue;
      EXPECT_EQ(opened->kind, InputKind::Document) << file;
      EXPECT_FALSE(opened->imported) << file;
      out.push_back(Example{file.substr(0, file.size() - suffix.size()), *text, opened->document});
    }
    std::sort(out.begin(), out.end(), [](const Example& a, const Example& b) { return a.name < b.name; });
    return out;
  }();
  return all;
}

const Example& example(const std::string& name) {
  for (const Example& e : examples())
    if (e.name == name) return e;
  ADD_FAILURE() << "no example " << name << " in " << CONTINUUM_EXAMPLES_DIR;
  static const Example none;
  return none;
}

/// The mode a joint measures as, by FORMAT.md's rule for imported splines.
KnotMode measuredMode(const JointReport& r) {
  if (r.C == 2) return KnotMode::C2;
  if (r.G == 2) return KnotMode::G2;
  if (r.C == 1) return KnotMode::C1;
  if (r.G == 1) return KnotMode::G1;
  return KnotMode::C0;
}

// ---- every example ----------------------------------------------------------------------------------------------

TEST(Examples, EveryFileOpensAndHasATableEntry) {
  std::set<std::string> files, table;
  for (const Example& e : examples()) files.insert(e.name);
  for (const auto& [name, joints] : expectedJoints()) table.insert(name);
  EXPECT_EQ(files, table) << "each example in " << CONTINUUM_EXAMPLES_DIR << " needs its line in expectedJoints()";
  EXPECT_GE(files.size(), 7u);
}

TEST(Examples, EachHasANonEmptyOneLineCaption) {
  for (const Example& e : examples()) {
    SCOPED_TRACE(e.name);
    const std::string& caption = e.document.caption;
    EXPECT_FALSE(caption.empty());
    EXPECT_LE(caption.size(), kMaxCaptionBytes);
    EXPECT_TRUE(std::none_of(caption.begin(), caption.end(), [](char c) {
      return static_cast<unsigned char>(c) < 0x20;
    })) << caption;
    // A sentence, not a label: at least a few words.
    EXPECT_GE(std::count(caption.begin(), caption.end(), ' '), 5) << caption;
    std::printf("%-26s %s\n", e.name.c_str(), caption.c_str());
  }
}

TEST(Examples, EachIsInTheWritersOwnLayout) {
  // Opening an example and saving it without an edit changes no byte of a `handles` curve: the file is what
  // the program writes for what it reads.
  for (const Example& e : examples()) {
    SCOPED_TRACE(e.name);
    const auto read = parseDocument(e.text);
    ASSERT_TRUE(read.ok()) << read.error().message;
    const auto written = serializeDocument(*read);
    ASSERT_TRUE(written.ok()) << written.error().message;
    EXPECT_EQ(*written, e.text);
  }
}

TEST(Examples, JointsAreWhatTheCaptionsSay) {
  std::printf("joint tolerance %g\n", kDefaultJointTolerance);
  for (const Example& e : examples()) {
    SCOPED_TRACE(e.name);
    const auto expected = expectedJoints().find(e.name);
    if (expected == expectedJoints().end()) continue;  // reported by EveryFileOpensAndHasATableEntry
    ASSERT_EQ(e.document.curves.size(), expected->second.size());
    for (std::size_t ci = 0; ci < e.document.curves.size(); ++ci) {
      const Curve& c = e.document.curves[ci];
      std::vector<CG> measured;
      for (const JointReport& r : classifyJoints(toSpline(c))) measured.emplace_back(r.C, r.G);
      EXPECT_EQ(measured, expected->second[ci]) << "curve " << c.id;
    }
  }
}

TEST(Examples, EveryKnotsModeIsMetByItsJointAndIsWhatItMeasures) {
  for (const Example& e : examples()) {
    for (const Curve& c : e.document.curves) {
      for (const JointReport& r : classifyJoints(toSpline(c))) {
        const Knot& k = c.knots[static_cast<std::size_t>(r.index)];
        SCOPED_TRACE(e.name + ", curve " + std::to_string(c.id) + ", knot " + std::to_string(r.index));
        EXPECT_TRUE(modeHolds(k.mode, r)) << name(k.mode) << " with C = " << r.C << ", G = " << r.G;
        // An example showing a mode shows exactly that mode, not more.
        EXPECT_STREQ(name(k.mode), name(measuredMode(r))) << "C = " << r.C << ", G = " << r.G;
      }
    }
  }
}

TEST(Examples, InterpolatingCurvesAreC2AtEveryJoint) {
  for (const Example& e : examples()) {
    for (const Curve& c : e.document.curves) {
      if (c.kind != CurveKind::Interpolate) continue;
      for (const JointReport& r : classifyJoints(toSpline(c))) {
        EXPECT_EQ(r.C, 2) << e.name << ", curve " << c.id << ", joint " << r.index;
      }
    }
  }
}

TEST(Examples, StoredInterpolationAgreesWithTheProgramsDerivation) {
  // The generator's t (its parameterizations) and handles (a dense solve for the knot velocities) against the
  // program's (a tridiagonal solve), which openInput put in place of them.
  const double tolerance = 1e-12;
  std::printf("relative tolerance %g (t: of the curve's parameter range; handles: of its knots' extent)\n", tolerance);
  int curves = 0;
  for (const Example& e : examples()) {
    const auto stored = parseDocument(e.text);
    ASSERT_TRUE(stored.ok()) << stored.error().message;
    for (std::size_t ci = 0; ci < e.document.curves.size(); ++ci) {
      const Curve& derived = e.document.curves[ci];
      if (derived.kind != CurveKind::Interpolate) continue;
      ++curves;
      const Curve& file = stored->curves[ci];
      Box<2> box;
      for (const Knot& k : derived.knots) box.add(k.p);
      const double range = (derived.closed ? derived.tClose : derived.knots.back().t) - derived.knots.front().t;
      const BezierSpline2 a = toSpline(file), b = toSpline(derived);
      ASSERT_EQ(a.segments.size(), b.segments.size());
      double dt = std::abs(file.tClose - derived.tClose), dp = 0;
      for (std::size_t i = 0; i < a.knots.size(); ++i) dt = std::max(dt, std::abs(a.knots[i] - b.knots[i]));
      for (std::size_t s = 0; s < a.segments.size(); ++s)
        for (int j = 0; j < 4; ++j) dp = std::max(dp, glm::length(a.segments[s].p[j] - b.segments[s].p[j]));
      std::printf("%s, curve %lld (%s): t within %.2g of %.3g, handles within %.2g of %.3g\n", e.name.c_str(),
                  static_cast<long long>(derived.id), name(derived.interpolation.parameterization), dt, range, dp,
                  box.extent());
      EXPECT_LE(dt, tolerance * range) << e.name << ", curve " << derived.id;
      EXPECT_LE(dp, tolerance * box.extent()) << e.name << ", curve " << derived.id;
    }
  }
  EXPECT_GE(curves, 8);  // 2 circle arcs, 5 parameterizations, 1 closed curve
}

TEST(Examples, EachViewFramesItsCurves) {
  for (const Example& e : examples()) {
    SCOPED_TRACE(e.name);
    const WorldRect& v = e.document.view;
    Box<2> knots;
    for (const Curve& c : e.document.curves) {
      for (const Bezier2& s : toSpline(c).segments) {
        for (const Vec2& p : s.p) {
          EXPECT_TRUE(p.x > v.x0 && p.x < v.x1 && p.y > v.y0 && p.y < v.y1) << "(" << p.x << ", " << p.y << ")";
        }
      }
      for (const Knot& k : c.knots) knots.add(k.p);
    }
    // The knots fill at least half the view along one axis: it frames them, not the whole plane.
    const double fill = std::max((knots.hi.x - knots.lo.x) / (v.x1 - v.x0), (knots.hi.y - knots.lo.y) / (v.y1 - v.y0));
    EXPECT_GE(fill, 0.5);
  }
}

// ---- one example at a time ------------------------------------------------------------------------------------

/// Curvature at the start (atEnd false) or end of an open curve.
double endCurvature(const Curve& c, bool atEnd) {
  const BezierSpline2 s = toSpline(c);
  const auto k = atEnd ? curvature(s.segments.back(), 1.0) : curvature(s.segments.front(), 0.0);
  EXPECT_TRUE(k.has_value());
  return k.value_or(0.0);
}

TEST(Examples, CircleKnotsAreEvery7Point5DegreesOnTheUnitCircle) {
  const Example& e = example("circle-bessel-vs-natural");
  ASSERT_EQ(e.document.curves.size(), 2u);
  const double step = 7.5 * std::numbers::pi / 180.0;
  double worstRadius = 0, worstStep = 0;
  for (const Curve& c : e.document.curves) {
    EXPECT_EQ(c.kind, CurveKind::Interpolate);
    EXPECT_FALSE(c.closed);
    EXPECT_TRUE(c.comb.on);
    for (std::size_t i = 0; i < c.knots.size(); ++i) {
      const Vec2 p = c.knots[i].p;
      worstRadius = std::max(worstRadius, std::abs(glm::length(p) - 1.0));
      // Every knot at a whole multiple of 7.5°.
      const double turns = std::atan2(p.y, p.x) / step;
      worstStep = std::max(worstStep, std::abs(turns - std::round(turns)) * step);
      if (i == 0) continue;
      const Vec2 q = c.knots[i - 1].p;
      const double angle = std::atan2(q.x * p.y - q.y * p.x, glm::dot(q, p));  // counterclockwise from q to p
      worstStep = std::max(worstStep, std::abs(angle - step));
    }
  }
  std::printf("| |p| - 1 | <= %.2g, angles within %.2g rad of 7.5 degrees (bound 1e-12)\n", worstRadius, worstStep);
  EXPECT_LE(worstRadius, 1e-12);
  EXPECT_LE(worstStep, 1e-12);
  // Distinct colours, and one comb scale so the two combs compare tooth for tooth.
  EXPECT_NE(e.document.curves[0].style.color, e.document.curves[1].style.color);
  EXPECT_EQ(e.document.curves[0].comb.scale, e.document.curves[1].comb.scale);
  EXPECT_TRUE(e.document.curves[0].comb.scale.has_value());
}

TEST(Examples, CircleBesselEndsKeepTheCurvatureAndNaturalEndsLoseIt) {
  const Example& e = example("circle-bessel-vs-natural");
  ASSERT_EQ(e.document.curves.size(), 2u);
  const Curve& bessel = e.document.curves[0];
  const Curve& natural = e.document.curves[1];
  for (int end = 0; end < 2; ++end) {
    EXPECT_EQ(bessel.interpolation.end[end], EndCondition::Bessel);
    EXPECT_EQ(natural.interpolation.end[end], EndCondition::Natural);
  }
  EXPECT_EQ(bessel.interpolation.parameterization, natural.interpolation.parameterization);
  // MATH.md §5: with knots every 7.5° the Bessel end keeps κ(t₀) ≥ 0.97, about 1 − 1.4θ² = 0.976 for θ = 7.5°;
  // the natural end has κ = 0. The caption quotes the Bessel value to three places.
  const double kb0 = endCurvature(bessel, false), kb1 = endCurvature(bessel, true);
  const double kn0 = endCurvature(natural, false), kn1 = endCurvature(natural, true);
  std::printf("Bessel end curvatures %.6f %.6f, natural %.3g %.3g\n", kb0, kb1, kn0, kn1);
  const double theta = 7.5 * std::numbers::pi / 180.0;
  for (const double k : {kb0, kb1}) {
    EXPECT_GE(k, 0.97);
    EXPECT_NEAR(k, 1 - 1.4 * theta * theta, 1e-3);
  }
  for (const double k : {kn0, kn1}) EXPECT_LE(std::abs(k), 1e-9);
  char quoted[32];
  std::snprintf(quoted, sizeof quoted, "κ = %.3f", std::min(kb0, kb1));
  EXPECT_NE(e.document.caption.find(quoted), std::string::npos) << quoted << " in " << e.document.caption;
  // Inside, both arcs are close to the circle: at the middle knot the curvature is 1 to 1 %.
  for (const Curve& c : {bessel, natural}) {
    const BezierSpline2 s = toSpline(c);
    const auto k = curvature(s.segments[s.segments.size() / 2], 0.0);
    ASSERT_TRUE(k.has_value());
    EXPECT_NEAR(*k, 1.0, 1e-2) << "curve " << c.id;
  }
}

TEST(Examples, ParameterizationsShareThePointsAndDifferVisibly) {
  const Example& e = example("parameterizations");
  ASSERT_EQ(e.document.curves.size(), 5u);
  const Curve& first = e.document.curves[0];
  std::set<Parameterization> seen;
  std::set<std::string> colours;
  for (const Curve& c : e.document.curves) {
    SCOPED_TRACE("curve " + std::to_string(c.id));
    EXPECT_EQ(c.kind, CurveKind::Interpolate);
    seen.insert(c.interpolation.parameterization);
    colours.insert(c.style.color);
    ASSERT_EQ(c.knots.size(), first.knots.size());
    for (std::size_t i = 0; i < c.knots.size(); ++i) EXPECT_EQ(c.knots[i].p, first.knots[i].p) << "knot " << i;
  }
  EXPECT_EQ(seen, (std::set<Parameterization>{Parameterization::Uniform, Parameterization::Chordal,
                                              Parameterization::Centripetal, Parameterization::Foley,
                                              Parameterization::Affine}));
  EXPECT_EQ(colours.size(), 5u);
  // The points are irregularly spaced, so every two curves part somewhere by more than 1 % of the points'
  // extent (12 pixels when the view is 1200 pixels wide): measured at the midpoints of the segments.
  Box<2> box;
  for (const Knot& k : first.knots) box.add(k.p);
  for (std::size_t a = 0; a < 5; ++a) {
    for (std::size_t b = a + 1; b < 5; ++b) {
      const BezierSpline2 sa = toSpline(e.document.curves[a]), sb = toSpline(e.document.curves[b]);
      double apart = 0;
      for (std::size_t s = 0; s < sa.segments.size(); ++s)
        apart = std::max(apart, glm::length(evaluate(sa.segments[s], 0.5) - evaluate(sb.segments[s], 0.5)));
      std::printf("%-11s vs %-11s: %.3f apart (extent %.3f)\n",
                  name(e.document.curves[a].interpolation.parameterization),
                  name(e.document.curves[b].interpolation.parameterization), apart, box.extent());
      EXPECT_GT(apart, 0.01 * box.extent());
    }
  }
}

TEST(Examples, ClosedCurveOfThreeKnots) {
  const Example& e = example("closed-n3");
  ASSERT_EQ(e.document.curves.size(), 1u);
  const Curve& c = e.document.curves[0];
  EXPECT_TRUE(c.closed);
  EXPECT_EQ(c.kind, CurveKind::Interpolate);
  EXPECT_EQ(c.knots.size(), 3u);
}

TEST(Examples, C1WithUnequalIntervalsIsNotMirrorSymmetric) {
  const Example& e = example("c1-unequal");
  ASSERT_EQ(e.document.curves.size(), 2u);
  for (const Curve& c : e.document.curves) {
    ASSERT_EQ(c.knots.size(), 3u);
    const double d0 = c.knots[1].t - c.knots[0].t, d1 = c.knots[2].t - c.knots[1].t;
    EXPECT_EQ(d1, 2 * d0) << "curve " << c.id << ": Δ₀ : Δ₁ = 1 : 2";
  }
  // MATH.md §3: C¹ puts the handles in the ratio of the intervals; the copy has mirrored handles.
  const Knot& k = e.document.curves[0].knots[1];
  const double in = glm::length(k.p - k.in), out = glm::length(k.out - k.p);
  EXPECT_NEAR(out / in, 2.0, 1e-12);
  const Knot& mirrored = e.document.curves[1].knots[1];
  EXPECT_NEAR(glm::length(mirrored.out - mirrored.p) / glm::length(mirrored.p - mirrored.in), 1.0, 1e-12);
  const auto joint = classifyJoints(toSpline(e.document.curves[0]));
  ASSERT_EQ(joint.size(), 1u);
  EXPECT_EQ(joint[0].C, 1);
  ASSERT_TRUE(joint[0].speedRatio.has_value());
  EXPECT_NEAR(*joint[0].speedRatio, 1.0, 1e-12);  // equal velocities, from unequal handles
}

TEST(Examples, G2WithoutC1) {
  const Example& e = example("g2-not-c1");
  ASSERT_EQ(e.document.curves.size(), 1u);
  const auto joint = classifyJoints(toSpline(e.document.curves[0]));
  ASSERT_EQ(joint.size(), 1u);
  EXPECT_EQ(joint[0].G, 2);
  EXPECT_EQ(joint[0].C, 0);
  // "aligned handles 1 : 2 over equal intervals, so the velocity jumps": the speed doubles.
  ASSERT_TRUE(joint[0].speedRatio.has_value());
  EXPECT_NEAR(*joint[0].speedRatio, 2.0, 1e-12);
  const Curve& c = e.document.curves[0];
  EXPECT_EQ(c.knots[1].t - c.knots[0].t, c.knots[2].t - c.knots[1].t);
}

// ---- the overlays each example opens with -----------------------------------------------------------------------

/// Where an example's particle sits, written by hand from its caption: on the curve at `curve` (an index into
/// the document's curves), exactly at the joint of knot `knot`, with that knot's construction; or, for a plot
/// only, at the curve's first knot.
struct Shown {
  std::size_t curve = 0;
  std::size_t knot = 0;
  bool particle = false;  ///< The particle and the construction at that joint.
  OverlayPlots plots;
  bool parameterizations = false;
};

const std::map<std::string, Shown>& expectedOverlays() {
  static const std::map<std::string, Shown> table = {
      // "as the plots of the red curve's κ show": the natural arc, the second curve.
      {"circle-bessel-vs-natural", {1, 0, false, {false, true, true}, false}},
      // "the plots show the chordal curve's κ": the second curve; the other parameterizations on.
      {"parameterizations", {1, 0, false, {false, true, true}, true}},
      // "the particle at the closing joint": knot 0.
      {"closed-n3", {0, 0, true, {}, false}},
      // "at the G² joint": the fifth knot, C⁰ G¹ C¹ G² C² from the second.
      {"joint-modes", {0, 4, true, {}, false}},
      // "the particle at the joint" of the blue curve, its speed plotted.
      {"c1-unequal", {0, 1, true, {true, false, false}, false}},
      // "the particle's speed doubles at the joint", yet the curvature is continuous: both plotted.
      {"g2-not-c1", {0, 1, true, {true, true, false}, false}},
  };
  return table;
}

TEST(Examples, OverlaysNameAnExistingCurveAndKnotWithTInItsRange) {
  int withOverlays = 0;
  for (const Example& e : examples()) {
    SCOPED_TRACE(e.name);
    const OverlaySettings& o = e.document.overlays;
    if (o == OverlaySettings{}) continue;
    ++withOverlays;
    ASSERT_TRUE(o.curve.has_value());
    const auto at = findCurve(e.document, *o.curve);
    ASSERT_TRUE(at.has_value()) << "curve " << *o.curve;
    const Curve& c = e.document.curves[static_cast<std::size_t>(*at)];
    const double t0 = c.knots.front().t, t1 = c.closed ? c.tClose : c.knots.back().t;
    EXPECT_GE(o.t, t0);
    EXPECT_LE(o.t, t1);
    if (o.construction) {
      const auto knot = findKnot(e.document, *o.construction);
      ASSERT_TRUE(knot.has_value()) << "knot " << *o.construction;
      EXPECT_EQ(knot->curve, *at) << "the construction's knot is on the cursor's curve";
    }
    // Only what the editor can show: no inset the render leaves out, no tint without a drag.
    EXPECT_FALSE(o.hodograph);
    EXPECT_FALSE(o.influence);
  }
  EXPECT_EQ(withOverlays, static_cast<int>(expectedOverlays().size()));
}

TEST(Examples, OverlaysShowWhatTheCaptionsSay) {
  for (const auto& [name, shown] : expectedOverlays()) {
    SCOPED_TRACE(name);
    const Example& e = example(name);
    const OverlaySettings& o = e.document.overlays;
    ASSERT_GT(e.document.curves.size(), shown.curve);
    const Curve& c = e.document.curves[shown.curve];
    ASSERT_GT(c.knots.size(), shown.knot);
    const Knot& k = c.knots[shown.knot];
    EXPECT_EQ(o.curve, c.id);
    // Exactly the knot's t (as the program derives it for an interpolate curve): both one-sided sets show.
    EXPECT_EQ(o.t, k.t);
    EXPECT_EQ(o.particle, shown.particle);
    if (shown.particle) {
      EXPECT_EQ(o.construction, k.id);
      const auto cursor = cursorKinematics(toSpline(c), o.t);
      EXPECT_TRUE(cursor.atJoint);
      EXPECT_EQ(cursor.joint, static_cast<int>(shown.knot));
    } else {
      EXPECT_FALSE(o.construction.has_value());
    }
    EXPECT_EQ(o.plots, shown.plots);
    EXPECT_EQ(o.parameterizations, shown.parameterizations);
    if (o.parameterizations) {
      EXPECT_EQ(c.kind, CurveKind::Interpolate);
    }
  }
}

/// The construction at the knot the overlays show.
JointConstruction shownConstruction(const std::string& name) {
  const Example& e = example(name);
  const OverlaySettings& o = e.document.overlays;
  EXPECT_TRUE(o.construction.has_value());
  const auto at = findKnot(e.document, o.construction.value_or(0));
  EXPECT_TRUE(at.has_value());
  if (!at) return {};
  const auto j =
      jointConstruction(e.document.curves[static_cast<std::size_t>(at->curve)], static_cast<std::size_t>(at->knot));
  EXPECT_TRUE(j.has_value());
  return j.value_or(JointConstruction{});
}

/// A length tolerance: 1e-12 of the extent of a curve's knots and handles.
double lengthTolerance(const JointConstruction& j) {
  Box<2> box;
  for (const Vec2 p : {j.k, j.before1, j.before2, j.after1, j.after2}) box.add(p);
  return 1e-12 * box.extent();
}

TEST(Examples, JointModesConstructionAtTheG2Joint) {
  // "G² equal curvature too (C¹, not C²)", "one velocity, the A-frame stays open and the triangles' areas are
  // 1 : 1 = a³ : b³".
  const JointConstruction j = shownConstruction("joint-modes");
  EXPECT_EQ(j.intervalRatio, 1.0);  // t = 3, 4, 5
  ASSERT_TRUE(j.lengthRatio && j.areaRatio && j.cubeRatio);
  EXPECT_NEAR(*j.lengthRatio, 1.0, 1e-12);
  EXPECT_GT(j.dGap, 0.01);  // open: not C²
  EXPECT_NEAR(*j.cubeRatio, 1.0, 1e-12);
  EXPECT_NEAR(*j.areaRatio, *j.cubeRatio, 1e-12);
  EXPECT_GT(j.areaBefore * j.areaAfter, 0.0);  // one sign, as G² needs
  // The C² knot next to it closes its A-frame.
  const Curve& c = example("joint-modes").document.curves[0];
  const auto c2 = jointConstruction(c, 5);
  ASSERT_TRUE(c2.has_value());
  EXPECT_LE(c2->dGap, lengthTolerance(*c2));
}

TEST(Examples, C1UnequalConstruction) {
  // "the handles are in the ratio of the intervals": a : b = Δ₀ : Δ₁ = 1 : 2.
  const JointConstruction j = shownConstruction("c1-unequal");
  EXPECT_EQ(j.intervalRatio, 0.5);
  ASSERT_TRUE(j.lengthRatio.has_value());
  EXPECT_NEAR(*j.lengthRatio, j.intervalRatio, 1e-12);
  EXPECT_GT(j.dGap, 0.01);  // C¹ only: the A-frame is open
  // The grey copy: mirrored handles, a : b = 1 against 1 : 2.
  const auto grey = jointConstruction(example("c1-unequal").document.curves[1], 1);
  ASSERT_TRUE(grey.has_value() && grey->lengthRatio.has_value());
  EXPECT_NEAR(*grey->lengthRatio, 1.0, 1e-12);
  EXPECT_EQ(grey->intervalRatio, 0.5);
}

TEST(Examples, G2NotC1Construction) {
  // "aligned handles 1 : 2 over equal intervals", "the triangles' areas are 1 : 8 = a³ : b³".
  const JointConstruction j = shownConstruction("g2-not-c1");
  EXPECT_EQ(j.intervalRatio, 1.0);
  ASSERT_TRUE(j.lengthRatio && j.areaRatio && j.cubeRatio);
  EXPECT_NEAR(*j.lengthRatio, 0.5, 1e-12);
  EXPECT_NEAR(*j.cubeRatio, 0.125, 1e-12);
  EXPECT_NEAR(*j.areaRatio, *j.cubeRatio, 1e-12);
  EXPECT_GT(j.areaBefore * j.areaAfter, 0.0);
  // The particle: the speed doubles across the joint, the curvature does not change.
  const Example& e = example("g2-not-c1");
  const auto cursor = cursorKinematics(toSpline(e.document.curves[0]), e.document.overlays.t);
  ASSERT_TRUE(cursor.speedRatio && cursor.before.curvature && cursor.after.curvature);
  EXPECT_NEAR(*cursor.speedRatio, 2.0, 1e-12);
  EXPECT_NEAR(*cursor.after.curvature, *cursor.before.curvature, 1e-9 * std::abs(*cursor.before.curvature));
}

TEST(Examples, ClosedN3ConstructionAtTheClosingJoint) {
  // "the particle at the closing joint has one velocity and one acceleration, and the A-frame closes".
  const JointConstruction j = shownConstruction("closed-n3");
  EXPECT_EQ(j.knot, 0u);
  ASSERT_TRUE(j.lengthRatio.has_value());
  EXPECT_NEAR(*j.lengthRatio, j.intervalRatio, 1e-12);
  EXPECT_LE(j.dGap, lengthTolerance(j));
  const Example& e = example("closed-n3");
  const auto cursor = cursorKinematics(toSpline(e.document.curves[0]), e.document.overlays.t);
  EXPECT_TRUE(cursor.atJoint);
  EXPECT_LE(glm::length(cursor.after.velocity - cursor.before.velocity), 1e-12 * glm::length(cursor.before.velocity));
  EXPECT_LE(glm::length(cursor.after.acceleration - cursor.before.acceleration),
            1e-12 * glm::length(cursor.before.acceleration));
}

}  // namespace
}  // namespace continuum::core
