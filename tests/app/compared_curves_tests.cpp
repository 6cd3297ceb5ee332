// The curves the plots compare (app/compared_curves.hpp) and their shared value range (sharedRange in
// app/curvature_plot.hpp), against values worked out by hand: two circle arcs of radii 1 and 2, each plotted
// with its own κ (MATH.md §7, κ = (ẋ_x ẍ_y − ẋ_y ẍ_x) / ‖ẋ‖³ from the Bernstein derivatives written out here,
// ≈ 1/r), each in its curve's colour; the lecture's two comparison examples named by what sets their curves
// apart; the parameterizations overlay's curves (uniform knots 0, 1, ..., 6) in the overlay's colours, not
// plotted twice when the document holds them already; then the widget with two curves: both drawn, one
// range, and a click on it still reports a place on the followed curve.
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <imgui.h>

#include "app/compared_curves.hpp"
#include "app/curvature_plot.hpp"
#include "core/io/document_io.hpp"

namespace continuum::app {
namespace {

using core::Vec2;

const std::string kExamples = CONTINUUM_EXAMPLES_DIR;

/// A handle curve of `arcs` 45° arcs of the circle of radius r about the origin from angle 0, knots one
/// unit of t apart; each arc the standard cubic (handles 4/3 tan(θ/4) r along the end tangents).
core::Curve arc(std::int64_t id, double r, int arcs, const std::string& colour) {
  const double theta = std::numbers::pi / 4, h = 4.0 / 3.0 * std::tan(theta / 4) * r;
  core::Curve c;
  c.id = id;
  c.style.color = colour;
  for (int i = 0; i <= arcs; ++i) {
    const double a = i * theta;
    const Vec2 p{r * std::cos(a), r * std::sin(a)}, tangent{-std::sin(a), std::cos(a)};
    core::Knot k;
    k.id = 100 * id + i;
    k.p = p;
    k.in = i > 0 ? p - h * tangent : p;
    k.out = i < arcs ? p + h * tangent : p;
    k.t = i;
    c.knots.push_back(k);
  }
  return c;
}

/// κ of segment `j` of `c` at u, by MATH.md §7 from the cubic's derivatives in u (the interval's scale
/// cancels in the quotient).
double handKappa(const core::Curve& c, int j, double u) {
  const Vec2 p0 = c.knots[j].p, p1 = c.knots[j].out, p2 = c.knots[j + 1].in, p3 = c.knots[j + 1].p;
  const Vec2 d = 3.0 * ((1 - u) * (1 - u) * (p1 - p0) + 2 * u * (1 - u) * (p2 - p1) + u * u * (p3 - p2));
  const Vec2 dd = 6.0 * ((1 - u) * (p2 - 2.0 * p1 + p0) + u * (p3 - 2.0 * p2 + p1));
  return (d.x * dd.y - d.y * dd.x) / std::pow(std::hypot(d.x, d.y), 3);
}

core::Document load(const std::string& name) {
  auto doc = core::loadDocument(kExamples + "/" + name);
  EXPECT_TRUE(doc.ok()) << name;
  return doc.ok() ? doc.value() : core::Document{};
}

TEST(ComparedCurves, TwoCircleArcsArePlottedEachWithItsOwnCurvatureAndColour) {
  core::Document doc;
  doc.curves.push_back(arc(1, 1.0, 2, "#b03a2e"));
  doc.curves.push_back(arc(2, 2.0, 4, "#1e8449"));
  ComparedCurves compared;
  compared.update(doc, 1, 500);
  ASSERT_EQ(compared.others().size(), 1u);
  const PlotCurve& other = compared.others()[0];
  EXPECT_EQ(other.colour, (render::Rgb{0x1e, 0x84, 0x49}));
  EXPECT_EQ(compared.name(), "curve 1");
  EXPECT_EQ(other.name, "curve 2");
  EXPECT_EQ(curveColour("#b03a2e"), (render::Rgb{176, 58, 46}));
  const PlotSeries& s = *other.series;
  ASSERT_EQ(s.segmentCount(), 4);
  EXPECT_EQ(s.domain(PlotAxis::T), (std::pair<double, double>{0.0, 4.0}));
  // Its samples are the radius-2 arc's: κ by hand at every sample, ≈ 1/2 (the cubic's error, 1.45e-3 / r).
  for (const PlotSample& sample : s.samples()) {
    ASSERT_TRUE(sample.kappa);
    EXPECT_NEAR(*sample.kappa, handKappa(doc.curves[1], sample.segment, sample.u), 1e-12);
    EXPECT_NEAR(*sample.kappa, 0.5, 2e-3 / 2.0);
  }
  // And at a few t that are no sample's.
  for (const double t : {0.3, 1.77, 3.05}) {
    const core::SplineParam p = s.locate(PlotAxis::T, t);
    EXPECT_EQ(p.segment, static_cast<int>(t));
    EXPECT_NEAR(*s.kappa(p), handKappa(doc.curves[1], p.segment, t - p.segment), 1e-12) << t;
  }
  // Following the other curve swaps them; the first's series is then the radius-1 arc's.
  compared.update(doc, 2, 500);
  ASSERT_EQ(compared.others().size(), 1u);
  EXPECT_EQ(compared.others()[0].colour, (render::Rgb{176, 58, 46}));
  for (const PlotSample& sample : compared.others()[0].series->samples()) EXPECT_NEAR(*sample.kappa, 1.0, 2e-3);
  // A curve alone: nothing beside it.
  doc.curves.pop_back();
  compared.update(doc, 1, 500);
  EXPECT_TRUE(compared.others().empty());
}

TEST(ComparedCurves, TheLecturesComparisonsAreNamedByWhatSetsTheirCurvesApart) {
  const core::Document circle = load("circle-bessel-vs-natural.continuum.json");
  ComparedCurves compared;
  compared.update(circle, 23, 500);  // The natural arc (red).
  EXPECT_EQ(compared.name(), "natural ends");
  ASSERT_EQ(compared.others().size(), 1u);
  EXPECT_EQ(compared.others()[0].name, "Bessel ends");
  EXPECT_EQ(compared.others()[0].colour, (render::Rgb{0x1f, 0x3a, 0x93}));

  // Five stored curves under five parameterizations, the overlay on the chordal one: the overlay's four
  // curves are the stored ones, each plotted once, in the stored colours.
  core::Document five = load("parameterizations.continuum.json");
  ASSERT_TRUE(five.overlays.parameterizations);
  compared.update(five, 9, 500);
  EXPECT_EQ(compared.name(), "chordal");
  std::vector<std::string> names;
  for (const PlotCurve& c : compared.others()) names.push_back(c.name);
  EXPECT_EQ(names, (std::vector<std::string>{"uniform", "centripetal", "Foley", "affine"}));
  EXPECT_EQ(compared.others()[0].colour, (render::Rgb{0xb0, 0x3a, 0x2e}));

  // The chordal curve alone: the overlay's four curves from its knots, in the overlay's colours; the uniform
  // one has knots at t = 0, 1, ..., 6 (MATH.md §6).
  core::Document one = five;
  std::erase_if(one.curves, [](const core::Curve& c) { return c.id != 9; });
  compared.update(one, 9, 500);
  ASSERT_EQ(compared.others().size(), 4u);
  names.clear();
  for (const PlotCurve& c : compared.others()) names.push_back(c.name);
  EXPECT_EQ(names, (std::vector<std::string>{"uniform", "centripetal", "Foley", "affine"}));
  EXPECT_EQ(compared.others()[0].colour, (render::Rgb{217, 38, 38}));  // kParameterization[0]: 0.85, 0.15, 0.15.
  EXPECT_EQ(compared.others()[0].series->domain(PlotAxis::T), (std::pair<double, double>{0.0, 6.0}));
  // The overlay off: the chordal curve alone.
  one.overlays.parameterizations = false;
  compared.update(one, 9, 500);
  EXPECT_TRUE(compared.others().empty());
}

TEST(SharedRange, OneWildCurveDoesNotFlattenTheOthers) {
  // Alike: the union.
  EXPECT_EQ(sharedRange({{-0.1, 1.1}, {-0.1, 1.4}}), (KappaRange{-0.1, 1.4}));
  // One of four far beyond: the tamer two (spans 1.25 and 1.5) span [-0.5, 1] together (1.5), so the range
  // stops 0.5 × 1.5 beyond that; the third (span 1.75) is within it.
  EXPECT_EQ(sharedRange({{-0.5, 1.0}, {0.0, 1.75}, {-0.25, 1.0}, {-3.0, 60.0}}), (KappaRange{-1.25, 1.75}));
  // Of two, the tamer one sets the core.
  EXPECT_EQ(sharedRange({{0.0, 1.0}, {0.0, 100.0}}), (KappaRange{0.0, 1.5}));
  EXPECT_EQ(sharedRange({{-2.0, 3.0}}), (KappaRange{-2.0, 3.0}));
  // The followed curve is never cut: the wild one of these is what the cursor follows.
  EXPECT_EQ(sharedRange({{0.0, 1.0}, {0.0, 100.0}}, KappaRange{0.0, 100.0}), (KappaRange{0.0, 100.0}));
  EXPECT_EQ(sharedRange({{0.0, 1.0}, {0.0, 100.0}}, KappaRange{-1.0, 0.5}), (KappaRange{-1.0, 1.5}));
  EXPECT_EQ(sharedRange({}), KappaRange{});
}

TEST(CurvaturePlotWidget, TwoCurvesShareOneRangeAndTheClickIsOnTheFollowedOne) {
  // Radius 1 over t 0 ... 2 followed, radius 2 over t 0 ... 4 beside it: the abscissa spans [0, 4], the range
  // is the two curves' union (κ 1 and 1/2: alike), a press in the plot's right half (beyond the followed
  // curve's domain) lands at the followed curve's end.
  core::Document doc;
  doc.curves.push_back(arc(1, 1.0, 2, "#b03a2e"));
  doc.curves.push_back(arc(2, 2.0, 4, "#1e8449"));
  PlotSeries series;
  series.update(doc.curves[0], 600);
  ComparedCurves compared;
  compared.update(doc, 1, 600);
  ImGuiContext* context = ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  unsigned char* pixels = nullptr;
  int w = 0, h = 0;
  io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
  io.DisplaySize = ImVec2(1200, 800);
  io.DeltaTime = 1.0f / 60.0f;
  PlotState state;
  PlotInput input;
  input.others = compared.others();
  input.name = compared.name();
  input.legend = true;
  std::vector<PlotResult> results;
  for (bool down : {false, false, true}) {
    io.MousePos = ImVec2(10 + 650, 10 + 150);
    io.MouseDown[0] = down;
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(1200, 800));
    ImGui::Begin("panel", nullptr, ImGuiWindowFlags_NoDecoration);
    ImGui::SetCursorScreenPos(ImVec2(10, 10));
    results.push_back(drawCurvaturePlot("plot", series, state, input, 700, 300));
    ImGui::End();
    ImGui::Render();
  }
  ASSERT_TRUE(state.lastRange);
  EXPECT_EQ(*state.lastRange,
            sharedRange({series.kappaRange(), compared.others()[0].series->kappaRange()}, series.kappaRange()));
  // Neither runs off it (the followed curve never does): radius 1's κ ≈ 1 is its top.
  EXPECT_GE(state.lastRange->hi, 1.0 - 1e-9);
  EXPECT_LT(state.lastRange->hi, 1.2);
  EXPECT_TRUE(results.back().clicked);
  ASSERT_TRUE(results.back().hovered);
  EXPECT_EQ(series.abscissa(PlotAxis::T, *results.back().hovered), 2.0);
  ImGui::DestroyContext(context);
}

}  // namespace
}  // namespace continuum::app
