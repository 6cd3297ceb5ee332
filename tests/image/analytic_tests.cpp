// `continuum render` checked against closed forms, independently of the renderer's internals: the truth is
// the exact curve (a segment, a circle, the parabola y = x^2) and FORMAT.md's pixel mapping, written out in
// image_support.hpp. What FORMAT.md promises and these tests hold it to:
//  - every inked pixel (any channel < 250) of a stroke of width w lies within w/2 + 1 px of the true curve;
//  - no gaps: every pixel centre within max(w/2 - 1, 0.3) px of the curve, at least w px from an end, is inked;
//  - --view edges are exact to the pixel, and a view of another aspect ratio is enlarged about its centre;
//  - comb teeth run from x to x - s kappa n (MATH.md §7), of length s |kappa|;
//  - the defaults (view = bounds + 5 % margin, centred; 1200x800; stroke 2 px; 8-bit RGB, opaque white);
//  - usage and input errors exit 2 with one "render:" line on stderr, environment errors exit 1.
// Every check prints the bound it used and what it measured.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <stb_image.h>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "image_support.hpp"

namespace continuum::imagetest {
namespace {

using nlohmann::json;

// ---------------------------------------------------------------------------------------------------------
// Exact distances (world units) from a point to the true curves.

double distanceToSegment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double t = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
  return glm::length(p - (a + t * ab));
}

// y = x^2 on [-1, 1]. The nearest point is an end or a root of d/dx |(x, x^2) - p|^2 / 2 =
// 2x^3 + (1 - 2 py) x - px; that cubic is monotone between the roots of its derivative 6x^2 + 1 - 2 py, so
// bisection on each monotone piece finds every root to full precision.
double distanceToParabola(Vec2 p) {
  auto f = [&](double x) { return 2.0 * x * x * x + (1.0 - 2.0 * p.y) * x - p.x; };
  auto dist = [&](double x) { return glm::length(Vec2(x, x * x) - p); };
  std::vector<double> cuts{-1.0};
  if (2.0 * p.y > 1.0) {
    const double c = std::sqrt((2.0 * p.y - 1.0) / 6.0);
    if (c < 1.0) {
      cuts.push_back(-c);
      cuts.push_back(c);
    }
  }
  cuts.push_back(1.0);
  double best = std::min(dist(-1.0), dist(1.0));
  for (size_t i = 0; i + 1 < cuts.size(); ++i) {
    double lo = cuts[i], hi = cuts[i + 1];
    if ((f(lo) > 0.0) == (f(hi) > 0.0)) continue;
    const bool rising = f(hi) > f(lo);
    for (int k = 0; k < 200 && hi - lo > 1e-17; ++k) {
      const double mid = 0.5 * (lo + hi);
      ((f(mid) > 0.0) == rising ? hi : lo) = mid;
    }
    best = std::min(best, dist(0.5 * (lo + hi)));
  }
  return best;
}

// A cubic Bezier point by de Casteljau (the test's own evaluator, not core's).
Vec2 deCasteljau(std::array<Vec2, 4> b, double u) {
  for (int level = 3; level > 0; --level)
    for (int i = 0; i < level; ++i) b[i] = (1.0 - u) * b[i] + u * b[i + 1];
  return b[0];
}

// ---------------------------------------------------------------------------------------------------------
// The stroke contract.

struct TrueCurve {
  std::string name;
  std::function<double(Vec2)> distance;  ///< World units from the exact curve.
  std::vector<Vec2> ends;                ///< Ends of an open curve, world units (none when closed).
  /// Pixels the drawn input may lie from the exact curve (a fitted circle's radial error); added to the
  /// outer bound and taken off the no-gap radius.
  double inputErrorPx = 0.0;
};

// Within w/2 + 1 px (FORMAT.md `render`).
double outerBoundPx(double w) {
  return 0.5 * w + 1.0;
}
// Pixel centres this close are inked: the task's max(w/2 - 1, 0.3).
double coreRadiusPx(double w) {
  return std::max(0.5 * w - 1.0, 0.3);
}

void expectStroke(const RenderRun& run, const PixelMapping& m, const TrueCurve& curve, double w) {
  ASSERT_TRUE(run.image) << describe(run);
  const Image& image = *run.image;
  const double scale = m.pixelsPerUnit();
  const double outer = outerBoundPx(w) + curve.inputErrorPx, core = coreRadiusPx(w) - curve.inputErrorPx;
  int inkedCount = 0, outside = 0, coreCount = 0, gaps = 0;
  double worstInk = 0.0;
  std::ostringstream examples;
  int shown = 0;
  for (int r = 0; r < image.height; ++r) {
    for (int c = 0; c < image.width; ++c) {
      const Vec2 p = m.pixelCentre(c, r);
      const double d = curve.distance(p) * scale;
      const Rgb px = image.at(c, r);
      if (inked(px)) {
        ++inkedCount;
        worstInk = std::max(worstInk, d);
        if (d > outer) {
          ++outside;
          if (shown++ < 5) examples << " ink at (" << c << ", " << r << ") " << d << " px from the curve;";
        }
      }
      if (d <= core) {
        bool nearEnd = false;
        for (Vec2 e : curve.ends) nearEnd = nearEnd || glm::length(p - e) * scale < w;
        if (nearEnd) continue;
        ++coreCount;
        if (!inked(px)) {
          ++gaps;
          if (shown++ < 10)
            examples << " no ink at (" << c << ", " << r << ") " << d << " px from the curve, rgb(" << int(px[0])
                     << ", " << int(px[1]) << ", " << int(px[2]) << ");";
        }
      }
    }
  }
  std::cout << "[stroke] " << curve.name << " w=" << w << ": " << inkedCount << " inked px, farthest " << worstInk
            << " px from the curve (bound w/2 + 1 = " << outer << "); " << coreCount << " px centres within " << core
            << " px, " << gaps << " not inked\n";
  EXPECT_EQ(outside, 0) << curve.name << " w=" << w << ": " << outside << " inked pixels beyond " << outer << " px;"
                        << examples.str() << " " << describe(run);
  EXPECT_EQ(gaps, 0) << curve.name << " w=" << w << ": " << gaps << " gaps;" << examples.str() << " " << describe(run);
  EXPECT_GT(coreCount, 100) << "the no-gap check looked at almost nothing";
}

std::vector<std::string> withWidth(std::vector<std::string> options, double w) {
  std::ostringstream s;
  s << w;
  options.push_back("--stroke-width");
  options.push_back(s.str());
  return options;
}

std::string widthTag(double w) {
  return std::to_string(static_cast<int>(w));
}

// ---------------------------------------------------------------------------------------------------------
// Strokes of exact curves.

constexpr double kWidths[] = {1.0, 2.0, 6.0};

TEST(RenderStroke, StraightSegmentDegreeOneAndCollinearCubic) {
  const PixelMapping m(0, 0, 4, 4, 400, 400);
  const Vec2 a(0.5, 0.7), b(3.3, 3.1);
  for (const char* file : {"segment_linear", "segment_cubic"}) {
    const TrueCurve curve{file, [&](Vec2 p) { return distanceToSegment(p, a, b); }, {a, b}};
    for (double w : kWidths) {
      const RenderRun run = runRender(std::string(file) + "_w" + widthTag(w), dataDir() + "/" + file + ".json",
                                      withWidth({"--view", "0,0,4,4", "--size", "400x400"}, w));
      expectStroke(run, m, curve, w);
    }
  }
}

// Parabola y = x^2 on [-1, 1]: the quadratic Bezier (-1, 1), (0, -1), (1, 1) is exactly x(u) = 2u - 1,
// y(u) = (2u - 1)^2.
TEST(RenderStroke, ParabolaAsExactQuadratic) {
  const PixelMapping m(-1.25, -0.75, 1.25, 1.75, 400, 400);
  const TrueCurve curve{"parabola", distanceToParabola, {Vec2(-1, 1), Vec2(1, 1)}};
  for (double w : kWidths) {
    const RenderRun run = runRender("parabola_w" + widthTag(w), dataDir() + "/parabola.json",
                                    withWidth({"--view", "-1.25,-0.75,1.25,1.75", "--size", "400x400"}, w));
    expectStroke(run, m, curve, w);
  }
}

// The circle of radius 1.5 about (2, 2) through 24 equally spaced points, fitted by `continuum fit --closed`
// (a periodic C^2 cubic through points on a circle is not the circle: its radial error is O(h^4)).
const Vec2 kCircleCentre(2.0, 2.0);
constexpr double kCircleRadius = 1.5;
// Bound on the fitted spline's radial error, world units: the periodic spline's error is O(h^4) in the
// spacing h = 2 pi / 24; measured 1.87e-5 (1.2e-5 of the radius). 3e-5 is 0.003 px at 100 px per unit,
// invisible in the stroke checks, which add the measured error to their bounds anyway.
constexpr double kFitRadialBound = 3e-5;

struct FittedCircle {
  std::string path;         ///< The spline JSON `fit` wrote, saved under the output dir.
  double radialError = -1;  ///< Max | |x - c| - r | over 256 samples per segment, world units.
  std::string failure;
};

const FittedCircle& fittedCircle() {
  static const FittedCircle fitted = [] {
    FittedCircle f;
    json points = json::array();
    for (int k = 0; k < 24; ++k) {
      const double a = 2.0 * std::numbers::pi * k / 24.0;
      points.push_back({kCircleCentre.x + kCircleRadius * std::cos(a), kCircleCentre.y + kCircleRadius * std::sin(a)});
    }
    const std::string input = json{{"points", points}}.dump();
    writeOutputFile("circle_points.json", input);
    const test::ProcessResult fit = test::runProcess(exePath(), {"fit", "-", "--closed"}, input);
    if (fit.exitCode != 0) {
      f.failure = "continuum fit - --closed: exit " + std::to_string(fit.exitCode) + ", " + fit.err;
      return f;
    }
    f.path = writeOutputFile("circle_spline.json", fit.out);
    const json spline = json::parse(fit.out);
    std::vector<Vec2> b;
    for (const auto& p : spline.at("control_points")) b.emplace_back(p.at(0).get<double>(), p.at(1).get<double>());
    if (spline.at("degree") != 3 || b.size() != 73 || b.front() != b.back()) {
      f.failure = "fit output is not 24 closed cubic segments: " + fit.out.substr(0, 200);
      return f;
    }
    f.radialError = 0.0;
    for (size_t i = 0; i + 3 < b.size(); i += 3)
      for (int k = 0; k <= 256; ++k) {
        const Vec2 x = deCasteljau({b[i], b[i + 1], b[i + 2], b[i + 3]}, k / 256.0);
        f.radialError = std::max(f.radialError, std::abs(glm::length(x - kCircleCentre) - kCircleRadius));
      }
    return f;
  }();
  return fitted;
}

TEST(RenderStroke, FittedCircle) {
  const FittedCircle& fitted = fittedCircle();
  ASSERT_TRUE(fitted.failure.empty()) << fitted.failure;
  std::cout << "[fit] circle r=1.5 through 24 points: max radial error " << fitted.radialError << " world units (bound "
            << kFitRadialBound << ")\n";
  ASSERT_LE(fitted.radialError, kFitRadialBound);
  const PixelMapping m(0, 0, 4, 4, 400, 400);
  TrueCurve curve{"circle", [](Vec2 p) { return std::abs(glm::length(p - kCircleCentre) - kCircleRadius); }, {}};
  curve.inputErrorPx = fitted.radialError * m.pixelsPerUnit();
  for (double w : kWidths) {
    const std::string spline = readBytes(fitted.path);
    // Through stdin ('-'), which FORMAT.md allows for every verb.
    const RenderRun run =
        runRender("circle_w" + widthTag(w), "-", withWidth({"--view", "0,0,4,4", "--size", "400x400"}, w), spline);
    expectStroke(run, m, curve, w);
  }
}

// ---------------------------------------------------------------------------------------------------------
// View edges and aspect: lines placed exactly on pixel boundaries.

// A vertical line on the boundary between columns k - 1 and k, or a horizontal one between rows k - 1 and k,
// spanning pixels [from, to] along its length.
struct BoundaryLine {
  bool vertical;
  int k;
  int from, to;
};

// The lines as a `segments` spline of degree-1 pieces that do not meet (so each is its own curve), their
// ends put on the boundaries with FORMAT.md's mapping.
std::string boundaryLinesInput(const PixelMapping& m, const std::vector<BoundaryLine>& lines) {
  const double px = 1.0 / m.pixelsPerUnit();
  json segments = json::array(), knots = json::array({0});
  for (const BoundaryLine& l : lines) {
    json a, b;
    if (l.vertical) {
      const double x = m.x0() + l.k * px;
      a = {x, m.y1() - l.from * px};
      b = {x, m.y1() - l.to * px};
    } else {
      const double y = m.y1() - l.k * px;
      a = {m.x0() + l.from * px, y};
      b = {m.x0() + l.to * px, y};
    }
    segments.push_back({a, b});
    knots.push_back(knots.size());
  }
  return json{{"knots", knots}, {"segments", segments}, {"closed", false}}.dump();
}

// Across each line, away from its ends and from crossing lines: all ink lies within w/2 + 1 px of the
// boundary, the ink-weighted centre of the profile is on the boundary within 0.1 px (a half-pixel error in
// the mapping moves it by 0.5), and the profile holds w px of stroke colour within 0.25 px.
void expectBoundaryLines(const RenderRun& run, const std::vector<BoundaryLine>& lines, double w) {
  ASSERT_TRUE(run.image) << describe(run);
  const Image& image = *run.image;
  constexpr double kCentreTolerancePx = 0.1;
  constexpr double kWidthTolerancePx = 0.25;
  constexpr double kStrokeDarkness = (255.0 - 26.0) / 255.0;  // The default stroke rgb(26, 26, 26), fully covered.
  for (const BoundaryLine& l : lines) {
    double worstCentre = 0.0, worstWidth = 0.0;
    int profiles = 0, stray = 0;
    for (int along = l.from + 8; along <= l.to - 8; ++along) {
      bool crossing = false;
      for (const BoundaryLine& o : lines)
        if (o.vertical != l.vertical && std::abs(along + 0.5 - o.k) < 8 && l.k > o.from && l.k < o.to) crossing = true;
      if (crossing) continue;
      double sum = 0.0, moment = 0.0;
      for (int across = l.k - 5; across < l.k + 5; ++across) {
        const int c = l.vertical ? across : along, r = l.vertical ? along : across;
        if (c < 0 || r < 0 || c >= image.width || r >= image.height) continue;
        const Rgb p = image.at(c, r);
        if (inked(p) && std::abs(across + 0.5 - l.k) > outerBoundPx(w)) ++stray;
        sum += darkness(p);
        moment += darkness(p) * (across + 0.5);
      }
      ++profiles;
      const double centre = sum > 0.0 ? moment / sum : 1e9;
      worstCentre = std::max(worstCentre, std::abs(centre - l.k));
      worstWidth = std::max(worstWidth, std::abs(sum / kStrokeDarkness - w));
    }
    std::cout << "[edges] " << (l.vertical ? "column" : "row") << " boundary " << l.k << " w=" << w << ": " << profiles
              << " profiles, ink centre off by <= " << worstCentre << " px (bound " << kCentreTolerancePx
              << "), width off by <= " << worstWidth << " px (bound " << kWidthTolerancePx << ")\n";
    EXPECT_GT(profiles, 20);
    EXPECT_LE(worstCentre, kCentreTolerancePx)
        << (l.vertical ? "column" : "row") << " boundary " << l.k << ", " << describe(run);
    EXPECT_LE(worstWidth, kWidthTolerancePx) << (l.vertical ? "column" : "row") << " boundary " << l.k;
    EXPECT_EQ(stray, 0) << "ink farther than w/2 + 1 px from " << (l.vertical ? "column" : "row") << " boundary "
                        << l.k;
  }
}

TEST(RenderView, EdgesExactToThePixel) {
  // 64 px per world unit: every boundary x = k / 64 is exact in binary.
  const PixelMapping m(0, 0, 8, 8, 512, 512);
  const std::vector<BoundaryLine> lines{{true, 8, 16, 496},  {true, 200, 16, 496},  {true, 504, 16, 496},
                                        {false, 8, 16, 496}, {false, 312, 16, 496}, {false, 504, 16, 496}};
  const std::string input = writeOutputFile("edges.json", boundaryLinesInput(m, lines));
  for (double w : {1.0, 2.0}) {
    const RenderRun run =
        runRender("edges_w" + widthTag(w), input, withWidth({"--view", "0,0,8,8", "--size", "512x512"}, w));
    expectBoundaryLines(run, lines, w);
  }
}

TEST(RenderView, OtherAspectRatioIsEnlargedAboutItsCentre) {
  {
    // 2 x 1 on 200 x 200: y grows about its centre 0.5 to [-0.5, 1.5]; 100 px per unit. Lines at y = 1.25
    // and y = -0.25 lie outside the requested rectangle and inside the shown one.
    const PixelMapping m(-1, 0, 1, 1, 200, 200);
    EXPECT_DOUBLE_EQ(m.y0(), -0.5);
    EXPECT_DOUBLE_EQ(m.y1(), 1.5);
    const std::vector<BoundaryLine> lines{
        {false, 25, 20, 180}, {false, 175, 20, 180}, {true, 50, 10, 190}, {true, 175, 10, 190}};
    const std::string input = writeOutputFile("aspect_wide.json", boundaryLinesInput(m, lines));
    // A value beginning with '-' is a value (FORMAT.md "One executable").
    const RenderRun run = runRender("aspect_wide", input, {"--view", "-1,0,1,1", "--size", "200x200"});
    expectBoundaryLines(run, lines, 2.0);
    // The known point (0, 1.25) is at column boundary 100, row boundary 25.
    const Vec2 p = m.toPixel(Vec2(0.0, 1.25));
    EXPECT_DOUBLE_EQ(p.x, 100.0);
    EXPECT_DOUBLE_EQ(p.y, 25.0);
  }
  {
    // 1 x 1 on 400 x 200: x grows about 0.5 to [-0.5, 1.5]; 200 px per unit. --view=... form.
    const PixelMapping m(0, 0, 1, 1, 400, 200);
    EXPECT_DOUBLE_EQ(m.x0(), -0.5);
    EXPECT_DOUBLE_EQ(m.x1(), 1.5);
    const std::vector<BoundaryLine> lines{
        {true, 50, 10, 190}, {true, 350, 10, 190}, {false, 50, 20, 380}, {false, 175, 20, 380}};
    const std::string input = writeOutputFile("aspect_tall.json", boundaryLinesInput(m, lines));
    const RenderRun run = runRender("aspect_tall", input, {"--view=0,0,1,1", "--size=400x200"});
    expectBoundaryLines(run, lines, 2.0);
  }
}

// ---------------------------------------------------------------------------------------------------------
// Comb teeth (MATH.md §7): the tooth at x runs to x - s kappa n, n the left normal. On y = x^2 traced left to
// right, at the vertex T = (1, 0), n = (0, 1), kappa = 2: the tooth runs from (0, 0) down to (0, -2 s); the
// centre of curvature (0, 1/2) is above. The parabola is split at its vertex into two quadratic halves so
// that a tooth stands exactly there whatever the comb density.
TEST(RenderComb, ToothAtTheParabolasVertex) {
  const PixelMapping m(-2, -2, 2, 2, 400, 400);  // 100 px per unit; x = 0 is column boundary 200.
  for (double s : {0.5, 0.25}) {
    std::ostringstream scale;
    scale << s;
    const RenderRun run =
        runRender("comb_vertex_s" + scale.str(), dataDir() + "/parabola_split.json",
                  {"--comb", "--comb-scale", scale.str(), "--view", "-2,-2,2,2", "--size", "400x400"});
    ASSERT_TRUE(run.image) << describe(run);
    const Image& image = *run.image;
    const int vertexRow = 200;                                                       // y = 0
    const int tipRow = static_cast<int>(std::lround(m.toPixel(Vec2(0, -2 * s)).y));  // y = -2 s
    const double toothPx = 2 * s * m.pixelsPerUnit();
    // The curve itself is drawn (curves always are): dark at the vertex.
    EXPECT_GT(std::max(darkness(image.at(199, vertexRow)), darkness(image.at(199, vertexRow - 1))), 0.5);
    // Ink all along the tooth, centred on x = 0 (the neighbouring teeth stand >= 6 px away at this scale).
    double worstCentre = 0.0;
    int bare = 0;
    for (int r = vertexRow + 5; r <= tipRow - 5; ++r) {
      double sum = 0.0, moment = 0.0;
      for (int c = 197; c < 203; ++c) {
        sum += darkness(image.at(c, r));
        moment += darkness(image.at(c, r)) * (c + 0.5);
      }
      if (!inked(image.at(199, r)) && !inked(image.at(200, r))) ++bare;
      if (sum > 0) worstCentre = std::max(worstCentre, std::abs(moment / sum - 200.0));
    }
    // Where the tooth ends: the last inked row in the tooth's two columns below the curve.
    int lastInked = -1;
    for (int r = vertexRow + 5; r < image.height; ++r)
      if (inked(image.at(199, r)) || inked(image.at(200, r))) lastInked = r;
    // Nothing above the curve on the tooth line beyond the stroke (w/2 + 1 = 2 px above row 200's top).
    int above = 0;
    for (int r = 0; r < vertexRow - 3; ++r)
      for (int c = 196; c < 204; ++c) above += inked(image.at(c, r)) ? 1 : 0;
    std::cout << "[comb] s=" << s << ": tooth expected from row " << vertexRow << " to row " << tipRow << " ("
              << toothPx << " px); last inked row " << lastInked << ", rows without ink " << bare
              << ", centre off by <= " << worstCentre << " px, inked px above the curve " << above << "\n";
    EXPECT_EQ(bare, 0) << "gaps along the tooth; " << describe(run);
    EXPECT_LE(worstCentre, 0.25) << "the tooth is not on x = 0";
    // The tip lies on row tipRow; the envelope (1.5 px) and a joint tick at the tip reach w/2 + 1 px further.
    EXPECT_NEAR(lastInked, tipRow, 2.5) << "tooth length should be s |kappa| = " << 2 * s << " world units";
    EXPECT_EQ(above, 0) << "ink above the curve at the vertex: the tooth points towards the centre of curvature?";
  }
}

// ---------------------------------------------------------------------------------------------------------
// Defaults.

struct PngHeader {
  bool valid = false;
  int bitDepth = 0, colourType = -1;
};

PngHeader pngHeader(const std::string& bytes) {
  PngHeader h;
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() < 33 || bytes.compare(0, 8, reinterpret_cast<const char*>(kSignature), 8) != 0 ||
      bytes.compare(12, 4, "IHDR") != 0)
    return h;
  h.valid = true;
  h.bitDepth = static_cast<unsigned char>(bytes[24]);
  h.colourType = static_cast<unsigned char>(bytes[25]);
  return h;
}

TEST(RenderDefaults, ViewSizeWidthFormatBackground) {
  const FittedCircle& fitted = fittedCircle();
  ASSERT_TRUE(fitted.failure.empty()) << fitted.failure;
  const RenderRun run = runRender("defaults_circle", fitted.path, {});
  ASSERT_TRUE(run.image) << describe(run);
  const Image& image = *run.image;
  EXPECT_EQ(image.width, 1200);
  EXPECT_EQ(image.height, 800);

  // 8-bit RGB, or RGBA with alpha 255 everywhere.
  const PngHeader header = pngHeader(readBytes(run.path));
  ASSERT_TRUE(header.valid) << run.path << " is not a PNG";
  EXPECT_EQ(header.bitDepth, 8);
  EXPECT_TRUE(header.colourType == 2 || header.colourType == 6) << "colour type " << header.colourType;
  int w = 0, h = 0, n = 0;
  unsigned char* rgba = stbi_load(run.path.c_str(), &w, &h, &n, 4);
  ASSERT_NE(rgba, nullptr);
  int translucent = 0;
  for (long i = 0; i < static_cast<long>(w) * h; ++i) translucent += rgba[4 * i + 3] != 255 ? 1 : 0;
  stbi_image_free(rgba);
  EXPECT_EQ(translucent, 0) << "pixels with alpha below 255";

  // Opaque white background: the corners and the circle's centre.
  const std::pair<int, int> whitePixels[] = {{0, 0}, {1199, 0}, {0, 799}, {1199, 799}, {600, 400}};
  for (auto [c, r] : whitePixels) EXPECT_EQ(image.at(c, r), (Rgb{255, 255, 255})) << "pixel (" << c << ", " << r << ")";

  // The view: the curve's bounds [0.5, 3.5]^2 plus 5 % (0.15) on every side, centred on 1200 x 800, so
  // 800 / 3.3 px per unit with the circle's centre at (600, 400).
  const PixelMapping m(0.35, 0.35, 3.65, 3.65, 1200, 800);
  const double halfWidth = 1.0;  // The default stroke width 2 px.
  int left = image.width, right = -1, top = image.height, bottom = -1;
  for (int r = 0; r < image.height; ++r)
    for (int c = 0; c < image.width; ++c)
      if (inked(image.at(c, r))) {
        left = std::min(left, c);
        right = std::max(right, c);
        top = std::min(top, r);
        bottom = std::max(bottom, r);
      }
  // The outermost inked pixel centres against the outer edge of the stroke, +-1 px.
  const double expectLeft = m.toPixel(kCircleCentre - Vec2(kCircleRadius, 0)).x - halfWidth;
  const double expectRight = m.toPixel(kCircleCentre + Vec2(kCircleRadius, 0)).x + halfWidth;
  const double expectTop = m.toPixel(kCircleCentre + Vec2(0, kCircleRadius)).y - halfWidth;
  const double expectBottom = m.toPixel(kCircleCentre - Vec2(0, kCircleRadius)).y + halfWidth;
  std::cout << "[defaults] ink columns " << left << ".." << right << " rows " << top << ".." << bottom
            << "; stroke edges expected at x " << expectLeft << ", " << expectRight << " and y " << expectTop << ", "
            << expectBottom << " (+-1 px)\n";
  EXPECT_NEAR(left + 0.5, expectLeft, 1.0);
  EXPECT_NEAR(right + 0.5, expectRight, 1.0);
  EXPECT_NEAR(top + 0.5, expectTop, 1.0);
  EXPECT_NEAR(bottom + 0.5, expectBottom, 1.0);

  // The default stroke width is 2 px: the profile across the leftmost point holds 2 px of ink.
  double sum = 0.0;
  for (int c = left - 3; c <= left + 6; ++c) sum += darkness(image.at(c, 400)) / ((255.0 - 26.0) / 255.0);
  EXPECT_NEAR(sum, 2.0, 0.25) << "stroke width across the leftmost point";
}

// ---------------------------------------------------------------------------------------------------------
// Errors: exit 2 for usage and input errors, exactly one stderr line beginning with "render:", nothing on
// stdout, no picture written; exit 1 for an unwritable output.

void expectRefused(const RenderRun& run, int code, const std::string& what) {
  EXPECT_EQ(run.process.exitCode, code) << what << ": " << describe(run);
  EXPECT_EQ(run.process.out, "") << what;
  const std::string& err = run.process.err;
  EXPECT_EQ(err.rfind("render:", 0), 0u) << what << ": stderr '" << err << "'";
  EXPECT_TRUE(!err.empty() && err.back() == '\n' && std::count(err.begin(), err.end(), '\n') == 1)
      << what << ": want exactly one line on stderr, got '" << err << "'";
  EXPECT_TRUE(readBytes(run.path).empty()) << what << ": wrote " << run.path;
}

TEST(RenderErrors, UsageAndInputErrorsExit2) {
  const std::string good = dataDir() + "/parabola.json";
  expectRefused(runRender("err_view_x", good, {"--view", "1,0,0,1"}), 2, "--view 1,0,0,1 (x0 >= x1)");
  expectRefused(runRender("err_view_y", good, {"--view", "0,1,1,1"}), 2, "--view 0,1,1,1 (y0 >= y1)");
  expectRefused(runRender("err_view_count", good, {"--view", "0,0,1"}), 2, "--view with three numbers");
  expectRefused(runRender("err_unknown_option", good, {"--frobnicate"}), 2, "unknown option");
  expectRefused(runRender("err_broken", dataDir() + "/broken.json", {}), 2, "a broken file");
  expectRefused(runRender("err_unknown_kind", dataDir() + "/unknown_kind.json", {}), 2, "unknown input kind");
  expectRefused(runRender("err_missing_file", dataDir() + "/no-such-file.json", {}), 2, "a missing input");

  // Missing -o: run by hand, since runRender always passes one.
  const test::ProcessResult noOutput = test::runProcess(exePath(), {"render", good});
  EXPECT_EQ(noOutput.exitCode, 2) << noOutput.err;
  EXPECT_EQ(noOutput.out, "");
  EXPECT_EQ(noOutput.err.rfind("render:", 0), 0u) << noOutput.err;
  EXPECT_EQ(std::count(noOutput.err.begin(), noOutput.err.end(), '\n'), 1) << noOutput.err;
}

TEST(RenderErrors, UnwritableOutputExits1) {
  const std::string path = outputDir() + "/no-such-folder/out.png";
  const test::ProcessResult run = test::runProcess(exePath(), {"render", dataDir() + "/parabola.json", "-o", path});
  EXPECT_EQ(run.exitCode, 1) << run.err;
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err.rfind("render:", 0), 0u) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
}

TEST(RenderErrors, OutOfMemoryIsAnInternalErrorNotACrash) {
  // A 16384 x 16384 picture needs 1 GiB buffers; with the address space limited to 768 MB they cannot be
  // had. The process must say so and exit 1, not abort, hang or die inside Mesa.
  const std::string path = outputDir() + "/out_of_memory.png";
  const test::ProcessResult run = test::runProcess(
      "/usr/bin/prlimit",
      {"--as=805306368", "--", exePath(), "render", dataDir() + "/parabola.json", "-o", path, "--size", "16384x16384"});
  EXPECT_EQ(run.exitCode, 1) << run.err;
  EXPECT_EQ(run.err.rfind("render: picture too large: 16384x16384 needs about 3.2 GB", 0), 0u) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_TRUE(readBytes(path).empty());
}

}  // namespace
}  // namespace continuum::imagetest
