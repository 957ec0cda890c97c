// The scene plan against closed forms: free area, expected bed height, the sizes each cell admits, and
// resolve()'s checks that need it (a bed above the container top, sizes no cell holds).
#include <catch2/catch.hpp>
#include <cmath>

#include "core/input_error.hpp"
#include "core/presets.hpp"
#include "geometry/scene_plan.hpp"
#include "packers/resolve/scene_resolution.hpp"
#include "geometry_fixtures.hpp"

using namespace packbed;

TEST_CASE("scene plan: free area and expected bed height in closed form", "[unit]") {
  // Volume-less walls take no area.
  const Scene bare = test::resolved_scene(0.12, 3, 0.0, 8, 0.0);
  const ScenePlan a = plan_scene(bare);
  CHECK(a.outer_face == 0.06);
  CHECK(a.free_area == Approx(M_PI * 0.06 * 0.06).epsilon(1e-14));
  const double v = M_PI / 6 * 0.003 * 0.003 * 0.003;  // one 3 mm sphere
  CHECK(a.expected_bed_height ==
        Approx(static_cast<double>(*bare.amount.count) * v / (a.free_area * kExpectedPackingFraction)).epsilon(1e-14));
  // Thick tubes: the outer face moves in by t/2 and each tube takes 2 pi r t.
  const Scene tubes = test::resolved_scene(0.12, 3, 1e-3, 0, 0.0);
  const ScenePlan b = plan_scene(tubes);
  const double face = 0.06 - 0.5e-3;
  double area = M_PI * face * face;
  for (double r : tubes.inserts.radii) area -= 2 * M_PI * r * 1e-3;
  CHECK(b.outer_face == face);
  CHECK(b.free_area == Approx(area).epsilon(1e-14));
  // Thick plates without tubes: the plan takes the exact figure from the cells; the rectangles
  // m t (R - inner) overstate the plates by their ends beyond the outer wall's arc (2e-6 of the area).
  const Scene plates = test::resolved_scene(0.12, 0, 0.0, 4, 2e-3, 0.01);
  double cells = 0;
  for (const CellPlan& c : plan_scene(plates).cells) cells += c.cell.area;
  CHECK(plan_scene(plates).free_area == Approx(cells).epsilon(1e-14));
  CHECK(plan_scene(plates).free_area == Approx(M_PI * 0.06 * 0.06 - 4 * 2e-3 * (0.06 - 0.01)).epsilon(1e-5));
  CHECK(plan_scene(plates).free_area > M_PI * 0.06 * 0.06 - 4 * 2e-3 * (0.06 - 0.01));
  // A fill height caps the expected bed when the count reaches beyond it.
  Scene filled = bare;
  REQUIRE(a.expected_bed_height > 1e-4);
  filled.amount.fill_height = 1e-4;
  CHECK(plan_scene(filled).expected_bed_height == 1e-4);
}

TEST_CASE("scene plan: which cells admit which sizes", "[unit]") {
  // System g with 16 plates: the innermost wedges admit only the smaller sizes (issue 11's design).
  const Scene g = resolve(preset_scene("g", 3, 16));
  const ScenePlan plan = plan_scene(g);
  REQUIRE(plan.cells.size() == 64);
  const std::size_t all = g.sizes.classes.size();
  for (const CellPlan& c : plan.cells) {
    for (std::size_t k : c.classes) CHECK(g.sizes.classes[k].diameter / 2 <= c.cell.max_radius * (1 + 1e-12));
    if (c.cell.annulus == 0) CHECK(c.classes.size() < all);
    else CHECK(c.classes.size() == all);
  }
  CHECK(partly_admitting_cells(g, plan).size() == 16);
  bool warned = false;
  for (const Note& w : g.warnings) warned |= w.text.find("admit only part of the size distribution") != std::string::npos;
  CHECK(warned);
}

TEST_CASE("resolve refuses a bed expected above the container top", "[unit]") {
  Scene s = preset_scene("b", 3);
  s.amount.count = 80000;  // about 0.17 m at packing fraction 0.55 in a 0.15 m container
  try {
    resolve(s);
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK(e.key() == "particles.count");
  }
  s.amount.count = 60000;  // about 0.13 m: fits
  CHECK(plan_scene(resolve(s)).expected_bed_height < s.container.height);
}

TEST_CASE("the automatic DEM rain slab sits 5 to 15 largest diameters above the expected bed", "[unit]") {
  const Scene s = resolve(preset_scene("b", 3));
  const double d_max = 0.0035, bed = plan_scene(s).expected_bed_height;
  CHECK(s.dem.insertion_z_min == Approx(bed + 5 * d_max).epsilon(1e-15));
  CHECK(s.dem.insertion_z_max == Approx(bed + 15 * d_max).epsilon(1e-15));
  CHECK(s.dem.skin == 0.25 * 0.0025);
}
