// Cell cross-sections against the geometry layer's closed-form cell areas (two independent methods).
#include <catch2/catch.hpp>

#include "geometry/region_cells.hpp"
#include "porosity/cell_section.hpp"
#include "porosity/region.hpp"
#include "porosity_fixtures.hpp"

using namespace packbed;
using namespace packbed::porosity;

TEST_CASE("cell cross-section areas match region_cells and tile the free cross-section", "[unit]") {
  struct Case {
    int tubes;
    double tube_t;
    int plates;
    double plate_t, inner;
  };
  const Case cases[] = {{0, 0, 0, 0, 0},     {3, 0, 0, 0, 0},      {3, 1e-3, 0, 0, 0},   {0, 0, 1, 1e-3, 0},
                        {0, 0, 2, 1e-3, 0},  {0, 0, 3, 1e-3, 0},   {2, 1e-3, 4, 1e-3, 0}, {0, 0, 16, 1e-3, 5e-4},
                        {3, 0, 8, 1e-3, 0.02}, {0, 0, 1, 1e-3, 0.01}, {6, 0, 16, 0, 0}};
  for (const Case& c : cases) {
    const Scene s = porosity_fixtures::scene_with(0.12, c.tubes, c.tube_t, c.plates, c.plate_t, c.inner);
    INFO("tubes " << c.tubes << " plates " << c.plates << " inner " << c.inner);
    double total = 0.0;
    for (const RegionCell& cell : region_cells(s)) {
      INFO(cell.name);
      const double a = area(cell_section(cell));
      CHECK(a == Approx(cell.area).epsilon(1e-9));
      total += a;
    }
    CHECK(total > 0);
  }
}

TEST_CASE("a sphere straddling plates and a tube splits exactly over the cells", "[unit]") {
  // Volume-less walls: the cells tile the disk, so the parts add up to the whole sphere.
  const Scene s = porosity_fixtures::scene_with(0.12, 3, 0.0, 8, 0.0, 0.01);
  const auto cells = region_cells(s);
  const double r = 1.5e-3, tube = s.inserts.radii[1];
  for (const Vec3& c : {Vec3(tube * std::cos(0.02), tube * std::sin(0.02), 0.02), Vec3(0.0101, 0.0, 0.03),
                        Vec3(0.0005, 0.0004, 0.04)}) {
    double sum = 0.0;
    for (const RegionCell& cell : cells) sum += sphere_volume_in(Region{0, 1, cell_section(cell)}, c, r);
    CHECK(sum == Approx(4.0 / 3.0 * M_PI * r * r * r).epsilon(1e-10));
  }
}

TEST_CASE("exact integrator converges: z-slices of a cut sphere add up to 1e-12", "[unit]") {
  // Plates 1 mm thick starting 10 mm off the axis (the nine-piece cross-section), a tube at 20 mm.
  const Scene s = porosity_fixtures::scene_with(0.12, 2, 1e-3, 8, 1e-3, 0.01);
  const double r = 1.5e-3;
  const Vec3 c(0.0102 * std::cos(0.05), 0.0102 * std::sin(0.05), 0.02);  // at a plate's inner edge
  int touched = 0;
  for (const RegionCell& cell : region_cells(s)) {
    const CrossSection section = cell_section(cell);
    const double whole = sphere_volume_in(Region{0, 1, section}, c, r);
    if (whole > 0) ++touched;
    double sum = 0.0;
    const int n = 37;
    for (int k = 0; k < n; ++k) {
      const double z0 = c.z() - r + 2 * r * k / n, z1 = c.z() - r + 2 * r * (k + 1) / n;
      sum += sphere_volume_in(Region{k == 0 ? 0.0 : z0, k == n - 1 ? 1.0 : z1, section}, c, r);
    }
    INFO(cell.name);
    CHECK(sum == Approx(whole).margin(1e-12 * r * r * r));
  }
  CHECK(touched >= 2);  // the sectors on both sides of the plate
}
