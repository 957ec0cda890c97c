// Entry positions: a rain over the whole cross-section, deflected off wall tops, so each cell
// receives spheres in proportion to its geometric area.
#include <catch2/catch.hpp>
#include <cmath>

#include "drop_fixtures.hpp"
#include "packers/drop/entry_sampler.hpp"

using namespace packbed;

TEST_CASE("entries reach each cell in proportion to its geometric area", "[unit]") {
  // 30 mm cylinder, one volume-less tube at D/6 = 5 mm; 3 mm spheres. The inner cell is 1/9 of the
  // cross-section; drawing among admissible centres only would give it (3.5/13.5)^2 = 0.067.
  const Scene scene = drop_test::make_scene(0.030, 0.05, 1, 0, 0.0, 0.003, 1);
  const double r = 0.0015;
  drop::Deposition bed(build_walls(scene), r, 0.05, scene.drop);
  drop::EntrySampler sampler(bed, 0.015);
  Rng rng(11);
  const int n = 40000;
  int inner = 0;
  for (int i = 0; i < n; ++i) {
    double x, y;
    REQUIRE(sampler.draw(r, rng, x, y));
    REQUIRE(bed.admissible_entry(x, y, r));
    if (std::hypot(x, y) < 0.005) ++inner;
  }
  const double p = 1.0 / 9.0, sigma = std::sqrt(p * (1 - p) / n);
  CHECK(std::abs(double(inner) / n - p) < 4 * sigma);
}

TEST_CASE("entries deflected off a plate stay on their own side", "[unit]") {
  // Two volume-less plates along the x axis (angles 0 and pi) split the disk into halves; a sphere
  // raining onto a plate slides off on the side its centre came down on, so both halves get half.
  const Scene scene = drop_test::make_scene(0.030, 0.05, 0, 2, 0.0, 0.003, 1);
  const double r = 0.0015;
  drop::Deposition bed(build_walls(scene), r, 0.05, scene.drop);
  drop::EntrySampler sampler(bed, 0.015);
  Rng rng(5);
  const int n = 20000;
  int upper = 0, near_plate = 0;
  for (int i = 0; i < n; ++i) {
    double x, y;
    REQUIRE(sampler.draw(r, rng, x, y));
    CHECK(std::abs(y) >= r * (1 - 1e-9));
    if (y > 0) ++upper;
    if (std::abs(y) < 1.01 * r) ++near_plate;
  }
  CHECK(std::abs(double(upper) / n - 0.5) < 4 * std::sqrt(0.25 / n));
  // Those deflected pile up on the band at exactly one radius from the plate: about 2r/R·(area share)
  // of all entries, far more than a uniform draw would put within 0.01 r of it.
  CHECK(near_plate > n / 20);
}
