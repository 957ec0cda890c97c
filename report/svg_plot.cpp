#include "report/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace packbed {

double tick_step(double span) {
  if (!(span > 0)) return 1.0;
  const double raw = span / 5, p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

std::string svg_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

const char* series_colour(std::size_t k) {
  static const char* palette[] = {"#1f5fa8", "#c0392b", "#27ae60", "#8e44ad", "#d68910", "#17a589", "#566573"};
  return palette[k % (sizeof palette / sizeof palette[0])];
}

std::string plot_svg(const std::vector<PlotSeries>& series, const PlotSpec& spec) {
  bool legend = false;
  for (const PlotSeries& s : series) legend = legend || !s.label.empty();
  const double W = legend ? 720 : 640, H = 440, left = 70, right = legend ? 170 : 20, top = 40, bottom = 55;
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const PlotSeries& s : series)
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      x0 = std::min(x0, s.x[i] * spec.x_scale);
      x1 = std::max(x1, s.x[i] * spec.x_scale);
      y0 = std::min(y0, s.y[i]);
      y1 = std::max(y1, s.y[i]);
    }
  if (!(x1 >= x0)) x0 = 0, x1 = 1;
  if (!(y1 >= y0)) y0 = 0, y1 = 1;
  if (x1 <= x0) x0 -= 0.5, x1 += 0.5;
  if (y1 <= y0) y0 -= 0.01, y1 += 0.01;
  const double pad = 0.05 * (y1 - y0);
  y0 = spec.y_min ? *spec.y_min : y0 - pad;
  y1 = spec.y_max ? *spec.y_max : y1 + pad;
  if (y1 <= y0) y1 = y0 + 1;
  auto px = [&](double v) { return left + (v - x0) / (x1 - x0) * (W - left - right); };
  auto py = [&](double v) { return H - bottom - (v - y0) / (y1 - y0) * (H - top - bottom); };
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s << "<text x=\"" << (left + W - right) / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">"
    << svg_escape(spec.title) << "</text>\n";
  s << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << W - left - right << "\" height=\""
    << H - top - bottom << "\" fill=\"none\" stroke=\"black\"/>\n";
  const double xs = tick_step(x1 - x0), ys = tick_step(y1 - y0);
  for (double v = std::ceil(x0 / xs) * xs; v <= x1 + 1e-9 * xs; v += xs)
    s << "<line x1=\"" << px(v) << "\" y1=\"" << H - bottom << "\" x2=\"" << px(v) << "\" y2=\"" << H - bottom + 5
      << "\" stroke=\"black\"/><text x=\"" << px(v) << "\" y=\"" << H - bottom + 18
      << "\" text-anchor=\"middle\">" << (std::abs(v) < 1e-12 * xs ? 0.0 : v) << "</text>\n";
  for (double v = std::ceil(y0 / ys) * ys; v <= y1 + 1e-9 * ys; v += ys)
    s << "<line x1=\"" << left - 5 << "\" y1=\"" << py(v) << "\" x2=\"" << left << "\" y2=\"" << py(v)
      << "\" stroke=\"black\"/><text x=\"" << left - 8 << "\" y=\"" << py(v) + 4 << "\" text-anchor=\"end\">"
      << (std::abs(v) < 1e-12 * ys ? 0.0 : v) << "</text>\n";
  s << "<text x=\"" << (left + W - right) / 2 << "\" y=\"" << H - 12 << "\" text-anchor=\"middle\">"
    << svg_escape(spec.x_label) << "</text>\n";
  s << "<text x=\"16\" y=\"" << (top + H - bottom) / 2 << "\" text-anchor=\"middle\" transform=\"rotate(-90 16 "
    << (top + H - bottom) / 2 << ")\">" << svg_escape(spec.y_label) << "</text>\n";
  // Clip the data to the frame so a fixed y range cannot spill over the axes.
  s << "<clipPath id=\"frame\"><rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << W - left - right
    << "\" height=\"" << H - top - bottom << "\"/></clipPath>\n<g clip-path=\"url(#frame)\">\n";
  for (std::size_t k = 0; k < series.size(); ++k) {
    const PlotSeries& ser = series[k];
    const std::size_t n = std::min(ser.x.size(), ser.y.size());
    if (ser.line && n > 1) {
      s << "<polyline fill=\"none\" stroke=\"" << series_colour(k) << "\" stroke-width=\"1.4\""
        << (ser.dashed ? " stroke-dasharray=\"6 4\"" : "") << " points=\"";
      for (std::size_t i = 0; i < n; ++i)
        if (std::isfinite(ser.x[i]) && std::isfinite(ser.y[i]))
          s << px(ser.x[i] * spec.x_scale) << ',' << py(ser.y[i]) << ' ';
      s << "\"/>\n";
    }
    if (ser.markers)
      for (std::size_t i = 0; i < n; ++i)
        if (std::isfinite(ser.x[i]) && std::isfinite(ser.y[i]))
          s << "<circle cx=\"" << px(ser.x[i] * spec.x_scale) << "\" cy=\"" << py(ser.y[i])
            << "\" r=\"3.5\" fill=\"" << series_colour(k) << "\"/>\n";
  }
  s << "</g>\n";
  for (std::size_t k = 0; legend && k < series.size(); ++k) {
    const double ly = top + 14 + 18 * static_cast<double>(k), lx = W - right + 12;
    s << "<line x1=\"" << lx << "\" y1=\"" << ly << "\" x2=\"" << lx + 22 << "\" y2=\"" << ly << "\" stroke=\""
      << series_colour(k) << "\" stroke-width=\"2\"" << (series[k].dashed ? " stroke-dasharray=\"6 4\"" : "")
      << (series[k].line ? "" : " stroke-opacity=\"0\"") << "/>";
    if (series[k].markers)
      s << "<circle cx=\"" << lx + 11 << "\" cy=\"" << ly << "\" r=\"3.5\" fill=\"" << series_colour(k) << "\"/>";
    s << "<text x=\"" << lx + 28 << "\" y=\"" << ly + 4 << "\">" << svg_escape(series[k].label) << "</text>\n";
  }
  s << "</svg>\n";
  return s.str();
}

}  // namespace packbed
