// app::OverlayPanelPass in process on an OSMesa context (part of app_offscreen_tests, whose main() skips
// loudly without one): the ImGui session and its font atlas are made only for a picture that has panels, once
// for any number of pictures at one UI scale, and again only when a picture asks for another scale; what it
// draws lands in the context's picture, where app/overlay_panels.hpp's sizes put it (worked out here by hand:
// a 220 s px inset 8 s px from the right and bottom edges, outlined in rgb(90, 98, 110)).
#include <gtest/gtest.h>

#include <cstdint>
#include <iostream>

#include "app/overlay_panels.hpp"
#include "app/ui_style.hpp"
#include "render/context.hpp"
#include "render/frame.hpp"

namespace continuum {
namespace {

using core::Vec2;

constexpr render::Size kPicture{800, 600};

/// The pixel at column x, row y from the top of the context's picture (its rows are bottom-first).
render::Rgb pixelAt(const render::OsMesaContext& context, int x, int y) {
  const render::Size size = context.framebufferSize();
  const std::uint8_t* p = context.pixels() + (static_cast<std::size_t>(size.height - 1 - y) * size.width + x) * 4;
  return {p[0], p[1], p[2]};
}

bool isBorder(render::Rgb p) {
  return std::abs(p[0] - 90) <= 40 && std::abs(p[1] - 98) <= 40 && std::abs(p[2] - 110) <= 40;
}

app::OverlayPanels somePanels() {
  app::OverlayPanels panels;
  panels.numbers = {"t = 0.5   |x\u2032| = 1", "arrows: x\u2032 \u00d7 1"};
  panels.hodograph = app::HodographInset{{Vec2(1.0, 0.0), Vec2(0.0, 1.0), Vec2(-1.0, 0.0)}, Vec2(0.0, 0.5)};
  return panels;
}

/// Draws `panels` over a cleared picture and waits for it.
void drawPicture(render::OsMesaContext& context, app::OverlayPanelPass& pass, const app::OverlayPanels& panels,
                 float scale) {
  render::beginFrame(kPicture, app::colours::kCanvas);
  const core::Status drawn = pass.draw(panels, kPicture, scale);
  ASSERT_TRUE(drawn.ok()) << drawn.error().message;
  context.present();
}

TEST(OverlayPanelPass, OneFontForManyPicturesAndAnotherOnlyForAnotherScale) {
  auto context = render::OsMesaContext::create(kPicture);
  ASSERT_TRUE(context.ok()) << context.error().message;
  app::OverlayPanelPass pass;  // After the context: destroyed first, while its GL objects' context lives.

  // No panels: no ImGui session, the picture untouched.
  drawPicture(**context, pass, app::OverlayPanels{}, 1.0f);
  EXPECT_EQ(pass.fontBuilds(), 0);
  EXPECT_FALSE(isBorder(pixelAt(**context, 572, 450)));

  // Five pictures at UI scale 1: one font; the inset 220 px, its left edge at column 800 - 228 = 572, its top
  // row 600 - 228 = 372.
  for (int i = 0; i < 5; ++i) drawPicture(**context, pass, somePanels(), 1.0f);
  std::cout << "[panel pass] 5 pictures at UI scale 1: " << pass.fontBuilds() << " font build(s) (wanted 1)\n";
  EXPECT_EQ(pass.fontBuilds(), 1);
  EXPECT_TRUE(isBorder(pixelAt(**context, 572, 450)));
  EXPECT_TRUE(isBorder(pixelAt(**context, 650, 372)));
  EXPECT_FALSE(isBorder(pixelAt(**context, 569, 450)));

  // UI scale 1.5: the font again, once for two pictures; the inset min(330, 0.4 x 600 = 240) = 240 px, 12 px
  // from the edges: its left edge at column 800 - 252 = 548.
  drawPicture(**context, pass, somePanels(), 1.5f);
  drawPicture(**context, pass, somePanels(), 1.5f);
  std::cout << "[panel pass] then 2 pictures at UI scale 1.5: " << pass.fontBuilds() << " font builds (wanted 2)\n";
  EXPECT_EQ(pass.fontBuilds(), 2);
  EXPECT_TRUE(isBorder(pixelAt(**context, 548, 450)));
  EXPECT_FALSE(isBorder(pixelAt(**context, 572, 450)));
}

}  // namespace
}  // namespace continuum
