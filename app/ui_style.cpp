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

}  // namespace continuum::app
