#include "report/slice_svg.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/number_text.hpp"
#include "report/svg_plot.hpp"

namespace packbed {
namespace {

constexpr const char* kWallColour = "#404040";
constexpr double kPanelWidth = 480, kMaxPanelHeight = 640;  // [px] the panels' largest extent
constexpr double kMargin = 24, kGap = 56, kTop = 78, kRow = 18;

std::string mm_text(double metres) { return number_text(metres * 1e3, 4) + " mm"; }

// Where everything goes, in px; the panels share one scale so they compare at a glance.
struct Layout {
  double scale = 1.0;     // px per mm
  double edge = 0.0;      // outer wall's outer edge [mm]: the horizontal panel's half-width
  double view_top = 0.0;  // [mm] top of the vertical section drawn
  double panel = 0.0;     // [px] width of each panel
  double hx = 0.0, hy = 0.0;  // centre of the horizontal panel (the axis)
  double vx = 0.0, vy = 0.0;  // the axis at the floor, in the vertical panel
  double below = 0.0;     // [px] first line under the panels
};

// The vertical section is drawn up to just above its highest disc (or the horizontal plane), at most
// to the container's top: a bed in a tall container would otherwise be a strip at the bottom.
Layout lay_out(const SliceFigure& f) {
  const porosity::VerticalSection& v = f.vertical;
  Layout l;
  for (const porosity::WallRect& w : v.walls) l.edge = std::max({l.edge, -w.s_min, w.s_max});
  l.edge = std::max(l.edge, f.horizontal.outer_face) * 1e3;
  double top = f.horizontal.z;
  for (const porosity::SectionDisc& d : v.discs) top = std::max(top, d.v + d.radius);
  l.view_top = std::min(v.height, top + 0.1 * l.edge * 1e-3) * 1e3;
  l.scale = std::min(kPanelWidth / (2 * l.edge), kMaxPanelHeight / std::max(l.view_top, 1e-9));
  l.panel = 2 * l.edge * l.scale;
  l.hx = kMargin + l.panel / 2;
  l.hy = kTop + l.panel / 2;
  l.vx = kMargin + 1.5 * l.panel + kGap;
  l.vy = kTop + l.view_top * l.scale;
  l.below = kTop + std::max(l.panel, l.view_top * l.scale) + 30;
  return l;
}

void disc(std::ostream& s, const porosity::SectionDisc& d) {
  s << "<circle class=\"disc\" cx=\"" << d.u * 1e3 << "\" cy=\"" << d.v * 1e3 << "\" r=\"" << d.radius * 1e3
    << "\" fill=\"" << series_colour(d.size_class) << "\"/>\n";
}

// A volume-less wall is a hairline 1.2 px wide, given in the panel's millimetres (renderers that ignore
// vector-effect would otherwise scale a fixed stroke); a thick wall is drawn to scale.
struct Hairline {
  double mm;
};
std::ostream& operator<<(std::ostream& s, Hairline h) { return s << " stroke-width=\"" << h.mm << "\""; }

// A ring of wall material as a circle stroked as wide as the wall, about its middle radius.
void ring(std::ostream& s, const porosity::WallRing& w, Hairline hairline) {
  const double mid = 0.5 * (w.r_inner + w.r_outer) * 1e3, width = (w.r_outer - w.r_inner) * 1e3;
  s << "<circle class=\"wall\" r=\"" << mid << "\" fill=\"none\" stroke=\"" << kWallColour << "\"";
  if (width > 0) s << " stroke-width=\"" << width << "\"/>\n";
  else s << hairline << "/>\n";
}

void plate(std::ostream& s, const porosity::WallStrip& p, Hairline hairline) {
  const double c = std::cos(p.angle), sn = std::sin(p.angle), h = p.half_thickness * 1e3;
  auto corner = [&](double u, double v) { s << (u * c - v * sn) << ',' << (u * sn + v * c) << ' '; };
  const double u0 = p.u_min * 1e3, u1 = p.u_max * 1e3;
  if (h > 0) {
    s << "<polygon class=\"wall\" fill=\"" << kWallColour << "\" points=\"";
    corner(u0, -h);
    corner(u1, -h);
    corner(u1, h);
    corner(u0, h);
    s << "\"/>\n";
  } else {
    s << "<line class=\"wall\" x1=\"" << u0 * c << "\" y1=\"" << u0 * sn << "\" x2=\"" << u1 * c << "\" y2=\"" << u1 * sn
      << "\" stroke=\"" << kWallColour << "\"" << hairline << "/>\n";
  }
}

void wall_rect(std::ostream& s, const porosity::WallRect& w, Hairline hairline) {
  const double s0 = w.s_min * 1e3, s1 = w.s_max * 1e3, z0 = w.z_min * 1e3, z1 = w.z_max * 1e3;
  if (s1 > s0 && z1 > z0)
    s << "<rect class=\"wall\" x=\"" << s0 << "\" y=\"" << z0 << "\" width=\"" << s1 - s0 << "\" height=\"" << z1 - z0
      << "\" fill=\"" << kWallColour << "\"/>\n";
  else
    s << "<line class=\"wall\" x1=\"" << s0 << "\" y1=\"" << z0 << "\" x2=\"" << s1 << "\" y2=\"" << z1 << "\" stroke=\""
      << kWallColour << "\"" << hairline << "/>\n";
}

// Text with a white halo, readable over discs and walls.
void label(std::ostream& s, double x, double y, double size, const std::string& text, const char* anchor = "middle") {
  s << "<text x=\"" << x << "\" y=\"" << y << "\" font-size=\"" << size << "\" text-anchor=\"" << anchor
    << "\" stroke=\"white\" stroke-width=\"3\" paint-order=\"stroke\">" << svg_escape(text) << "</text>\n";
}

// A dashed black line over a white one, visible over discs and walls alike.
void dashed(std::ostream& s, double x1, double y1, double x2, double y2) {
  const auto ends = [&] { s << " x1=\"" << x1 << "\" y1=\"" << y1 << "\" x2=\"" << x2 << "\" y2=\"" << y2 << "\""; };
  s << "<line";
  ends();
  s << " stroke=\"white\" stroke-width=\"3\"/><line class=\"plane\"";
  ends();
  s << " stroke=\"black\" stroke-width=\"1.5\" stroke-dasharray=\"6 4\"/>\n";
}

std::string porosity_text(double p) { return std::isfinite(p) ? number_text(p, 3) : "-"; }

void horizontal_panel(std::ostream& s, const SliceFigure& f, const Layout& l) {
  const porosity::HorizontalSection& h = f.horizontal;
  s << "<text x=\"" << l.hx << "\" y=\"" << kTop - 12 << "\" text-anchor=\"middle\" font-size=\"13\">"
    << svg_escape("horizontal section at z = " + mm_text(h.z) + (f.height_note.empty() ? "" : " (" + f.height_note + ")") +
                  ", porosity " + porosity_text(h.porosity) + " in the plane")
    << "</text>\n";
  s << "<g id=\"horizontal\" transform=\"translate(" << l.hx << ' ' << l.hy << ") scale(" << l.scale << ' ' << -l.scale
    << ")\">\n";
  for (const porosity::SectionDisc& d : h.discs) disc(s, d);
  for (const porosity::WallRing& w : h.rings) ring(s, w, Hairline{1.2 / l.scale});
  for (const porosity::WallStrip& p : h.plates) plate(s, p, Hairline{1.2 / l.scale});
  s << "</g>\n";
  // The vertical plane's trace; the dot marks its end drawn on the right of the vertical panel.
  const double c = std::cos(f.vertical.angle), sn = std::sin(f.vertical.angle), e = l.edge * l.scale;
  dashed(s, l.hx - e * c, l.hy + e * sn, l.hx + e * c, l.hy - e * sn);
  s << "<circle cx=\"" << l.hx + e * c << "\" cy=\"" << l.hy - e * sn << "\" r=\"3.5\" fill=\"black\"/>\n";
  // Each label as large as its cell's width allows, 7 to 14 px.
  s << "<g class=\"cell-porosity\" font-weight=\"bold\">\n";
  for (const porosity::CellCut& cut : h.cells) {
    const double size = std::clamp(0.3 * cut.label_room * 1e3 * l.scale, 7.0, 14.0);
    label(s, l.hx + cut.label_x * 1e3 * l.scale, l.hy - cut.label_y * 1e3 * l.scale + 0.35 * size, size,
          porosity_text(cut.porosity));
  }
  s << "</g>\n";
}

void vertical_panel(std::ostream& s, const SliceFigure& f, const Layout& l) {
  const porosity::VerticalSection& v = f.vertical;
  const double degrees = v.angle * 180 / M_PI;
  s << "<text x=\"" << l.vx << "\" y=\"" << kTop - 12 << "\" text-anchor=\"middle\" font-size=\"13\">"
    << svg_escape("vertical section through the axis at " + number_text(degrees, 4) + " deg from +x") << "</text>\n";
  s << "<clipPath id=\"vertical-view\"><rect x=\"" << -l.edge << "\" y=\"" << -0.02 * l.edge << "\" width=\"" << 2 * l.edge
    << "\" height=\"" << l.view_top + 0.02 * l.edge << "\"/></clipPath>\n";
  s << "<g id=\"vertical\" transform=\"translate(" << l.vx << ' ' << l.vy << ") scale(" << l.scale << ' ' << -l.scale
    << ")\">\n<g clip-path=\"url(#vertical-view)\">\n";
  for (const porosity::SectionDisc& d : v.discs) disc(s, d);
  for (const porosity::WallRect& w : v.walls) wall_rect(s, w, Hairline{1.2 / l.scale});
  s << "</g>\n</g>\n";
  const double y = l.vy - f.horizontal.z * 1e3 * l.scale, half = l.panel / 2;
  dashed(s, l.vx - half, y, l.vx + half, y);
  s << "<g font-weight=\"bold\">\n";
  label(s, l.vx - half + 6, y - 6, 13, "z = " + mm_text(f.horizontal.z), "start");
  s << "</g>\n";
}

// Scale bar under the horizontal panel: a round length near a fifth of the panel.
void scale_bar(std::ostream& s, const Layout& l) {
  const double length = tick_step(l.edge), x0 = kMargin, y = l.below, x1 = x0 + length * l.scale;
  s << "<path d=\"M" << x0 << ' ' << y - 5 << " V" << y << " H" << x1 << " V" << y - 5
    << "\" fill=\"none\" stroke=\"black\" stroke-width=\"1.5\"/>\n";
  s << "<text x=\"" << x1 + 8 << "\" y=\"" << y << "\">" << number_text(length, 4) << " mm</text>\n";
}

// Legend rows: a swatch per size class (with its disc count in the horizontal section), the walls,
// the dashed planes and what the numbers are.
double legend(std::ostream& s, const SliceFigure& f, const Layout& l) {
  std::vector<std::size_t> counts(std::max<std::size_t>(1, f.class_diameters.size()), 0);
  for (const porosity::SectionDisc& d : f.horizontal.discs)
    if (d.size_class < counts.size()) ++counts[d.size_class];
  double y = l.below + 2 * kRow;
  const double x = kMargin;
  auto swatch = [&](const char* colour, const std::string& text) {
    s << "<rect x=\"" << x << "\" y=\"" << y - 10 << "\" width=\"14\" height=\"14\" fill=\"" << colour << "\"/>";
    s << "<text x=\"" << x + 22 << "\" y=\"" << y + 1 << "\">" << svg_escape(text) << "</text>\n";
    y += kRow;
  };
  for (std::size_t k = 0; k < f.class_diameters.size(); ++k)
    swatch(series_colour(k), "spheres of d = " + mm_text(f.class_diameters[k]) + " (" + std::to_string(counts[k]) +
                                 " discs in the horizontal section)");
  swatch(kWallColour, "wall material, to scale (a hairline: a wall of no thickness)");
  dashed(s, x, y - 3, x + 14, y - 3);
  s << "<text x=\"" << x + 22 << "\" y=\"" << y + 1
    << "\">the other section's plane (dot: the vertical section's right-hand end)</text>\n";
  y += kRow;
  s << "<text x=\"" << x << "\" y=\"" << y + 1
    << "\">numbers: porosity of each cell in the horizontal plane (void area over the cell's free area)</text>\n";
  return y + kRow;
}

}  // namespace

SliceFigure slice_figure(const Packing& packing, const Scene& scene, double z, double angle,
                         const std::string& height_note) {
  SliceFigure f;
  f.scene_name = scene.name;
  for (const SizeClass& c : scene.sizes.classes) f.class_diameters.push_back(c.diameter);
  f.horizontal = porosity::horizontal_section(packing, scene, z);
  f.vertical = porosity::vertical_section(packing, scene, angle);
  f.height_note = height_note;
  return f;
}

std::string slice_svg(const SliceFigure& f) {
  const Layout l = lay_out(f);
  std::ostringstream body;
  body << "<text x=\"" << kMargin << "\" y=\"28\" font-size=\"16\">"
       << svg_escape("Cross-sections of the bed: " + f.scene_name) << "</text>\n";
  horizontal_panel(body, f, l);
  vertical_panel(body, f, l);
  scale_bar(body, l);
  const double height = legend(body, f, l) + kMargin;
  const double width = std::max(2 * kMargin + 2 * l.panel + kGap, 640.0);
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << body.str() << "</svg>\n";
  return s.str();
}

}  // namespace packbed
