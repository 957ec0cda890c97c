// Small versions of the paper's systems a-g: no overlaps, every sphere admissible and at rest
// (three supports with "up" in their cone, or the floor/a flat top, or the rare documented
// two-support rest at the bottom of a groove or against a wall).
#include <catch2/catch.hpp>

#include "drop_fixtures.hpp"
#include "packers/drop/drop_packer.hpp"

using namespace packbed;
using namespace packbed::drop_test;

namespace {

void require_valid(const Scene& scene, const DropResult& res, std::int64_t expected) {
  const PackingCheck chk = check_packing(scene, res.packing);
  INFO("placed " << res.stats.placed << " redrops " << res.stats.redrops << " abandoned "
                 << res.stats.abandoned << " events " << res.stats.events << " max events "
                 << res.stats.max_events_one_sphere);
  INFO("rest three " << chk.rest_three << " flat " << chk.rest_flat << " two " << chk.rest_two
                     << " not resting " << chk.not_resting << " overlap " << chk.max_sphere_overlap
                     << " wall overlap " << chk.max_wall_overlap);
  CHECK(res.stats.placed + res.stats.abandoned == expected);
  CHECK(static_cast<std::int64_t>(res.packing.size()) == res.stats.placed);
  CHECK(chk.max_sphere_overlap <= 1e-9);
  CHECK(chk.max_wall_overlap <= 1e-9);
  CHECK(chk.inadmissible == 0);
  CHECK(chk.not_resting == 0);
  CHECK(chk.rest_two <= res.stats.placed / 100 + 1);  // the documented two-support rests are rare
  CHECK(res.stats.abandoned <= res.stats.placed / 1000 + 1);
  CHECK(res.stats.placed >= expected * 99 / 100);
}

}  // namespace

TEST_CASE("drop: system a, monodisperse, no inserts and 3 volume-less inserts", "[physics]") {
  {
    const Scene s = make_scene(0.03, 0.1, 0, 0, 0.0, 3e-3, 1500);
    require_valid(s, drop_pack(s, std::vector<double>(1500, 1.5e-3)), 1500);
  }
  {
    const Scene s = make_scene(0.05, 0.1, 3, 0, 0.0, 3e-3, 2500);
    require_valid(s, drop_pack(s, std::vector<double>(2500, 1.5e-3)), 2500);
  }
}

TEST_CASE("drop: systems b and c, polydisperse, 2 volume-less inserts", "[physics]") {
  // c differs from b only in wall friction, which rigid frictionless drop and roll ignores: the
  // two are packed with different seeds to widen the coverage.
  for (std::uint64_t seed : {11u, 12u}) {
    const Scene s = make_scene(0.045, 0.1, 2, 0, 0.0, 3e-3, 2000, seed);
    require_valid(s, drop_pack(s, polydisperse_radii(2000, seed)), 2000);
  }
}

TEST_CASE("drop: systems d and e, 1 mm thick inserts, mono- and polydisperse", "[physics]") {
  const Scene s = make_scene(0.045, 0.1, 2, 0, 1e-3, 3e-3, 2000, 21);
  require_valid(s, drop_pack(s, std::vector<double>(2000, 1.5e-3)), 2000);
  require_valid(s, drop_pack(s, polydisperse_radii(2000, 22)), 2000);
}

TEST_CASE("drop: system f, 4 and 8 volume-less plates, polydisperse", "[physics]") {
  for (int plates : {4, 8}) {
    const Scene s = make_scene(0.04, 0.1, 0, plates, 0.0, 3e-3, 1500, 30 + plates);
    require_valid(s, drop_pack(s, polydisperse_radii(1500, 31)), 1500);
  }
}

TEST_CASE("drop: system g, inserts x plates, volume-less and thick", "[physics]") {
  {
    const Scene s = make_scene(0.05, 0.1, 2, 4, 0.0, 3e-3, 2000, 41);
    require_valid(s, drop_pack(s, polydisperse_radii(2000, 41)), 2000);
  }
  {
    const Scene s = make_scene(0.05, 0.1, 1, 6, 1e-3, 3e-3, 1500, 42);
    require_valid(s, drop_pack(s, polydisperse_radii(1500, 42)), 1500);
  }
}

TEST_CASE("drop: 16 plates leave the wedges near the axis empty, entries stay admissible",
          "[physics]") {
  const Scene s = make_scene(0.05, 0.1, 0, 16, 0.0, 3e-3, 1200, 51);
  const DropResult res = drop_pack(s, std::vector<double>(1200, 1.5e-3));
  require_valid(s, res, 1200);
  // A sphere between two plates 22.5 degrees apart needs rho >= r / sin(11.25 deg) = 7.7 mm.
  double rho_min = 1;
  for (Eigen::Index i = 0; i < res.packing.centres.cols(); ++i)
    rho_min = std::min(rho_min, std::hypot(res.packing.centres(0, i), res.packing.centres(1, i)));
  CHECK(rho_min >= 1.5e-3 / std::sin(M_PI / 16) * (1 - 1e-9));
}

TEST_CASE("drop: full-size systems (120 mm, 40,000 spheres)", "[slow]") {
  struct Case {
    int tubes, plates;
    double thickness;
    bool poly;
  };
  const Case cases[] = {{7, 0, 0.0, false}, {7, 0, 0.0, true}, {3, 0, 1e-3, true},
                        {6, 16, 0.0, true}, {3, 8, 1e-3, true}};
  std::uint64_t seed = 1;
  for (const Case& c : cases) {
    const Scene s = make_scene(0.12, 0.3, c.tubes, c.plates, c.thickness, 3e-3, 40000, seed);
    const auto radii = c.poly ? polydisperse_radii(40000, seed + 10) : std::vector<double>(40000, 1.5e-3);
    INFO("tubes " << c.tubes << " plates " << c.plates << " thickness " << c.thickness);
    require_valid(s, drop_pack(s, radii), 40000);
    ++seed;
  }
}

TEST_CASE("drop: short tubes and plates buried in the bed (rims and top edges carry spheres)",
          "[physics]") {
  // Rolling in the groove of a sphere and a rim or plate edge treats the touched edge point as a
  // fixed pivot (it would slide along the edge); the overlap-free rest check turns the rare miss
  // into a counted re-drop instead of an overlap.
  Scene s = make_scene(0.06, 0.1, 3, 8, 0.0, 3e-3, 6000, 3);
  s.inserts.height = 0.010;
  s.plates.height = 0.015;
  const DropResult res = drop_pack(s, polydisperse_radii(6000, 3));
  require_valid(s, res, 6000);
  CHECK(res.stats.redrops <= 60);
}
