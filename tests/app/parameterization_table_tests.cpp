// The parameterizations overlay's table (app/overlay_scene.hpp parameterizationRows): its knot sequences
// against ones computed here by hand from MATH.md §6 (uniform Δᵢ = 1, chordal Δᵢ = dᵢ, centripetal
// Δᵢ = √dᵢ), its colours, the row of the curve's own parameterization, and the text the table shows.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "app/overlay_scene.hpp"
#include "core/edit.hpp"

namespace continuum {
namespace {

using core::Vec2;

// Distances 3, 4, 1 between consecutive points (a 3-4-5 corner, then one more unit up); back to the start
// from (3, 5) is √34.
core::Curve fourPoints(core::Parameterization own, bool closed = false) {
  core::Curve c;
  c.id = 1;
  c.kind = core::CurveKind::Interpolate;
  c.closed = closed;
  c.interpolation.parameterization = own;
  c.style.color = "#102030";
  for (const Vec2& p : {Vec2{0.0, 0.0}, Vec2{3.0, 0.0}, Vec2{3.0, 4.0}, Vec2{3.0, 5.0}}) {
    core::Knot& k = c.knots.emplace_back();
    k.id = static_cast<std::int64_t>(c.knots.size()) + 1;
    k.p = p;
  }
  return c;
}

void expectKnots(const std::vector<double>& actual, const std::vector<double>& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(actual[i], expected[i], 1e-12) << "t_" << i;
}

TEST(ParameterizationTable, FourPointsGiveTheHandComputedSequences) {
  const std::vector<app::ParameterizationRow> rows =
      app::parameterizationRows(fourPoints(core::Parameterization::Chordal));
  ASSERT_EQ(rows.size(), 5u);
  const double r3 = std::sqrt(3.0);
  expectKnots(rows[0].knots, {0.0, 1.0, 2.0, 3.0});
  expectKnots(rows[1].knots, {0.0, 3.0, 7.0, 8.0});
  expectKnots(rows[2].knots, {0.0, r3, r3 + 2.0, r3 + 3.0});
  // Foley and affine: a sequence starting at 0 and increasing, one knot per point.
  for (std::size_t r : {3u, 4u}) {
    ASSERT_EQ(rows[r].knots.size(), 4u) << rows[r].error;
    EXPECT_EQ(rows[r].knots[0], 0.0);
    for (std::size_t i = 1; i < 4; ++i) EXPECT_GT(rows[r].knots[i], rows[r].knots[i - 1]);
  }
  for (int p = 0; p < 5; ++p) {
    EXPECT_EQ(rows[p].parameterization, static_cast<core::Parameterization>(p));
    EXPECT_EQ(rows[p].own, p == 1) << p;
    EXPECT_TRUE(rows[p].error.empty()) << rows[p].error;
  }
  // Each other row in its overlay colour; the own row in the curve's colour #102030.
  EXPECT_EQ(rows[0].colour, app::overlay_colours::kParameterization[0]);
  EXPECT_EQ(rows[4].colour, app::overlay_colours::kParameterization[4]);
  EXPECT_NEAR(rows[1].colour.r, 0x10 / 255.0, 1e-6);
  EXPECT_NEAR(rows[1].colour.g, 0x20 / 255.0, 1e-6);
  EXPECT_NEAR(rows[1].colour.b, 0x30 / 255.0, 1e-6);
}

TEST(ParameterizationTable, AClosedCurveEndsWithTheClosingKnot) {
  const std::vector<app::ParameterizationRow> rows =
      app::parameterizationRows(fourPoints(core::Parameterization::Uniform, true));
  EXPECT_TRUE(rows[0].own);
  EXPECT_FALSE(rows[1].own);
  expectKnots(rows[0].knots, {0.0, 1.0, 2.0, 3.0, 4.0});
  expectKnots(rows[1].knots, {0.0, 3.0, 7.0, 8.0, 8.0 + std::sqrt(34.0)});
  const double r3 = std::sqrt(3.0);
  expectKnots(rows[2].knots, {0.0, r3, r3 + 2.0, r3 + 3.0, r3 + 3.0 + std::pow(34.0, 0.25)});
}

TEST(ParameterizationTable, CoincidentPointsExplainWhyAMetricGivesNoKnots) {
  core::Curve c = fourPoints(core::Parameterization::Uniform);
  c.knots[2].p = c.knots[1].p;
  const std::vector<app::ParameterizationRow> rows = app::parameterizationRows(c);
  expectKnots(rows[0].knots, {0.0, 1.0, 2.0, 3.0});  // MATH.md §6: uniform does not look at the points.
  EXPECT_TRUE(rows[1].knots.empty());
  EXPECT_NE(rows[1].error.find("coincide"), std::string::npos) << rows[1].error;
}

TEST(ParameterizationTable, HiddenParameterizationsAreNotDrawn) {
  core::Document doc;
  doc.curves.push_back(fourPoints(core::Parameterization::Chordal));
  ASSERT_TRUE(core::deriveInterpolation(doc.curves[0]));
  doc.overlays.curve = 1;
  doc.overlays.parameterizations = true;
  doc.overlays.parameterizationShown = {false, true, true, false, true};  // uniform and foley hidden
  app::SceneOptions options;
  options.editorStyle = true;
  render::Scene scene;
  app::appendOverlays(doc, options, std::nullopt, scene);
  // Chordal is the curve's own (not an overlay stroke, whatever its flag): centripetal and affine remain.
  ASSERT_EQ(scene.curves.size(), 2u);
  EXPECT_EQ(scene.curves[0].colour, app::overlay_colours::kParameterization[2]);
  EXPECT_EQ(scene.curves[1].colour, app::overlay_colours::kParameterization[4]);
  doc.overlays.parameterizationShown = {};
  render::Scene none;
  app::appendOverlays(doc, options, std::nullopt, none);
  EXPECT_TRUE(none.curves.empty());
}

TEST(ParameterizationTable, CombsInTheirColoursAtTheCurvesScale) {
  core::Document doc;
  doc.curves.push_back(fourPoints(core::Parameterization::Chordal));
  doc.curves[0].comb.scale = 0.5;  // Locked: every comb at 0.5 units² per unit of curvature.
  ASSERT_TRUE(core::deriveInterpolation(doc.curves[0]));
  doc.overlays.curve = 1;
  doc.overlays.parameterizations = true;
  doc.overlays.parameterizationShown = {true, true, false, false, false};  // uniform only (chordal is the curve)
  app::SceneOptions options;
  options.editorStyle = true;
  render::Scene off;
  app::appendOverlays(doc, options, std::nullopt, off);
  EXPECT_TRUE(off.combTeeth.empty());
  doc.overlays.parameterizationCombs = true;
  render::Scene scene;
  app::appendOverlays(doc, options, std::nullopt, scene);
  ASSERT_EQ(scene.combTeeth.size(), 1u);
  const render::SegmentSet& teeth = scene.combTeeth[0];
  const render::Rgba red = app::overlay_colours::kParameterization[0];
  EXPECT_FLOAT_EQ(teeth.colour.r, 0.5f * (red.r + 1.0f));
  EXPECT_FLOAT_EQ(teeth.colour.g, 0.5f * (red.g + 1.0f));
  EXPECT_FLOAT_EQ(teeth.colour.b, 0.5f * (red.b + 1.0f));
  // The teeth at knot 1 are 0.5 κ long, κ of the uniform curve there by the Bezier formula (MATH.md §7):
  // κ(0) = 2/3 |(b1 − b0) × (b2 − b1)| / |b1 − b0|³ on the segment that starts there.
  core::Curve uniform = doc.curves[0];
  uniform.interpolation.parameterization = core::Parameterization::Uniform;
  ASSERT_TRUE(core::deriveInterpolation(uniform));
  const Vec2 b0 = uniform.knots[1].p, b1 = uniform.knots[1].out, b2 = uniform.knots[2].in;
  const Vec2 d1 = b1 - b0, d2 = b2 - b1;
  const double kappa = 2.0 / 3.0 * std::abs(d1.x * d2.y - d1.y * d2.x) / std::pow(std::hypot(d1.x, d1.y), 3);
  ASSERT_GT(kappa, 0.0);
  int atKnot = 0;
  for (std::size_t i = 0; i < teeth.a.size(); ++i) {
    if (std::hypot(teeth.a[i].x - b0.x, teeth.a[i].y - b0.y) > 1e-12) continue;
    ++atKnot;
    EXPECT_NEAR(std::hypot(teeth.b[i].x - teeth.a[i].x, teeth.b[i].y - teeth.a[i].y), 0.5 * kappa, 1e-9);
  }
  EXPECT_EQ(atKnot, 2);  // The end of segment 0 and the start of segment 1 (C²: the same κ).
}

TEST(ParameterizationTable, LongSequencesAreElidedInTheMiddle) {
  EXPECT_EQ(app::knotSequenceText({0.0, 1.0, 2.0, 3.0}, 8), "0, 1, 2, 3");
  EXPECT_EQ(app::knotSequenceText({0.0, 1.7320508075688772, 3.7320508075688772}, 8), "0, 1.732, 3.732");
  const std::vector<double> ten = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  EXPECT_EQ(app::knotSequenceText(ten, 5), "0, 1, 2, \u2026, 8, 9");
  EXPECT_EQ(app::knotSequenceText(ten, 10), "0, 1, 2, 3, 4, 5, 6, 7, 8, 9");
  EXPECT_EQ(app::knotSequenceText({}, 5), "");
  // The tooltip's text reads back exactly.
  EXPECT_EQ(app::knotSequenceFullText({0.0, 0.1, 1.7320508075688772, 1e-08}), "0, 0.1, 1.7320508075688772, 1e-08");
}

}  // namespace
}  // namespace continuum
