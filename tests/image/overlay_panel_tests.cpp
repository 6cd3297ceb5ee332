// The two overlay panels `render --editor-style` draws with ImGui over its picture (app/overlay_panels.hpp):
// the numbers box at the bottom left and the hodograph inset at the bottom right, where the editor's canvas
// has them. Their rectangles are computed here by hand from the picture's size and the UI scale with the
// sizes that header states (at UI scale s: the inset a square of min(220 s, 0.4 × the shorter side) pixels,
// 8 s from the right and bottom edges, outlined in the panels' border colour (90, 98, 110), filled white at
// 92 %; the numbers' text 12 s from the left and bottom edges, the box's white fill at 85 % reaching 6 s
// beyond it, each line as tall as the editor's 20 s px font plus ImGui's item spacing, 4 × 1.5 s). A white
// fill at opacity a over a pixel of darkness d leaves darkness (1 − a) d: a stroke passing under a panel
// is checked to fade by exactly that inside its rectangle and not outside. The inset's arrow is checked
// against x′(t) of a cubic written by hand, and the export of the editor (File > Export PNG, through replay)
// against its own canvas, with both panels on. Every check prints the bound it used and what it measured.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include "image_support.hpp"

namespace continuum::imagetest {
namespace {

struct Colour {
  int r, g, b;
};
constexpr Colour kBorder{90, 98, 110};  // app/ui_style.hpp colours::kPanelBorder.
constexpr Colour kArrow{217, 26, 26};   // The inset's x′ arrow.

bool near(Rgb p, Colour c, int tol) {
  return std::abs(p[0] - c.r) <= tol && std::abs(p[1] - c.g) <= tol && std::abs(p[2] - c.b) <= tol;
}
/// Text ink: the numbers are black; nothing else on these pictures comes close.
bool black(Rgb p) {
  return p[0] < 80 && p[1] < 80 && p[2] < 80;
}

/// The panels' rectangles on a W x H picture at UI scale s, in pixel coordinates (x right, y down), as the
/// file's opening says. The numbers box's right edge depends on the text's width: only its left, top and
/// bottom are known by hand (for `lines` lines of text).
struct Expected {
  double insetX, insetY, insetSide;
  double boxLeft, textLeft, boxTop, boxBottom;
};
Expected expected(int width, int height, double s, int lines) {
  Expected e;
  e.insetSide = std::min(220.0 * s, 0.4 * std::min(width, height));
  e.insetX = width - e.insetSide - 8.0 * s;
  e.insetY = height - e.insetSide - 8.0 * s;
  const double pad = 6.0 * s, lineHeight = 20.0 * s + 4.0 * 1.5 * s;
  e.textLeft = 2 * pad;
  e.boxLeft = pad;
  e.boxTop = height - 2 * pad - lines * lineHeight - pad;
  e.boxBottom = height - pad;
  return e;
}

/// A straight cubic across the whole picture along world y = `y`, from x = -20 to 20 (its knots and their
/// handles far outside the view), with the cursor at its middle, and `overlays` beside the cursor's curve.
std::string lineDocument(double y, const std::string& overlays) {
  const std::string ys = std::to_string(y);
  std::string s = R"({"format": "continuum-document", "version": 1, "overlays": {"curve": 1, "t": 0.5)";
  if (!overlays.empty()) s += ", " + overlays;
  s += R"(}, "curves": [{"id": 1, "kind": "handles", "knots": [)";
  s += R"({"id": 2, "p": [-20, )" + ys + R"(], "in": [-20, )" + ys + R"(], "out": [-20, )" + ys +
       R"(], "t": 0, "mode": "c0"}, )";
  s += R"({"id": 3, "p": [20, )" + ys + R"(], "in": [20, )" + ys + R"(], "out": [20, )" + ys +
       R"(], "t": 1, "mode": "c0"}]}]})";
  return s;
}

constexpr const char* kPanelsOn =
    R"("particle": true, "hodograph": true, "velocity_scale": 0.001, "acceleration_scale": 0.001)";

/// The stroke's darkness in column `x`: the darkest pixel within 6 rows of `row`.
double strokeDarkness(const Image& image, int x, int row) {
  double d = 0.0;
  for (int r = std::max(0, row - 6); r <= std::min(image.height - 1, row + 6); ++r)
    d = std::max(d, darkness(image.at(x, r)));
  return d;
}

/// How much of the inset's outline (its four one-pixel edges, corners left out) is in the border colour.
double outlineShare(const Image& image, const Expected& e) {
  const int x0 = static_cast<int>(e.insetX), y0 = static_cast<int>(e.insetY);
  const int x1 = static_cast<int>(e.insetX + e.insetSide) - 1, y1 = static_cast<int>(e.insetY + e.insetSide) - 1;
  int in = 0, all = 0;
  for (int i = 2; i + 2 <= x1 - x0; ++i) {
    in += near(image.at(x0 + i, y0), kBorder, 40) + near(image.at(x0 + i, y1), kBorder, 40);
    in += near(image.at(x0, y0 + i), kBorder, 40) + near(image.at(x1, y0 + i), kBorder, 40);
    all += 4;
  }
  return static_cast<double>(in) / all;
}

/// Border-coloured pixels in the columns and rows just outside the inset (2 to 4 pixels beyond each edge).
int borderOutside(const Image& image, const Expected& e) {
  const int x0 = static_cast<int>(e.insetX), y0 = static_cast<int>(e.insetY);
  const int x1 = static_cast<int>(e.insetX + e.insetSide) - 1, y1 = static_cast<int>(e.insetY + e.insetSide) - 1;
  int count = 0;
  for (int k = 2; k <= 4; ++k)
    for (int i = 0; i <= x1 - x0; ++i) {
      count += near(image.at(x0 - k, y0 + i), kBorder, 40) + near(image.at(x1 + k, y0 + i), kBorder, 40);
      count += near(image.at(x0 + i, y0 - k), kBorder, 40);
      if (y1 + k < image.height) count += near(image.at(x0 + i, y1 + k), kBorder, 40);
    }
  return count;
}

/// Black pixels in the rectangle [x0, x1) x [y0, y1).
int blackIn(const Image& image, int x0, int y0, int x1, int y1) {
  int count = 0;
  for (int y = std::max(0, y0); y < std::min(image.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(image.width, x1); ++x) count += black(image.at(x, y));
  return count;
}

/// The checks of a picture of lineDocument() with the panels on (`on`) or off: the inset's outline at its
/// rectangle and nowhere just outside it, the stroke faded under the inset and under the numbers box's
/// margin (left of the text) by the fills' opacities and not beside them, and the numbers' text in the box.
void checkPanels(const Image& image, double s, int strokeRow, bool on, const std::string& what) {
  SCOPED_TRACE(what);
  const Expected e = expected(image.width, image.height, s, 2);
  ASSERT_GT(strokeRow, e.insetY + 20 * s);
  ASSERT_GT(strokeRow, e.boxTop + 2);
  ASSERT_LT(strokeRow, e.boxBottom - 2);
  const double share = outlineShare(image, e);
  const int outside = borderOutside(image, e);
  std::cout << "[panels] " << what << ": inset outline at (" << e.insetX << ", " << e.insetY << ") side " << e.insetSide
            << ": " << share * 100
            << " % of its pixels in the border colour (bound: " << (on ? "at least 90 %" : "at most 1 %") << "), "
            << outside << " just outside (bound 0)\n";
  if (on) {
    EXPECT_GE(share, 0.9);
  } else {
    EXPECT_LE(share, 0.01);
  }
  EXPECT_EQ(outside, 0);

  // The stroke beside the panels (left of the numbers box, left of the inset) and under them.
  const double bare = strokeDarkness(image, 1, strokeRow);
  const double beside = strokeDarkness(image, static_cast<int>(e.insetX) - 6, strokeRow);
  ASSERT_GT(bare, 0.6) << "no stroke at row " << strokeRow;
  EXPECT_NEAR(beside, bare, 0.01);
  const int underBox = static_cast<int>(std::ceil(e.boxLeft + 1)), underInset = static_cast<int>(e.insetX) + 8;
  const double box = strokeDarkness(image, underBox, strokeRow);
  const double inset = strokeDarkness(image, underInset, strokeRow);
  const double boxWanted = on ? (1.0 - 0.85) * bare : bare, insetWanted = on ? (1.0 - 0.92) * bare : bare;
  std::cout << "[panels] " << what << ": stroke darkness " << bare << " bare, " << box << " at column " << underBox
            << " (numbers box; wanted " << boxWanted << "), " << inset << " at column " << underInset
            << " (inset; wanted " << insetWanted << "), bound 0.012 (three levels of 255)\n";
  EXPECT_NEAR(box, boxWanted, 0.012);
  EXPECT_NEAR(inset, insetWanted, 0.012);
  // Just outside the box's left edge the stroke is bare.
  EXPECT_NEAR(strokeDarkness(image, static_cast<int>(std::floor(e.boxLeft)) - 2, strokeRow), bare, 0.01);

  // The numbers: black text in the box's rows, right of its margin; none anywhere in the bottom-left quarter
  // when they are off.
  const int text = blackIn(image, static_cast<int>(e.textLeft), static_cast<int>(e.boxTop), static_cast<int>(e.insetX),
                           static_cast<int>(e.boxBottom));
  const int leftOfText = blackIn(image, 0, 0, static_cast<int>(std::floor(e.textLeft)) - 1, image.height);
  const int aboveBox = blackIn(image, 0, 0, static_cast<int>(e.insetX), static_cast<int>(e.boxTop) - 1);
  std::cout << "[panels] " << what << ": " << text << " black text pixels in the numbers box (bound "
            << (on ? "more than 100" : "0") << "), " << leftOfText << " left of the text and " << aboveBox
            << " above the box (bound 0)\n";
  if (on) {
    EXPECT_GT(text, 100);
  } else {
    EXPECT_EQ(text, 0);
  }
  EXPECT_EQ(leftOfText, 0);
  EXPECT_EQ(aboveBox, 0);
}

// 1000x700 over [-5, 5] x [-3.5, 3.5]: 100 px per unit, world y = -3.1 on the pixel row boundary 660, which
// crosses both panels (inset rows 472 to 692, numbers box 630 to 694 at UI scale 1).
const std::vector<std::string> kLineView{"--editor-style", "--no-grid", "--size",
                                         "1000x700",       "--view",    "-5,-3.5,5,3.5"};

TEST(RenderOverlayPanels, BothPanelsWhereTheEditorDrawsThemAndPlainCanvasWithoutThem) {
  const std::string on = writeOutputFile("panels_on.continuum.json", lineDocument(-3.1, kPanelsOn));
  const std::string off = writeOutputFile("panels_off.continuum.json", lineDocument(-3.1, R"("particle": false)"));
  const RenderRun withPanels = runRender("panels_on", on, kLineView);
  const RenderRun without = runRender("panels_off", off, kLineView);
  ASSERT_TRUE(withPanels.image) << describe(withPanels);
  ASSERT_TRUE(without.image) << describe(without);
  checkPanels(*withPanels.image, 1.0, 660, true, "particle and hodograph on, UI scale 1");
  checkPanels(*without.image, 1.0, 660, false, "overlays off");
}

// The numbers box leaves the figure clear where a corner allows: a curve and its particle in the bottom left
// quarter of the picture send it to the top left, a text line under the top edge (12 px + one 26 px line, as
// the editor leaves room for its caption there). No hodograph: only the box.
TEST(RenderOverlayPanels, TheNumbersBoxMovesOffTheFigure) {
  const std::string doc = writeOutputFile("panels_avoid.continuum.json",
                                          R"({"format": "continuum-document", "version": 1,
      "overlays": {"curve": 1, "t": 0.5, "particle": true, "velocity_scale": 0.001, "acceleration_scale": 0.001},
      "curves": [{"id": 1, "kind": "handles", "knots": [
        {"id": 2, "p": [-4.5, -3], "in": [-4.5, -3], "out": [-3.5, -2.5], "t": 0, "mode": "c0"},
        {"id": 3, "p": [-1.5, -3], "in": [-2.5, -3.2], "out": [-1.5, -3], "t": 1, "mode": "c0"}]}]})");
  const RenderRun run = runRender("panels_avoid", doc, kLineView);
  ASSERT_TRUE(run.image) << describe(run);
  const Image& image = *run.image;
  const int top = 12 + 26, bottom = image.height - 12 - 2 * 26;
  const int atTop = blackIn(image, 12, top, 300, top + 2 * 26),
            atBottom = blackIn(image, 12, bottom, 300, image.height - 12);
  std::cout << "[panels] a figure at the bottom left: " << atTop << " text pixels at the top left, " << atBottom
            << " dark pixels where the box would be at the bottom left (the figure's outlines)\n";
  EXPECT_GT(atTop, 300);
  // What is dark at the bottom left is the figure (knot outlines), not 2 lines of text over it.
  EXPECT_LT(atBottom, atTop / 2);
}

TEST(RenderOverlayPanels, TheUiScaleSizesBothPanels) {
  // 1000x900 over [-5, 5] x [-4.5, 4.5] at UI scale 1.5: the inset 330 px (not the 0.4 × 900 = 360 cap), 12 px
  // from the edges; world y = -4 on row 850, inside the numbers box's rows 795 to 891.
  const std::string on = writeOutputFile("panels_scaled.continuum.json", lineDocument(-4.0, kPanelsOn));
  const RenderRun run =
      runRender("panels_scaled", on,
                {"--editor-style", "--no-grid", "--size", "1000x900", "--view", "-5,-4.5,5,4.5", "--ui-scale", "1.5"});
  ASSERT_TRUE(run.image) << describe(run);
  checkPanels(*run.image, 1.5, 850, true, "particle and hodograph on, UI scale 1.5");
}

// At UI scale 2.5 on 1000x700 the two-line box (about 800 px wide) at the bottom left would run into the inset
// (280 px, the 0.4 × 700 cap, from x = 700): it goes to the top left instead, and both are drawn whole.
TEST(RenderOverlayPanels, TheNumbersBoxNeverCoversTheInset) {
  const std::string on = writeOutputFile("panels_wide.continuum.json", lineDocument(-3.1, kPanelsOn));
  std::vector<std::string> options = kLineView;
  options.insert(options.end(), {"--ui-scale", "2.5"});
  const RenderRun run = runRender("panels_wide", on, options);
  ASSERT_TRUE(run.image) << describe(run);
  const Image& image = *run.image;
  const Expected e = expected(image.width, image.height, 2.5, 2);
  const double lineHeight = 20.0 * 2.5 + 4.0 * 1.5 * 2.5;
  const int top = static_cast<int>(2 * 6.0 * 2.5 + lineHeight);
  const int atTop = blackIn(image, 30, top, 690, top + static_cast<int>(2 * lineHeight));
  // Left of the particle (at x = 500, its outline dark too).
  const int atBottom = blackIn(image, 30, static_cast<int>(e.boxTop), 450, image.height);
  std::cout << "[panels] UI scale 2.5: inset outline " << outlineShare(image, e) << ", text pixels " << atTop
            << " at the top left and " << atBottom << " at the bottom left\n";
  EXPECT_GT(outlineShare(image, e), 0.9);
  EXPECT_GT(atTop, 500);
  EXPECT_EQ(atBottom, 0);
}

// A segment whose control points all coincide has x′ = 0: the inset says so (its title and "x′ = 0" in it),
// rather than an empty frame.
TEST(RenderOverlayPanels, TheInsetOfASegmentThatDoesNotMoveSaysXPrimeIsZero) {
  const std::string doc = writeOutputFile("panels_still.continuum.json", R"({"format": "continuum-document",
      "version": 1, "overlays": {"curve": 1, "t": 0.5, "hodograph": true}, "curves": [{"id": 1, "kind": "handles",
      "knots": [{"id": 2, "p": [0, 0], "in": [0, 0], "out": [0, 0], "t": 0, "mode": "c0"},
                {"id": 3, "p": [0, 0], "in": [0, 0], "out": [0, 0], "t": 1, "mode": "c0"}]}]})");
  const RenderRun run = runRender("panels_still", doc, kLineView);
  ASSERT_TRUE(run.image) << describe(run);
  const Expected e = expected(run.image->width, run.image->height, 1.0, 0);
  const int x0 = static_cast<int>(e.insetX), y0 = static_cast<int>(e.insetY), side = static_cast<int>(e.insetSide);
  const int title = blackIn(*run.image, x0 + 2, y0 + 2, x0 + side - 2, y0 + 30);
  const int below = blackIn(*run.image, x0 + 2, y0 + side / 2 + 4, x0 + side - 2, y0 + side - 2);
  std::cout << "[panels] a still segment: " << title << " text pixels in the inset's title, " << below
            << " under its origin\n";
  EXPECT_GT(outlineShare(*run.image, e), 0.9);
  EXPECT_GT(title, 100);
  EXPECT_GT(below, 30);
}

// The particle's numbers and the construction's are two boxes where the canvas has room for both apart: with
// a figure in the middle of 1000x700, the particle's five lines at the bottom left and the construction's three
// at the top left (one box of eight lines would have left the top empty).
TEST(RenderOverlayPanels, TheParticlesAndTheConstructionsNumbersAreTwoBoxes) {
  const std::string doc = writeOutputFile("panels_two.continuum.json", R"({"format": "continuum-document",
      "version": 1, "overlays": {"curve": 1, "t": 1, "particle": true, "construction": 3,
        "velocity_scale": 0.001, "acceleration_scale": 0.001},
      "curves": [{"id": 1, "kind": "handles", "knots": [
        {"id": 2, "p": [-2, 0], "in": [-2, 0], "out": [-1.5, 0.5], "t": 0, "mode": "c0"},
        {"id": 3, "p": [0, 0.5], "in": [-0.5, 0.5], "out": [0.5, 0.5], "t": 1, "mode": "c1"},
        {"id": 4, "p": [2, 0], "in": [1.5, 0.5], "out": [2, 0], "t": 2, "mode": "c0"}]}]})");
  const RenderRun run = runRender("panels_two", doc, kLineView);
  ASSERT_TRUE(run.image) << describe(run);
  const Image& image = *run.image;
  const int lineHeight = 26, top = 12 + lineHeight;  // UI scale 1: 20 px text and 6 px spacing.
  const int atTop = blackIn(image, 12, top, 400, top + 3 * lineHeight);
  const int atBottom = blackIn(image, 12, image.height - 12 - 5 * lineHeight, 400, image.height - 12);
  std::cout << "[panels] particle and construction: " << atTop << " text pixels at the top left, " << atBottom
            << " at the bottom left\n";
  EXPECT_GT(atTop, 500);
  EXPECT_GT(atBottom, 500);
}

TEST(RenderOverlayPanels, TheInsetArrowPointsAlongTheVelocity) {
  // y = x² as one cubic over t in [-1, 1] (control points (-1, 1), (-1/3, -1/3), (1/3, -1/3), (1, 1)):
  // x′(t) = (1, 2t), and the derivative's control points 3 (b_{i+1} - b_i) / 2 are (1, -2), (1, 0), (1, 2).
  // The inset (600x600 at UI scale 1: 220 px at (372, 372)) has its origin at its centre (482, 482) and draws
  // x′ at 94 px (110 - 16) per 2 (the largest coordinate), y up: the arrow's tip at 47 (1, -2t) px from it.
  for (const double t : {0.37, -0.6}) {
    const std::string name = t > 0 ? "panels_arrow_a" : "panels_arrow_b";
    std::string overlays = R"({"curve": 1, "t": )" + std::to_string(t) + R"(, "hodograph": true})";
    const std::string doc = writeOutputFile(
        name + ".continuum.json", R"({"format": "continuum-document", "version": 1, "overlays": )" + overlays +
                                      R"(, "curves": [{"id": 1, "kind": "handles", "knots": [
  {"id": 2, "p": [-1, 1], "in": [-1, 1], "out": [-0.3333333333333333, -0.3333333333333333], "t": -1, "mode": "c0"},
  {"id": 3, "p": [1, 1], "in": [0.3333333333333333, -0.3333333333333333], "out": [1, 1], "t": 1, "mode": "c0"}]}]})");
    const RenderRun run =
        runRender(name, doc, {"--editor-style", "--no-grid", "--size", "600x600", "--view", "-1.25,-0.75,1.25,1.75"});
    ASSERT_TRUE(run.image) << describe(run);
    const Image& image = *run.image;
    const Vec2 origin(482.0, 482.0), tip = origin + 47.0 * Vec2(1.0, -2.0 * t);
    Vec2 sum(0.0), farthest = origin;
    int count = 0;
    for (int y = 372; y < 592; ++y)
      for (int x = 372; x < 592; ++x) {
        if (!near(image.at(x, y), kArrow, 40)) continue;
        const Vec2 p(x + 0.5, y + 0.5);
        sum += p;
        ++count;
        if (std::hypot(p.x - origin.x, p.y - origin.y) > std::hypot(farthest.x - origin.x, farthest.y - origin.y))
          farthest = p;
      }
    ASSERT_GT(count, 50) << "no arrow in the inset; " << describe(run);
    auto angle = [&](Vec2 p) { return std::atan2(-(p.y - origin.y), p.x - origin.x) * 180.0 / std::numbers::pi; };
    const double wanted = std::atan2(2.0 * t, 1.0) * 180.0 / std::numbers::pi;
    const Vec2 centroid = sum / static_cast<double>(count);
    const double reach = std::hypot(farthest.x - origin.x, farthest.y - origin.y);
    const double tipReach = std::hypot(tip.x - origin.x, tip.y - origin.y) + 3.5;  // The tip's disc, 3.5 px.
    std::cout << "[panels] inset arrow at t = " << t << ": " << count << " arrow pixels, centroid at "
              << angle(centroid) << " deg, farthest at " << angle(farthest) << " deg and " << reach << " px; x'(t) at "
              << wanted << " deg, tip disc reaching " << tipReach << " px (bounds 2 deg, 1.5 px)\n";
    EXPECT_NEAR(angle(centroid), wanted, 2.0);
    EXPECT_NEAR(angle(farthest), wanted, 2.0);
    EXPECT_NEAR(reach, tipReach, 1.5);
  }
}

TEST(RenderOverlayPanels, EveryPictureOfOneProcessHasThem) {
  // Two inputs on one command line, then a job list whose middle job is at another UI scale (the font is
  // rasterized again for it and for the job after it).
  const std::string on = writeOutputFile("panels_many.continuum.json", lineDocument(-3.1, kPanelsOn));
  const std::string first = outputDir() + "/panels_many_1.png", second = outputDir() + "/panels_many_2.png";
  std::vector<std::string> args{"render", on, "-o", first, on, "-o", second};
  args.insert(args.end(), kLineView.begin(), kLineView.end());
  std::filesystem::remove(first);
  std::filesystem::remove(second);
  const test::ProcessResult r = test::runProcess(exePath(), args);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const std::string& path : {first, second}) {
    auto image = render::readPng(path);
    ASSERT_TRUE(image.ok()) << path;
    checkPanels(*image, 1.0, 660, true, "one process, " + path.substr(path.rfind('/') + 1));
  }

  const std::string scaled = writeOutputFile("panels_many_scaled.continuum.json", lineDocument(-4.0, kPanelsOn));
  std::string list;
  for (int k = 1; k <= 3; ++k) {
    const std::string png = outputDir() + "/panels_jobs_" + std::to_string(k) + ".png";
    std::filesystem::remove(png);
    list += (k == 2 ? scaled : on) + "\t" + png;
    list += k == 2 ? "\t--size 1000x900 --view -5,-4.5,5,4.5 --ui-scale 1.5\n" : "\n";
  }
  const std::string jobs = writeOutputFile("panels_jobs.txt", list);
  const test::ProcessResult j = test::runProcess(exePath(), {"render", "--jobs", jobs, "--editor-style", "--no-grid",
                                                             "--size", "1000x700", "--view", "-5,-3.5,5,3.5"});
  ASSERT_EQ(j.exitCode, 0) << j.err;
  for (int k = 1; k <= 3; ++k) {
    const std::string png = outputDir() + "/panels_jobs_" + std::to_string(k) + ".png";
    auto image = render::readPng(png);
    ASSERT_TRUE(image.ok()) << png;
    checkPanels(*image, k == 2 ? 1.5 : 1.0, k == 2 ? 850 : 660, true, "--jobs, job " + std::to_string(k));
  }
}

TEST(RenderOverlayPanels, TheEditorsExportEqualsItsCanvasWithBothPanels) {
  // The editor (replay, presentation: the canvas is the whole 800x600 window) with the particle, the hodograph
  // and a joint construction on; Ctrl+Shift+E runs `render --editor-style` on the document at the canvas's size
  // and view. Same scene, same renderer, same panel code and font: the pictures differ only where a vertex
  // rounds differently, a few levels on a small fraction of the pixels (as the plain export test allows).
  const std::string dir = outputDir() + "/panels_export";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string doc = dir + "/doc.continuum.json", events = dir + "/events.json", png = dir + "/export.png";
  std::ofstream(doc) << R"({"format": "continuum-document", "version": 1,
 "view": {"x0": -4, "y0": -3, "x1": 4, "y1": 3},
 "overlays": {"curve": 1, "t": 0.6, "particle": true, "hodograph": true, "construction": 11},
 "curves": [{"id": 1, "closed": false, "kind": "handles", "knots": [
    {"id": 10, "p": [-3, 1], "in": [-3.3, 1], "out": [-2, 2], "t": 0, "mode": "c0"},
    {"id": 11, "p": [0, 1.5], "in": [-1, 1.5], "out": [1, 1.5], "t": 1, "mode": "c1"},
    {"id": 12, "p": [3, 0], "in": [2, -1], "out": [3.3, 0], "t": 2, "mode": "c0"}]}]})";
  std::ofstream(events) << R"({"format": "continuum-events", "version": 1, "size": [800, 600], "view": [-4, -3, 4, 3],
 "presentation": true, "events": [{"shot": "canvas.png"}, {"key": "Ctrl+Shift+E"}, {"wait": 0.1}, {"text": ")" +
                               png + R"("}, {"key": "Enter"}]})";
  const test::ProcessResult r = test::runProcess(
      exePath(), {"replay", doc, events, "-o", dir + "/out.continuum.json", "--shots", dir + "/shots"}, "", "", 60.0);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto exported = render::readPng(png);
  auto canvas = render::readPng(dir + "/shots/canvas.png");
  ASSERT_TRUE(exported.ok() && canvas.ok()) << r.err;
  ASSERT_EQ(exported->width, 800);
  ASSERT_EQ(exported->height, 600);
  ASSERT_EQ(canvas->width, 800);
  ASSERT_EQ(canvas->height, 600);

  // Both panels are on both pictures: the inset's outline (220 px at (572, 372)), and the numbers' text (the
  // particle's two lines and the construction's three) at the bottom left.
  const Expected e = expected(800, 600, 1.0, 5);
  for (const Image* image : {&*canvas, &*exported}) {
    const char* which = image == &*canvas ? "canvas" : "export";
    const double share = outlineShare(*image, e);
    const int text = blackIn(*image, static_cast<int>(e.textLeft), static_cast<int>(e.boxTop),
                             static_cast<int>(e.insetX), static_cast<int>(e.boxBottom));
    std::cout << "[panels] " << which << ": inset outline " << share * 100 << " % (bound 90 %), " << text
              << " black text pixels in the numbers box (bound more than 300)\n";
    EXPECT_GE(share, 0.9) << which;
    EXPECT_GT(text, 300) << which;
  }
  long total = 0;
  int worst = 0, differing = 0;
  for (int y = 0; y < 600; ++y)
    for (int x = 0; x < 800; ++x) {
      int pixel = 0;
      for (int ch = 0; ch < 3; ++ch) {
        const int d = std::abs(exported->at(x, y)[ch] - canvas->at(x, y)[ch]);
        pixel = std::max(pixel, d);
        total += d;
      }
      worst = std::max(worst, pixel);
      differing += pixel > 0;
    }
  const double mean = static_cast<double>(total) / (800.0 * 600 * 3);
  std::cout << "[panels] export vs canvas with both panels: worst " << worst << " levels (bound 4), mean " << mean
            << " (bound 0.05), " << differing << " pixels differ\n";
  EXPECT_LE(worst, 4);
  EXPECT_LT(mean, 0.05);
}

}  // namespace
}  // namespace continuum::imagetest
