#include "app/ui_style.hpp"

#include <algorithm>
#include <cmath>

namespace continuum::app {

Layout computeLayout(double width, double height, bool presentation, const UiMetrics& metrics, int plots,
                     int toolbarRows) {
  const bool plot = plots > 0;
  Layout layout;
  if (presentation) {
    layout.canvas = {0.0, 0.0, width, height};
    return layout;
  }
  // Panels never take more than about half of a small window.
  const double status = std::round(std::min<double>(metrics.statusBarHeight(), 0.25 * height));
  const double top = std::round(std::min<double>(metrics.topBarHeight(std::max(1, toolbarRows)), 0.3 * height));
  const double panel = std::round(std::min<double>(metrics.panelWidth(), 0.45 * width));
  const double bottom = std::max(top, height - status);
  const double canvasWidth = std::max(0.0, width - panel);
  // One plot takes kBasePlotHeight; stacked plots more, up to half the height between the bars.
  const double asked = metrics.plotHeight() * (1.0 + 0.45 * (std::clamp(plots, 1, 3) - 1));
  const double plotHeight = plot ? std::round(std::min<double>(asked, (plots > 1 ? 0.5 : 0.4) * (bottom - top))) : 0.0;
  layout.topBar = {0.0, 0.0, width, top};
  layout.canvas = {0.0, top, canvasWidth, std::max(0.0, bottom - top - plotHeight)};
  if (plot) layout.plot = {0.0, bottom - plotHeight, canvasWidth, plotHeight};
  layout.panel = {width - panel, top, panel, bottom - top};
  layout.statusBar = {0.0, bottom, width, height - bottom};
  return layout;
}

}  // namespace continuum::app
