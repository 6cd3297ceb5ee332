#include "app/ui_style.hpp"

#include <algorithm>
#include <cmath>

namespace continuum::app {

Layout computeLayout(double width, double height, bool presentation, const UiMetrics& metrics) {
  Layout layout;
  if (presentation) {
    layout.canvas = {0.0, 0.0, width, height};
    return layout;
  }
  // Panels never take more than about half of a small window.
  const double status = std::round(std::min<double>(metrics.statusBarHeight(), 0.5 * height));
  const double panel = std::round(std::min<double>(metrics.panelWidth(), 0.45 * width));
  const double top = std::max(0.0, height - status);
  layout.canvas = {0.0, 0.0, std::max(0.0, width - panel), top};
  layout.panel = {width - panel, 0.0, panel, top};
  layout.statusBar = {0.0, top, width, status};
  return layout;
}

std::optional<render::Rgb> parseHexColour(std::string_view text) {
  if (text.size() != 7 || text[0] != '#') return std::nullopt;
  auto digit = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  };
  render::Rgb rgb{};
  for (int i = 0; i < 3; ++i) {
    const int hi = digit(text[1 + 2 * i]);
    const int lo = digit(text[2 + 2 * i]);
    if (hi < 0 || lo < 0) return std::nullopt;
    rgb[i] = static_cast<std::uint8_t>(hi * 16 + lo);
  }
  return rgb;
}

}  // namespace continuum::app
