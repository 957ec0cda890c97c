#pragma once
// The one plotter of the project: series on one set of axes as standalone SVG, with a legend when
// the series are labelled. The report's profile and g(r), the comparison's overlaid profiles and the
// sweep's porosity against D'/d with the correlations as curves. The helpers below are shared with
// the bed's cross-section figure (report/slice_svg.hpp), so both look alike.
#include <cstddef>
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

// Tick step of 1, 2 or 5 times a power of ten giving about five ticks over `span`.
double tick_step(double span);
// Text safe inside an SVG element or attribute.
std::string svg_escape(const std::string& s);
// The colour of the k-th series (cycles through seven).
const char* series_colour(std::size_t k);

std::string plot_svg(const std::vector<PlotSeries>& series, const PlotSpec& spec);

}  // namespace packbed
