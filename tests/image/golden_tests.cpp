// Golden images of typical scenes (tests/data/golden/*.png, described in its README.md), compared per
// channel with Magnum-style (max, mean) thresholds. On a failure the expected and actual pictures, a diff and
// the three side by side are saved under the build tree's output dir, their paths printed, and the message
// gives the bounding box of the differing pixels and the max and mean per channel. CONTINUUM_UPDATE_GOLDENS=1
// rewrites the goldens from the actual pictures instead (the one switch; tests/data/golden/README.md).
//
// The thresholds are checked for teeth here too: a scene moved by 2 px and a knot glyph in another mode's
// colour must fail them, and a scene moved by 1/16 px must pass.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "image_support.hpp"

namespace continuum::imagetest {
namespace {

// Per-channel thresholds, in 8-bit levels. Exact would pass on one machine (the render is deterministic), but
// the goldens are shared between machines whose Mesa/llvmpipe versions may round the anti-aliasing ramps
// (coverage from a distance computed in float, FMA contraction, edge rasterization at sub-pixel precision)
// differently. Such differences touch only edge pixels and move an edge by far less than 1/16 px:
//  - max <= 24: 1/10 px of edge movement changes a pixel by at most ~23 levels; and 24 is well below 60,
//    the smallest channel difference between two mode colours (G1 rgb(12,140,110) vs C2 rgb(30,140,50)),
//    so a glyph drawn in another mode's colour fails.
//  - mean <= 0.5: rounding differences of a few levels on the edge pixels (a few % of a picture) average far
//    below 0.5; a curve moved by 2 px averages several levels over these pictures.
constexpr int kMaxDelta = 24;
constexpr double kMeanDelta = 0.5;

struct Delta {
  std::array<int, 3> max{0, 0, 0};
  std::array<double, 3> mean{0, 0, 0};
  int differing = 0;                     ///< Pixels differing in any channel.
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  ///< Bounding box of the differing pixels (inclusive).
  bool sizeMismatch = false;

  bool withinThresholds() const {
    if (sizeMismatch) return false;
    for (int ch = 0; ch < 3; ++ch)
      if (max[ch] > kMaxDelta || mean[ch] > kMeanDelta) return false;
    return true;
  }
  std::string str() const {
    if (sizeMismatch) return "sizes differ";
    std::ostringstream s;
    s << differing << " pixels differ";
    if (differing > 0) s << " in columns " << x0 << ".." << x1 << ", rows " << y0 << ".." << y1;
    s << "; max (r, g, b) = (" << max[0] << ", " << max[1] << ", " << max[2] << "), mean = (" << mean[0] << ", "
      << mean[1] << ", " << mean[2] << "); thresholds max <= " << kMaxDelta << ", mean <= " << kMeanDelta;
    return s.str();
  }
};

Delta compare(const Image& actual, const Image& expected) {
  Delta d;
  if (actual.width != expected.width || actual.height != expected.height) {
    d.sizeMismatch = true;
    return d;
  }
  std::array<double, 3> sum{0, 0, 0};
  d.x0 = actual.width;
  d.y0 = actual.height;
  for (int y = 0; y < actual.height; ++y) {
    for (int x = 0; x < actual.width; ++x) {
      const Rgb a = actual.at(x, y), e = expected.at(x, y);
      bool differs = false;
      for (int ch = 0; ch < 3; ++ch) {
        const int delta = std::abs(int(a[ch]) - int(e[ch]));
        d.max[ch] = std::max(d.max[ch], delta);
        sum[ch] += delta;
        differs = differs || delta != 0;
      }
      if (differs) {
        ++d.differing;
        d.x0 = std::min(d.x0, x);
        d.y0 = std::min(d.y0, y);
        d.x1 = std::max(d.x1, x);
        d.y1 = std::max(d.y1, y);
      }
    }
  }
  const double n = static_cast<double>(actual.width) * actual.height;
  for (int ch = 0; ch < 3; ++ch) d.mean[ch] = sum[ch] / n;
  return d;
}

// The expected picture faded to a light grey where the pixels agree, red (darker for larger deltas) where
// they differ.
Image diffImage(const Image& actual, const Image& expected) {
  Image diff{actual.width, actual.height, std::vector<std::uint8_t>(actual.rgb.size())};
  for (int y = 0; y < actual.height; ++y) {
    for (int x = 0; x < actual.width; ++x) {
      const Rgb a = actual.at(x, y), e = expected.at(x, y);
      int delta = 0;
      for (int ch = 0; ch < 3; ++ch) delta = std::max(delta, std::abs(int(a[ch]) - int(e[ch])));
      const std::size_t i = (static_cast<std::size_t>(y) * actual.width + x) * 3;
      if (delta == 0) {
        const int grey = (e[0] + e[1] + e[2]) / 3;
        const auto faded = static_cast<std::uint8_t>(255 - (255 - grey) / 4);
        diff.rgb[i] = diff.rgb[i + 1] = diff.rgb[i + 2] = faded;
      } else {
        const auto fade = static_cast<std::uint8_t>(std::max(0, 200 - 2 * delta));
        diff.rgb[i] = 255;
        diff.rgb[i + 1] = diff.rgb[i + 2] = fade;
      }
    }
  }
  return diff;
}

// Expected | actual | diff in one picture, separated by 8 px grey gutters, for one look at a failure.
Image sideBySide(const Image& expected, const Image& actual, const Image& diff) {
  constexpr int kGutter = 8;
  constexpr std::uint8_t kGutterGrey = 128;
  const Image* parts[] = {&expected, &actual, &diff};
  Image out{0, 0, {}};
  for (const Image* part : parts) {
    out.width += part->width;
    out.height = std::max(out.height, part->height);
  }
  out.width += 2 * kGutter;
  out.rgb.assign(static_cast<std::size_t>(out.width) * out.height * 3, kGutterGrey);
  int x0 = 0;
  for (const Image* part : parts) {
    for (int y = 0; y < part->height; ++y) {
      const std::size_t from = static_cast<std::size_t>(y) * part->width * 3;
      const std::size_t to = (static_cast<std::size_t>(y) * out.width + x0) * 3;
      std::copy_n(part->rgb.begin() + from, part->width * 3, out.rgb.begin() + to);
    }
    x0 += part->width + kGutter;
  }
  return out;
}

bool updatingGoldens() {
  const char* v = std::getenv("CONTINUUM_UPDATE_GOLDENS");
  return v != nullptr && std::string(v) == "1";
}

struct Scene {
  const char* name;  ///< Golden file name without .png; also the name of the actual and diff pictures.
  std::string input;
  std::vector<std::string> options;
};

std::string lecture() {
  return examplesDir() + "/lecture-continuity.continuum.json";
}

// The legend scene's view: 4.5 x 1.5 world units on 480 x 160, 320/3 px per unit.
constexpr double kLegendX0 = -0.25, kLegendY0 = -0.6, kLegendX1 = 4.25, kLegendY1 = 0.9;

// x0,y0,x1,y1 in the shortest form that reads back to the same doubles.
std::string viewOption(double x0, double y0, double x1, double y1) {
  std::string s;
  for (double v : {x0, y0, x1, y1}) {
    char buffer[32];
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, v).ptr;
    if (!s.empty()) s += ',';
    s.append(buffer, end);
  }
  return s;
}

Scene legendScene() {
  return {"legend",
          dataDir() + "/modes.continuum.json",
          {"--knots", "--size", "480x160", "--view", viewOption(kLegendX0, kLegendY0, kLegendX1, kLegendY1)}};
}

void expectMatchesGolden(const Scene& scene) {
  const RenderRun run = runRender(scene.name, scene.input, scene.options);
  ASSERT_TRUE(run.image) << describe(run);
  const std::string golden = goldenDir() + "/" + scene.name + ".png";
  if (updatingGoldens()) {
    const core::Status written = render::writePng(*run.image, golden);
    ASSERT_TRUE(written.ok()) << written.error().message;
    std::cout << "[golden] " << scene.name << ": REWROTE " << golden << " (CONTINUUM_UPDATE_GOLDENS=1)\n";
    return;
  }
  const auto expected = render::readPng(golden);
  ASSERT_TRUE(expected.ok()) << "no golden " << golden << " (" << expected.error().message
                             << "); the actual picture is " << run.path
                             << "; to accept it: CONTINUUM_UPDATE_GOLDENS=1 ctest -R '^image$'";
  const Delta d = compare(*run.image, *expected);
  std::cout << "[golden] " << scene.name << ": " << d.str() << "\n";
  if (d.withinThresholds()) return;
  // The expected picture is written too, so that the three lie next to each other in the build tree.
  const std::string base = outputDir() + "/" + scene.name;
  const std::string expectedPath = base + ".expected.png", actualPath = base + ".actual.png";
  const std::string diffPath = base + ".diff.png", sideBySidePath = base + ".side-by-side.png";
  EXPECT_TRUE(render::writePng(*expected, expectedPath).ok());
  EXPECT_TRUE(render::writePng(*run.image, actualPath).ok());
  std::string pictures = "\n  expected: " + expectedPath + "\n  actual:   " + actualPath;
  if (!d.sizeMismatch) {
    const Image diff = diffImage(*run.image, *expected);
    EXPECT_TRUE(render::writePng(diff, diffPath).ok());
    EXPECT_TRUE(render::writePng(sideBySide(*expected, *run.image, diff), sideBySidePath).ok());
    pictures += "\n  diff:     " + diffPath + "\n  expected | actual | diff: " + sideBySidePath;
  }
  ADD_FAILURE() << scene.name << " differs from " << golden << ": " << d.str() << pictures
                << "\n  command: " << run.command
                << "\n  if the change is intended: CONTINUUM_UPDATE_GOLDENS=1 ctest -R '^image$'";
}

// One knot of each mode (C0 square, G1 diamond, C1 circle, G2 triangle, C2 ring), flags only: the curve
// dark on white.
TEST(RenderGolden, ModeGlyphLegend) {
  expectMatchesGolden(legendScene());
}

// The lecture example as the editor's canvas draws it (document colours and view, grid, knots, handles)
// with every curve's comb.
TEST(RenderGolden, CombEditorStyle) {
  expectMatchesGolden({"comb_editor", lecture(), {"--comb", "--editor-style", "--size", "480x360"}});
}

TEST(RenderGolden, KnotsAndPolygon) {
  expectMatchesGolden(
      {"knots_polygon", lecture(), {"--knots", "--polygon", "--size", "480x360", "--view", "-1.5,-1.25,1.5,1"}});
}

// Selection and hover states: knots 3 and 5 selected (dark ring), knot 4 hovered (gold ring).
TEST(RenderGolden, SelectionAndHover) {
  expectMatchesGolden({"selection",
                       dataDir() + "/modes.continuum.json",
                       {"--knots", "--polygon", "--select", "3,5", "--hover", "4", "--size", "480x160", "--view",
                        "-0.25,-0.6,4.25,0.9"}});
}

// The parabola over the grid and the axes (x axis at row 240, y axis at column 240).
TEST(RenderGolden, Grid) {
  expectMatchesGolden(
      {"grid", dataDir() + "/parabola.json", {"--grid", "--size", "480x320", "--view", "-1.5,-0.5,1.5,1.5"}});
}

// Strokes of widths 0.5 to 24 px in the document's two colours (editor style honours each curve's width):
// anti-aliasing of hairlines, round caps and the outline of thick strokes along an S-bend.
TEST(RenderGolden, StrokeWidths) {
  expectMatchesGolden({"strokes", dataDir() + "/strokes.continuum.json", {"--editor-style", "--size", "480x360"}});
}

// The continuity overlays (docs/cli.md `overlays`) as the editor's canvas draws them, one picture each.
std::string overlayDoc(const char* name) {
  return dataDir() + "/overlay_" + name + ".continuum.json";
}
const std::vector<std::string> kOverlayOptions{"--editor-style", "--size", "480x360"};

// The particle on y = x² at t = 0.5: velocity (blue) and acceleration (orange) arrows with explicit scales,
// the osculating circle of radius √2 and its centre (-1/2, 5/4).
TEST(RenderGolden, OverlayParticle) {
  expectMatchesGolden({"overlay_particle", overlayDoc("parabola"), kOverlayOptions});
}

// The particle at a G² joint that is not C¹: both one-sided sets, t⁻ (dark blue, orange) over t⁺ (cyan,
// brown); the velocity doubles along one direction, the two osculating circles coincide.
TEST(RenderGolden, OverlayParticleAtAJoint) {
  expectMatchesGolden({"overlay_particle_joint", overlayDoc("particle_joint"), kOverlayOptions});
}

// De Casteljau at u = 0.4: the control polygon (grey), levels 1 (teal) and 2 (purple) with their points, and
// the point on the curve (black diamond).
TEST(RenderGolden, OverlayDeCasteljau) {
  expectMatchesGolden({"overlay_decasteljau", overlayDoc("decasteljau"), kOverlayOptions});
}

// The joint constructions at a C¹-only joint: the handles (green), the G² triangles (purple), the A-frame
// legs (orange) ending at d⁻ (pink disc) and d⁺ (blue ring) apart; and at a C² joint, the disc inside the ring.
TEST(RenderGolden, OverlayConstructionC1) {
  expectMatchesGolden({"overlay_construction_c1", overlayDoc("aframe_c1"), kOverlayOptions});
}
TEST(RenderGolden, OverlayConstructionC2) {
  expectMatchesGolden({"overlay_construction_c2", overlayDoc("aframe_c2"), kOverlayOptions});
}

// One data set interpolated chordally (the curve, black) and under uniform (red), centripetal (blue), Foley
// (orange) and affine (purple).
TEST(RenderGolden, OverlayParameterizations) {
  expectMatchesGolden({"overlay_parameterizations", overlayDoc("parameterizations"), kOverlayOptions});
}

// The thresholds have teeth: the legend moved by 2 px, or with its G1 glyph in C2's colour, fails them; moved
// by 1/16 px (more than any rounding difference between drivers) it passes them.
TEST(RenderGolden, ThresholdsCatchA2PxShiftAndAWrongGlyphColour) {
  if (updatingGoldens()) GTEST_SKIP() << "goldens are being rewritten";
  const auto golden = render::readPng(goldenDir() + "/legend.png");
  ASSERT_TRUE(golden.ok()) << golden.error().message;
  const Scene base = legendScene();
  const double unit = (kLegendX1 - kLegendX0) / 480.0;  // World units per pixel.

  auto shifted = [&](const char* name, double px) {
    Scene s = base;
    s.name = name;
    // Moving the view left by px pixels moves the picture right by px pixels.
    s.options.back() = viewOption(kLegendX0 - px * unit, kLegendY0, kLegendX1 - px * unit, kLegendY1);
    const RenderRun run = runRender(s.name, s.input, s.options);
    EXPECT_TRUE(run.image) << describe(run);
    return run.image.value_or(Image{});
  };

  const Delta moved = compare(shifted("legend_shift_2px", 2.0), *golden);
  std::cout << "[teeth] legend moved 2 px vs golden: " << moved.str() << "\n";
  EXPECT_FALSE(moved.withinThresholds()) << "a 2 px move passes the thresholds";

  Image recoloured = *golden;
  const Rgb g1{12, 140, 110}, c2{30, 140, 50};
  int changed = 0;
  for (std::size_t i = 0; i < recoloured.rgb.size(); i += 3) {
    bool near = true;
    for (int ch = 0; ch < 3; ++ch) near = near && std::abs(int(recoloured.rgb[i + ch]) - int(g1[ch])) <= 2;
    if (!near) continue;
    for (int ch = 0; ch < 3; ++ch) recoloured.rgb[i + ch] = c2[ch];
    ++changed;
  }
  const Delta wrongColour = compare(recoloured, *golden);
  std::cout << "[teeth] legend with the G1 glyph's " << changed << " fill pixels in C2's colour: " << wrongColour.str()
            << "\n";
  EXPECT_GT(changed, 20) << "the G1 glyph's fill rgb(12, 140, 110) is not in the golden";
  EXPECT_FALSE(wrongColour.withinThresholds()) << "a glyph in another mode's colour passes the thresholds";

  const RenderRun now = runRender("legend_unshifted", base.input, base.options);
  ASSERT_TRUE(now.image) << describe(now);
  const Delta subPixel = compare(shifted("legend_shift_sixteenth", 1.0 / 16.0), *now.image);
  std::cout << "[teeth] legend moved 1/16 px vs unmoved: " << subPixel.str() << "\n";
  EXPECT_TRUE(subPixel.withinThresholds()) << "thresholds too tight for sub-pixel differences";
}

}  // namespace
}  // namespace continuum::imagetest
