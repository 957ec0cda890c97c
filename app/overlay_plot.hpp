#pragma once
// Several series on one set of axes as standalone SVG, with a legend: the comparison's overlaid
// radial profiles and the sweep's porosity against D'/d with the correlations as curves.
// (porosity/svg_plot.hpp draws a single polyline; this is its multi-series sibling for app/.)
#include <optional>
#include <string>
#include <vector>

namespace packbed {

struct PlotSeries {
  std::string label;
  std::vector<double> x, y;
  bool line = true;      // join the points
  bool markers = false;  // draw a circle at each point
  bool dashed = false;
};

struct OverlayPlotSpec {
  std::string title, x_label, y_label;
  double x_scale = 1.0;  // multiply x by this for display (e.g. 1000 for mm)
  std::optional<double> y_min, y_max;  // fixed y range; otherwise from the data
};

std::string overlay_plot_svg(const std::vector<PlotSeries>& series, const OverlayPlotSpec& spec);

}  // namespace packbed
