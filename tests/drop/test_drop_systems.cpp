// Small versions of the paper's systems a-g: no overlaps, every sphere admissible and at rest.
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
                     << " not resting " << chk.not_resting);
  CHECK(res.stats.placed + res.stats.abandoned == expected);
  CHECK(static_cast<std::int64_t>(res.packing.size()) == res.stats.placed);
  CHECK(chk.max_sphere_overlap <= 1e-9);
  CHECK(chk.max_wall_overlap <= 1e-9);
  CHECK(chk.inadmissible == 0);
  CHECK(chk.not_resting == 0);
  CHECK(chk.rest_two <= res.stats.placed / 100 + 1);  // the documented two-support rests are rare
  CHECK(res.stats.abandoned <= res.stats.placed / 1000 + 1);
}

}  // namespace

TEST_CASE("drop: system a, monodisperse, no inserts", "[physics]") {
  const Scene s = make_scene(0.03, 0.1, 0, 0, 0.0, 3e-3, 1500);
  const DropResult res = drop_pack(s, std::vector<double>(1500, 1.5e-3));
  require_valid(s, res, 1500);
}
