// Plane sections against methods that never compute a disc: Monte Carlo points in the plane tested
// against the spheres themselves (3-D distance) and located by the cell index; and hand-placed spheres.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "core/rng.hpp"
#include "porosity/cell_index.hpp"
#include "porosity/plane_section.hpp"
#include "porosity_fixtures.hpp"

using namespace packbed;
using namespace packbed::porosity;

namespace {

double disc_area_sum(const std::vector<SectionDisc>& discs) {
  double sum = 0.0;
  for (const SectionDisc& d : discs) sum += M_PI * d.radius * d.radius;
  return sum;
}

// Whether the point lies in some sphere of the packing.
bool in_a_sphere(const Packing& p, const Vec3& x) {
  for (Eigen::Index i = 0; i < p.radii.size(); ++i)
    if ((p.centres.col(i) - x).squaredNorm() < p.radii[i] * p.radii[i]) return true;
  return false;
}

}  // namespace

TEST_CASE("horizontal section: disc areas and cell porosities match Monte Carlo points in the plane", "[unit]") {
  // One thick tube and four thick plates; spheres kept clear of every wall, so no disc reaches wall
  // material and the discs' areas are the plane's solid area.
  const Scene s = porosity_fixtures::scene_with(0.04, 1, 1e-3, 4, 1e-3, 0.0, 0.03);
  const double r = 1e-3, z = 0.0137;
  const Packing p = porosity_fixtures::rsa_packing(s, r, 0.03, 2500, 11);
  const HorizontalSection h = horizontal_section(p, s, z);
  REQUIRE(h.discs.size() > 50);
  CHECK(disc_area_sum(h.discs) == Approx(h.solid_area).epsilon(1e-9));

  const CellIndex index(region_cells(s));
  REQUIRE(h.cells.size() == index.cells().size());
  std::vector<double> free(h.cells.size(), 0.0), solid(h.cells.size(), 0.0);
  Rng rng(3);
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    double x, y;
    rng.in_disk(h.outer_face, x, y);
    const int cell = index.locate(x, y);
    if (cell < 0) continue;
    free[static_cast<std::size_t>(cell)] += 1;
    solid[static_cast<std::size_t>(cell)] += in_a_sphere(p, Vec3(x, y, z));
  }
  double free_all = 0.0, solid_all = 0.0;
  for (std::size_t c = 0; c < h.cells.size(); ++c) {
    INFO(index.cells()[c].name);
    const double mc = 1.0 - solid[c] / free[c];
    const double se = std::sqrt(mc * (1 - mc) / free[c]);
    CHECK(std::fabs(h.cells[c].porosity - mc) < 4 * se);
    CHECK(h.cells[c].porosity < 0.95);  // the plane cuts spheres in every cell
    free_all += free[c];
    solid_all += solid[c];
  }
  const double mc = 1.0 - solid_all / free_all, se = std::sqrt(mc * (1 - mc) / free_all);
  CHECK(std::fabs(h.porosity - mc) < 4 * se);
  // The free area itself, by the same points: the cells tile the free cross-section.
  CHECK(free_all / n * M_PI * h.outer_face * h.outer_face == Approx(h.free_area).epsilon(0.01));
}

TEST_CASE("vertical section: disc areas match Monte Carlo points in the plane", "[unit]") {
  const Scene s = porosity_fixtures::scene_with(0.04, 1, 1e-3, 0, 0.0, 0.0, 0.03);
  const double r = 1e-3;
  const Packing p = porosity_fixtures::rsa_packing(s, r, 0.03, 2500, 12);
  const double angle = 0.3;
  const VerticalSection v = vertical_section(p, s, angle);
  REQUIRE(v.discs.size() > 20);
  // The spheres do not overlap, so the discs do not either and their areas add up.
  Rng rng(4);
  const int n = 200000;
  int inside = 0;
  for (int k = 0; k < n; ++k) {
    const double sv = rng.uniform(-v.outer_face, v.outer_face), zv = rng.uniform(0.0, 0.03);
    inside += in_a_sphere(p, Vec3(sv * std::cos(angle), sv * std::sin(angle), zv));
  }
  const double box = 2 * v.outer_face * 0.03, f = static_cast<double>(inside) / n;
  CHECK(disc_area_sum(v.discs) / box == Approx(f).margin(4 * std::sqrt(f * (1 - f) / n)));
}

TEST_CASE("plane sections of hand-placed spheres: radii, positions, size classes", "[unit]") {
  Scene s = porosity_fixtures::scene_with(0.04, 0, 0.0, 0, 0.0);
  s.sizes.classes = {{2e-3, 0.5}, {3e-3, 0.5}};
  Packing p;
  p.centres.resize(3, 2);
  p.centres.col(0) = Vec3(0.005, 0.002, 0.010);
  p.centres.col(1) = Vec3(-0.006, 0.0, 0.012);
  p.radii.resize(2);
  p.radii << 1e-3, 1.49e-3;  // the second is nearest the 3 mm class
  const HorizontalSection h = horizontal_section(p, s, 0.0094);
  REQUIRE(h.discs.size() == 1);  // the second sphere spans 10.51 .. 13.49 mm
  CHECK(h.discs[0].radius == Approx(0.8e-3));
  CHECK(h.discs[0].u == 0.005);
  CHECK(h.discs[0].size_class == 0);
  const HorizontalSection h2 = horizontal_section(p, s, 0.0108);
  REQUIRE(h2.discs.size() == 2);
  CHECK(h2.discs[1].size_class == 1);
  CHECK(h2.porosity == Approx(1.0 - disc_area_sum(h2.discs) / (M_PI * 0.02 * 0.02)));
  // The plane y = 0 meets the first sphere 2 mm off its centre (misses) and the second through it.
  const VerticalSection v = vertical_section(p, s, 0.0);
  REQUIRE(v.discs.size() == 1);
  CHECK(v.discs[0].sphere == 1);
  CHECK(v.discs[0].u == Approx(-0.006));
  CHECK(v.discs[0].v == 0.012);
  CHECK(v.discs[0].radius == 1.49e-3);
  // Turned to the first sphere's centre, the plane cuts it through the middle at s = |(x, y)|.
  const VerticalSection v1 = vertical_section(p, s, std::atan2(0.002, 0.005));
  REQUIRE(v1.discs.size() == 1);
  CHECK(v1.discs[0].u == Approx(std::hypot(0.005, 0.002)));
  CHECK(v1.discs[0].radius == Approx(1e-3));
}

TEST_CASE("plane sections: walls to scale, plates only where the plane meets them", "[unit]") {
  const Scene s = porosity_fixtures::scene_with(0.04, 1, 1e-3, 4, 2e-3, 0.0, 0.03);
  const Packing none = porosity_fixtures::packing_of({}, 1e-3);
  const HorizontalSection h = horizontal_section(none, s, 0.01);
  REQUIRE(h.rings.size() == 2);  // outer wall, tube
  CHECK(h.rings[0].r_inner == Approx(0.0195));  // face at D/2 - t/2, as thick as the tube
  CHECK(h.rings[0].r_outer == Approx(0.0205));
  CHECK(h.rings[1].r_outer - h.rings[1].r_inner == Approx(1e-3));
  REQUIRE(h.plates.size() == 4);
  CHECK(h.plates[1].half_thickness == 1e-3);
  CHECK(h.porosity == 1.0);
  CHECK(horizontal_section(none, s, 0.031).plates.empty());  // above the plates' top

  // Through plate 0 face-on: plates 0 and 2 lie in the plane, from the axis to the face.
  const VerticalSection on = vertical_section(none, s, 0.0);
  int in_plane = 0;
  for (const WallRect& w : on.walls)
    if (w.z_max == 0.03 && std::fabs(w.s_max - w.s_min - 0.0195) < 1e-12) ++in_plane;
  CHECK(in_plane == 2);
  // The default plane runs between the plates and meets them only at the axis.
  CHECK(default_section_angle(s) == Approx(M_PI / 4));
  const VerticalSection between = vertical_section(none, s, default_section_angle(s));
  int at_axis = 0;
  for (const WallRect& w : between.walls)
    if (w.z_max > 0 && w.s_min <= 0 && w.s_max >= 0) {
      ++at_axis;
      CHECK(w.s_max - w.s_min == Approx(1e-3 * std::sqrt(2.0)));  // the half-thickness over sin 45 degrees
    }
  CHECK(at_axis == 4);
  CHECK(default_section_angle(porosity_fixtures::scene_with(0.04, 0, 0, 3, 1e-3)) == Approx(M_PI / 6));
}
