#pragma once
// The one plotter of the project: series on one set of axes as standalone SVG, with a legend when
// the series are labelled. The report's profile and g(r), the comparison's overlaid profiles and the
// sweep's porosity against D'/d with the correlations as curves.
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

struct PlotSpec {
  std::string title, x_label, y_label;
  double x_scale = 1.0;  // multiply x by this for display (e.g. 1000 for mm)
  std::optional<double> y_min, y_max;  // fixed ends of the y range; otherwise from the data, padded 5 %
};

std::string plot_svg(const std::vector<PlotSeries>& series, const PlotSpec& spec);

}  // namespace packbed
