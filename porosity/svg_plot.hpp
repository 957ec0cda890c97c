#pragma once
// A minimal line plot as standalone SVG (axes, ticks, one polyline), for report figures.
#include <string>
#include <vector>

namespace packbed::porosity {

struct PlotSpec {
  std::string title, x_label, y_label;
  double x_scale = 1.0;  // multiply x by this for display (e.g. 1000 for mm)
};

std::string line_plot_svg(const std::vector<double>& x, const std::vector<double>& y, const PlotSpec& spec);

}  // namespace packbed::porosity
