// slice.svg measured as drawn: the circles of the horizontal panel, read back from the file, against
// the plane's solid fraction by Monte Carlo points tested against the spheres themselves, and against
// the exact per-cell cut areas of the porosity layer; the labels are the cells' porosities.
#include <catch2/catch.hpp>

#include <cmath>
#include <regex>
#include <string>
#include <vector>

#include "core/number_text.hpp"
#include "core/rng.hpp"
#include "porosity/cell_index.hpp"
#include "report/slice_svg.hpp"
#include "report/svg_plot.hpp"
#include "tests/porosity/porosity_fixtures.hpp"

using namespace packbed;

namespace {

// The text of the element <g id="ID" ...> up to the first closing tag of a group after it (the panels'
// groups hold no nested group before their circles end).
std::string group(const std::string& svg, const std::string& id) {
  const std::size_t start = svg.find("<g id=\"" + id + "\"");
  REQUIRE(start != std::string::npos);
  return svg.substr(start, svg.find("</g>", start) - start);
}

struct Drawn {
  int circles = 0;
  double area_mm2 = 0.0;
};

Drawn drawn_discs(const std::string& text) {
  static const std::regex circle("<circle class=\"disc\" cx=\"[-0-9.e]+\" cy=\"[-0-9.e]+\" r=\"([-0-9.e]+)\"");
  Drawn d;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), circle); it != std::sregex_iterator(); ++it) {
    const double r = std::stod((*it)[1]);
    ++d.circles;
    d.area_mm2 += M_PI * r * r;
  }
  return d;
}

std::vector<std::string> cell_labels(const std::string& svg) {
  const std::size_t start = svg.find("<g class=\"cell-porosity\"");
  REQUIRE(start != std::string::npos);
  const std::string text = svg.substr(start, svg.find("</g>", start) - start);
  static const std::regex label("<text [^>]*>([^<]*)</text>");
  std::vector<std::string> labels;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), label); it != std::sregex_iterator(); ++it)
    labels.push_back((*it)[1]);
  return labels;
}

}  // namespace

TEST_CASE("slice.svg: the drawn discs add up to the plane's solid fraction", "[unit]") {
  // Spheres clear of the walls (a thick tube, three thick plates): no disc reaches wall material.
  const Scene s = porosity_fixtures::scene_with(0.04, 1, 1e-3, 3, 1e-3, 0.0, 0.03);
  const double r = 1e-3, z = 0.0151;
  const Packing p = porosity_fixtures::rsa_packing(s, r, 0.03, 2500, 21);
  const SliceFigure f = slice_figure(p, s, z, 0.4, "test");
  const std::string svg = slice_svg(f);

  const Drawn h = drawn_discs(group(svg, "horizontal"));
  REQUIRE(h.circles > 50);
  CHECK(h.circles == static_cast<int>(f.horizontal.discs.size()));
  // The exact cut areas inside the cells (porosity/cross_section) of the discs the data holds.
  CHECK(h.area_mm2 * 1e-6 == Approx(f.horizontal.solid_area).epsilon(1e-5));

  // Monte Carlo in the plane: free points (located by the cell index) inside some sphere.
  const porosity::CellIndex index(region_cells(s));
  Rng rng(8);
  int free = 0, solid = 0;
  for (int k = 0; k < 200000; ++k) {
    double x, y;
    rng.in_disk(f.horizontal.outer_face, x, y);
    if (index.locate(x, y) < 0) continue;
    ++free;
    for (Eigen::Index i = 0; i < p.radii.size(); ++i)
      if ((p.centres.col(i) - Vec3(x, y, z)).squaredNorm() < r * r) {
        ++solid;
        break;
      }
  }
  const double fraction = static_cast<double>(solid) / free, se = std::sqrt(fraction * (1 - fraction) / free);
  CHECK(h.area_mm2 * 1e-6 / f.horizontal.free_area == Approx(fraction).margin(4 * se));

  // One label per cell, its porosity in the plane.
  const std::vector<std::string> labels = cell_labels(svg);
  REQUIRE(labels.size() == f.horizontal.cells.size());
  for (std::size_t c = 0; c < labels.size(); ++c) CHECK(labels[c] == number_text(f.horizontal.cells[c].porosity, 3));

  const Drawn v = drawn_discs(group(svg, "vertical"));
  CHECK(v.circles == static_cast<int>(f.vertical.discs.size()));
  CHECK(v.circles > 10);
  CHECK(svg.find("z = 15.1 mm (test)") != std::string::npos);  // the title says the height
}

TEST_CASE("slice.svg: walls to scale, one colour per size class, same bytes for the same input", "[unit]") {
  Scene s = porosity_fixtures::scene_with(0.04, 1, 1e-3, 2, 0.0, 0.0, 0.03);
  s.sizes.classes = {{2e-3, 0.5}, {3e-3, 0.5}};
  const Packing p = porosity_fixtures::packing_of({Vec3(0.012, 0.001, 0.010), Vec3(-0.014, 0.0, 0.0101)}, 1e-3);
  const SliceFigure f = slice_figure(p, s, 0.010, 0.0, "");
  const std::string svg = slice_svg(f);
  const std::string h = group(svg, "horizontal");
  // The tube 1 mm thick is a 1 mm wide stroke; the outer wall as thick; the volume-less plates hairlines.
  CHECK(h.find("stroke-width=\"1\"/>") != std::string::npos);
  int hairlines = 0;
  for (std::size_t at = h.find("<line class=\"wall\""); at != std::string::npos; at = h.find("<line class=\"wall\"", at + 1))
    ++hairlines;
  CHECK(hairlines == 2);
  // Both spheres have radius 1 mm: the 2 mm class's colour, nothing in the 3 mm class's.
  CHECK(h.find(series_colour(0)) != std::string::npos);
  CHECK(h.find(series_colour(1)) == std::string::npos);
  CHECK(svg.find("spheres of d = 3 mm (0 discs") != std::string::npos);
  CHECK(slice_svg(slice_figure(p, s, 0.010, 0.0, "")) == svg);
}
