// Region cells: exact areas against hand formulas and Monte Carlo, the partition of the free
// cross-section, cell counts, and the largest admitted radius against hand cases and brute force.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "geometry/region_cells.hpp"
#include "geometry/wall_set.hpp"
#include "tests/geometry/geometry_fixtures.hpp"

using namespace packbed;
using test::resolved_scene;

namespace {

double total_area(const std::vector<RegionCell>& cells) {
  double a = 0;
  for (const RegionCell& c : cells) a += c.area;
  return a;
}

// Area of one plate {u >= inner, |v| <= h} inside the disk of radius rho0, integrated across the
// plate (over v), the other way round from the library's integral over the radius.
double plate_area_in_disk(double rho0, double inner, double h) {
  if (rho0 <= inner) return 0;
  const double vmax = std::min(h, std::sqrt(rho0 * rho0 - inner * inner));
  const double chord = vmax * std::sqrt(rho0 * rho0 - vmax * vmax) + rho0 * rho0 * std::asin(vmax / rho0);
  return chord - 2 * inner * vmax;  // 2 * integral_0^vmax (sqrt(rho0^2 - v^2) - inner) dv
}

// Wall cross-section inside the outer face for scenes whose plates overlap one another only in the
// central square of four plates from the axis (m = 4, inner 0), or not at all.
double wall_area_by_hand(const Scene& s) {
  const double t = s.inserts.thickness, h = s.plates.thickness / 2, face = outer_face_radius(s);
  double area = 0;
  for (double r : s.inserts.radii) area += 2 * M_PI * r * t;
  std::vector<double> bounds = {0.0};
  for (double r : s.inserts.radii) {
    bounds.push_back(r - t / 2);
    bounds.push_back(r + t / 2);
  }
  bounds.push_back(face);
  for (std::size_t k = 0; k + 1 < bounds.size(); k += 2)
    area += s.plates.count * (plate_area_in_disk(bounds[k + 1], s.plates.inner_radius, h) -
                              plate_area_in_disk(bounds[k], s.plates.inner_radius, h));
  if (s.plates.count == 4 && s.plates.inner_radius == 0) area -= 4 * h * h;
  return area;
}

}  // namespace

TEST_CASE("region cells: areas sum to the container minus the walls", "[unit]") {
  const double D = 0.12;
  struct Case {
    const char* what;
    Scene scene;
  };
  const Case cases[] = {
      {"volume-less tubes and plates", resolved_scene(D, 3, 0.0, 8, 0.0)},
      {"thick tubes", resolved_scene(D, 3, 0.001, 0, 0.0)},
      {"thick tubes, one volume-less plate", resolved_scene(D, 2, 0.001, 1, 0.0)},
      {"four thick plates from the axis", resolved_scene(D, 0, 0.0, 4, 0.002)},
      {"thick tubes and four thick plates", resolved_scene(D, 3, 0.001, 4, 0.001)},
      {"thick tubes and 8 thick plates off the axis", resolved_scene(D, 2, 0.001, 8, 0.001, 0.005)},
      {"8 thick plates starting inside the first tube", resolved_scene(D, 1, 0.0, 8, 0.002, 0.012)},
      {"thick plates starting beyond the first tube", resolved_scene(D, 3, 0.001, 3, 0.002, 0.012)},
      {"two thick plates", resolved_scene(D, 1, 0.001, 2, 0.003)},
  };
  for (const Case& c : cases) {
    INFO(c.what);
    const std::vector<RegionCell> cells = region_cells(c.scene);
    const double face = outer_face_radius(c.scene);
    const double expected = M_PI * face * face - wall_area_by_hand(c.scene);
    CHECK(std::abs(total_area(cells) - expected) < 1e-12 * face * face);
    for (const RegionCell& cell : cells) CHECK(cell.area > 0);
  }
}

TEST_CASE("region cells: outer face with thick tubes is at D/2 - t/2, every gap D/(2n+1) - t", "[unit]") {
  const Scene s = resolved_scene(0.12, 3, 0.001, 0, 0.0);
  const std::vector<RegionCell> cells = region_cells(s);
  REQUIRE(cells.size() == 4);
  CHECK(std::abs(cells.back().r_max - (0.06 - 0.0005)) < 1e-15);
  CHECK(std::abs(2 * cells[0].r_max - (0.12 / 7 - 0.001)) < 1e-15);
  for (std::size_t k = 1; k < cells.size(); ++k)
    CHECK(std::abs(cells[k].r_max - cells[k].r_min - (0.12 / 7 - 0.001)) < 1e-15);
}

TEST_CASE("region cells: count is (n+1) max(1, m) with plates from the axis", "[unit]") {
  for (int n : {0, 1, 3, 7})
    for (int m : {0, 1, 2, 4, 16}) {
      const std::vector<RegionCell> cells = region_cells(resolved_scene(0.12, n, 0.0, m, 0.0));
      CHECK(cells.size() == static_cast<std::size_t>((n + 1) * std::max(1, m)));
    }
  // Plates starting beyond the first tube leave the innermost disk whole.
  const std::vector<RegionCell> cells = region_cells(resolved_scene(0.12, 3, 0.0, 4, 0.0, 0.01));
  CHECK(cells.size() == 1 + 3 * 4);
  CHECK(cells[0].name == "annulus 1");
  CHECK(cells[1].name == "annulus 2 / sector 1");
  CHECK(cells.back().name == "annulus 4 / sector 4");
}

TEST_CASE("region cells: largest admitted radius, hand cases", "[unit]") {
  const double D = 0.12, t = 0.001;
  {  // annuli between thick tubes: half the radial width; the innermost disk: its radius
    const std::vector<RegionCell> cells = region_cells(resolved_scene(D, 3, t, 0, 0.0));
    CHECK(std::abs(cells[0].max_radius - (D / 14 - t / 2)) < 1e-15);
    for (std::size_t k = 1; k < cells.size(); ++k) CHECK(std::abs(cells[k].max_radius - (D / 7 - t) / 2) < 1e-15);
  }
  const double alpha = M_PI / 16, s = std::sin(alpha);
  {  // 16 volume-less plates from the axis: wedge near the axis and the next annular sector
    const std::vector<RegionCell> cells = region_cells(resolved_scene(D, 3, 0.0, 16, 0.0));
    const double b0 = D / 14, b1 = 3 * D / 14;
    CHECK(std::abs(cells[0].max_radius - b0 * s / (1 + s)) < 1e-15);
    CHECK(std::abs(cells[16].max_radius - b1 * s / (1 + s)) < 1e-15);  // tube inside not binding
    CHECK(inaccessible_cells(cells, 0.0015).size() == 16);
    CHECK(inaccessible_cells(cells, 0.0015).front() == "annulus 1 / sector 1");
    CHECK(inaccessible_cells(cells, 0.0013).empty());
  }
  {  // 16 plates 1 mm thick: touching the outer tube and both plate faces, r = (b sin a - h) / (1 + sin a)
    const double h = 0.0005, b0 = D / 14;
    const std::vector<RegionCell> cells = region_cells(resolved_scene(D, 3, 0.0, 16, 2 * h));
    CHECK(std::abs(cells[5].max_radius - (b0 * s - h) / (1 + s)) < 1e-15);
  }
  {  // one plate from the axis in a disk of radius b: best on the far side, r = b / 2
    const std::vector<RegionCell> cells = region_cells(resolved_scene(D, 0, 0.0, 1, 0.002));
    CHECK(std::abs(cells[0].max_radius - D / 4) < 1e-15);
  }
}

namespace {

// Monte Carlo area of a cell through `contains`, sampling its bounding annular sector.
void check_area_by_monte_carlo(const RegionCell& c, Rng& rng, int n) {
  const double width = c.split ? c.theta_max - c.theta_min : 2 * M_PI;
  const double box = width / 2 * (c.r_max * c.r_max - c.r_min * c.r_min);
  int hits = 0;
  for (int k = 0; k < n; ++k) {
    const double rho = std::sqrt(rng.uniform(c.r_min * c.r_min, c.r_max * c.r_max));
    const double phi = c.theta_min + width * rng.uniform();
    hits += contains(c, rho * std::cos(phi), rho * std::sin(phi));
  }
  const double p = static_cast<double>(hits) / n, sigma = box * std::sqrt(p * (1 - p) / n);
  INFO(c.name << ": exact " << c.area << ", Monte Carlo " << box * p << " +- " << sigma);
  CHECK(std::abs(box * p - c.area) <= 4 * sigma + 1e-12 * box);
}

}  // namespace

TEST_CASE("region cells: area of each cell vs Monte Carlo through contains (4 sigma)", "[unit]") {
  Rng rng(21);
  const Scene scenes[] = {resolved_scene(0.12, 3, 0.001, 16, 0.001), resolved_scene(0.12, 2, 0.0, 5, 0.004, 0.003),
                          resolved_scene(0.12, 0, 0.0, 1, 0.004, 0.01), resolved_scene(0.12, 6, 0.001, 8, 0.002)};
  for (const Scene& s : scenes)
    for (const RegionCell& c : region_cells(s)) check_area_by_monte_carlo(c, rng, 20000);
}

namespace {

// Plates at unequal angles not starting at +x, one wedge wider than pi.
Scene uneven_plates() {
  Scene s = resolved_scene(0.12, 1, 0.002, 3, 0.004, 0.0);
  s.plates.angles = {0.4, 1.3, 2.9};
  return s;
}

}  // namespace

TEST_CASE("region cells: uneven plate angles (a wedge wider than pi)", "[unit]") {
  const Scene s = uneven_plates();
  const std::vector<RegionCell> cells = region_cells(s);
  REQUIRE(cells.size() == 6);
  CHECK(cells[2].theta_max - cells[2].theta_min == Approx(2 * M_PI - 2.5).epsilon(1e-15));
  const double face = outer_face_radius(s);
  // Three plates from the axis: their material inside the disk overlaps pairwise near the axis, so
  // compare with Monte Carlo over the wall solids (the partition test below) and per cell here.
  Rng rng(23);
  for (const RegionCell& c : cells) check_area_by_monte_carlo(c, rng, 40000);
  CHECK(total_area(cells) < M_PI * face * face);
}

TEST_CASE("region cells partition the free cross-section (cells vs wall solids)", "[unit]") {
  Rng rng(22);
  const Scene scenes[] = {uneven_plates(), resolved_scene(0.12, 3, 0.001, 16, 0.002), resolved_scene(0.12, 1, 0.002, 7, 0.003, 0.004),
                          resolved_scene(0.12, 6, 0.0, 3, 0.0), resolved_scene(0.12, 2, 0.001, 2, 0.003, 0.03)};
  for (const Scene& s : scenes) {
    const std::vector<RegionCell> cells = region_cells(s);
    const WallSet walls = build_walls(s);
    const int n = 40000;
    int free = 0;
    for (int k = 0; k < n; ++k) {
      double x, y;
      rng.in_disk(walls.radius, x, y);
      const Vec3 p(x, y, s.container.height / 2);
      bool in_wall = false;
      for (std::size_t w = 2; w < walls.walls.size(); ++w) in_wall = in_wall || test::inside_solid(walls.walls[w], p, 0);
      int owners = 0;
      for (std::size_t c = 0; c < cells.size(); ++c)
        if (contains(cells[c], x, y)) ++owners;
      INFO("point " << x << ", " << y << (in_wall ? " in a wall" : " free"));
      CHECK(owners == (in_wall ? 0 : 1));
      free += !in_wall;
    }
    const double disk = M_PI * walls.radius * walls.radius, p = static_cast<double>(free) / n;
    CHECK(std::abs(disk * p - total_area(cells)) <= 4 * disk * std::sqrt(p * (1 - p) / n) + 1e-12 * disk);
  }
}

TEST_CASE("region cells: max_radius vs brute-force search over centres in the cell", "[unit]") {
  const Scene scenes[] = {uneven_plates(), resolved_scene(0.12, 3, 0.001, 16, 0.001), resolved_scene(0.12, 1, 0.002, 5, 0.003, 0.004),
                          resolved_scene(0.12, 0, 0.0, 1, 0.004, 0.01), resolved_scene(0.12, 2, 0.0, 3, 0.002, 0.025),
                          resolved_scene(0.12, 6, 0.001, 2, 0.002),
                          // plates far off the axis: the best sphere touches their inner edge corners
                          resolved_scene(0.12, 0, 0.0, 3, 0.002, 0.025), resolved_scene(0.12, 1, 0.0, 4, 0.002, 0.015)};
  for (const Scene& s : scenes) {
    const WallSet walls = build_walls(s);
    const std::vector<RegionCell> cells = region_cells(s);
    for (std::size_t i = 0; i < cells.size(); i += (cells.size() > 20 ? 7 : 1)) {
      const RegionCell& c = cells[i];
      const double width = c.split ? c.theta_max - c.theta_min : 2 * M_PI;
      const int nr = 120, na = c.split ? 120 : 1;  // a whole annulus: one angle is enough
      double best = 0;
      for (int a = 0; a <= na; ++a)
        for (int r = 0; r <= nr; ++r) {
          const double rho = c.r_min + (c.r_max - c.r_min) * r / nr, phi = c.theta_min + width * a / na;
          const Vec3 x(rho * std::cos(phi), rho * std::sin(phi), s.container.height / 2);
          double clearance = 1e300;
          for (std::size_t w = 1; w < walls.walls.size(); ++w)  // not the floor: cells are columns
            clearance = std::min(clearance, signed_distance(walls.walls[w], x));
          best = std::max(best, clearance);
        }
      const double grid = std::hypot((c.r_max - c.r_min) / nr, c.split ? c.r_max * width / na : 0.0);
      INFO(c.name << ": max_radius " << c.max_radius << ", brute force " << best);
      CHECK(best <= c.max_radius + 1e-12);
      CHECK(best >= c.max_radius - grid);
    }
  }
}
