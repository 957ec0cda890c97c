// The hard cases of drop and roll, each built by hand with the Deposition directly.
#include <catch2/catch.hpp>

#include "core/input_error.hpp"
#include "drop_fixtures.hpp"
#include "packers/drop/deposition.hpp"
#include "packers/drop/drop_packer.hpp"

using namespace packbed;
using namespace packbed::drop_test;
using packbed::drop::Deposition;
using packbed::drop::Placement;

namespace {

constexpr double r = 1.5e-3;

Deposition empty_bed(const Scene& s) { return Deposition(build_walls(s), r, 0.05, s.drop); }

double gap(const Vec3& a, const Vec3& b) { return (a - b).norm() - 2 * r; }

Placement drop_at(Deposition& bed, double x, double y, Rng& rng) {
  return bed.settle(Vec3(x, y, bed.release_height(x, y, r)), r, rng);
}

}  // namespace

TEST_CASE("drop: landing exactly on top of a sphere leaves it downhill and rests on the floor",
          "[regression]") {
  const Scene s = make_scene(0.03, 0.05, 0, 0, 0.0, 2 * r, 2);
  Deposition bed = empty_bed(s);
  const Vec3 a(0, 0, r);
  bed.add(a, r);
  Rng rng(3);
  const Placement p = drop_at(bed, 0, 0, rng);
  REQUIRE(p.rested);
  CHECK(p.on_flat);
  CHECK(p.centre.z() == Approx(r).margin(1e-12));
  CHECK(std::abs(gap(p.centre, a)) <= 1e-9 * r);  // rolled off a and fell beside it
  CHECK(p.events <= 4);
}

TEST_CASE("drop: landing exactly above the line of two supports, touching both at once",
          "[regression]") {
  const Scene s = make_scene(0.03, 0.05, 0, 0, 0.0, 2 * r, 3);
  Deposition bed = empty_bed(s);
  const Vec3 a(-r, 0, r), b(r, 0, r);
  bed.add(a, r);
  bed.add(b, r);
  Rng rng(5);
  const Placement p = drop_at(bed, 0, 0, rng);
  REQUIRE(p.rested);
  // Rolled in the groove of the two down to the floor: touching both and the floor.
  CHECK(p.on_flat);
  CHECK(p.centre.z() == Approx(r).margin(1e-12));
  CHECK(std::abs(gap(p.centre, a)) <= 1e-9 * r);
  CHECK(std::abs(gap(p.centre, b)) <= 1e-9 * r);
  CHECK(std::abs(p.centre.y()) == Approx(std::sqrt(3.0) * r).epsilon(1e-9));
}

TEST_CASE("drop: landing on three spheres at once in a pocket rests at once", "[regression]") {
  const Scene s = make_scene(0.03, 0.05, 0, 0, 0.0, 2 * r, 4);
  Deposition bed = empty_bed(s);
  const double h = 2 * r / std::sqrt(3.0);  // circumradius of the triangle of touching spheres
  for (int k = 0; k < 3; ++k)
    bed.add(Vec3(h * std::cos(2 * M_PI * k / 3), h * std::sin(2 * M_PI * k / 3), r), r);
  Rng rng(7);
  const Placement p = drop_at(bed, 0, 0, rng);
  REQUIRE(p.rested);
  CHECK(p.events == 1);  // the fall only
  CHECK(p.supports == 3);
  CHECK(p.centre.z() == Approx(r + std::sqrt(4 * r * r - h * h)).epsilon(1e-12));
}

TEST_CASE("drop: grazing falls past a sphere at exactly the contact distance", "[regression]") {
  const Scene s = make_scene(0.03, 0.05, 0, 0, 0.0, 2 * r, 2);
  for (double offset : {2 * r, 2 * r * (1 - 1e-12), 2 * r * (1 - 1e-7), 2 * r * (1 + 1e-12)}) {
    Deposition bed = empty_bed(s);
    const Vec3 a(0, 0, r);
    bed.add(a, r);
    Rng rng(9);
    const Placement p = drop_at(bed, offset, 0, rng);
    INFO("offset / 2r - 1 = " << offset / (2 * r) - 1);
    REQUIRE(p.rested);
    CHECK(p.on_flat);
    CHECK(gap(p.centre, a) >= -1e-9 * r);
    CHECK(p.centre.x() >= offset - 1e-9 * r);  // pushed outward if anything, never inside
  }
}

TEST_CASE("drop: crystalline square and hexagonal floors, spheres settle into the pockets",
          "[regression]") {
  for (int lattice = 0; lattice < 2; ++lattice) {
    const Scene s = make_scene(0.06, 0.05, 0, 0, 0.0, 2 * r, 300);
    Deposition bed = empty_bed(s);
    // A layer of touching spheres on the floor: square (pocket height sqrt 2 r above the layer)
    // or hexagonal (sqrt(8/3) r).
    const double half = 0.02;
    for (int j = -8; j <= 8; ++j)
      for (int i = -8; i <= 8; ++i) {
        const double x = lattice == 0 ? 2 * r * i : 2 * r * (i + 0.5 * (j & 1));
        const double y = lattice == 0 ? 2 * r * j : std::sqrt(3.0) * r * j;
        if (std::abs(x) <= half && std::abs(y) <= half) bed.add(Vec3(x, y, r), r);
      }
    const double pocket = r + (lattice == 0 ? std::sqrt(2.0) : std::sqrt(8.0 / 3.0)) * r;
    Rng rng(11 + lattice);
    int in_pocket = 0, max_events = 0;
    const int drops = 40;
    for (int k = 0; k < drops; ++k) {
      double x, y;
      rng.in_disk(0.008, x, y);
      const Placement p = drop_at(bed, x, y, rng);
      REQUIRE(p.rested);
      max_events = std::max(max_events, p.events);
      if (std::abs(p.centre.z() - pocket) <= 1e-9 * r) ++in_pocket;
      CHECK(p.centre.z() >= pocket - 1e-9 * r);  // nothing sinks into the layer
      bed.add(p.centre, r);
    }
    INFO("lattice " << lattice << " in pocket " << in_pocket << " max events " << max_events);
    CHECK(in_pocket >= drops / 2);  // the first arrivals all find pockets
    CHECK(max_events <= 40);        // no creeping in tiny steps
    const PackingCheck chk = check_packing(s, Packing{[&] {
      Eigen::Matrix3Xd m(3, bed.centres().size());
      for (std::size_t i = 0; i < bed.centres().size(); ++i) m.col(static_cast<Eigen::Index>(i)) = bed.centres()[i];
      return m;
    }(), Eigen::VectorXd::Constant(static_cast<Eigen::Index>(bed.radii().size()), r)});
    CHECK(chk.max_sphere_overlap <= 1e-9);
  }
}

TEST_CASE("drop: landing on the rim of a short volume-less tube", "[regression]") {
  Scene s = make_scene(0.03, 0.05, 1, 0, 0.0, 2 * r, 2);
  s.inserts.radii = {0.008};
  s.inserts.height = 0.005;
  const WallSet walls = build_walls(s);
  const Tube tube = std::get<Tube>(walls.walls[2]);
  REQUIRE(tube.z_top == 0.005);
  {
    // Exactly above the rim: lands on it with a vertical normal, leaves it to one side.
    Deposition bed = empty_bed(s);
    Rng rng(13);
    const Placement p = drop_at(bed, 0.008, 0, rng);
    REQUIRE(p.rested);
    CHECK(p.on_flat);
    CHECK(p.centre.z() == Approx(r).margin(1e-12));
    const double rho = std::hypot(p.centre.x(), p.centre.y());
    CHECK(std::abs(std::abs(rho - 0.008) - r) <= 1e-9 * r);  // fell down along one face
  }
  {
    // Outside of the rim: rolls outward over the rim and falls along the outer face.
    Deposition bed = empty_bed(s);
    Rng rng(14);
    const Placement p = drop_at(bed, 0.008 + 0.5 * r, 0, rng);
    REQUIRE(p.rested);
    CHECK(p.centre.z() == Approx(r).margin(1e-12));
    CHECK(p.centre.x() == Approx(0.008 + r).epsilon(1e-9));
    CHECK(p.events <= 4);
  }
  {
    // A bed around and over the short tube: no overlaps, every sphere admissible and at rest.
    Scene bedscene = s;
    const DropResult res = drop_pack(bedscene, std::vector<double>(900, r));
    const PackingCheck chk = check_packing(bedscene, res.packing);
    INFO("three " << chk.rest_three << " flat " << chk.rest_flat << " two " << chk.rest_two);
    CHECK(chk.max_sphere_overlap <= 1e-9);
    CHECK(chk.max_wall_overlap <= 1e-9);
    CHECK(chk.inadmissible == 0);
    CHECK(chk.not_resting == 0);
    double z_max = 0;
    for (Eigen::Index i = 0; i < res.packing.centres.cols(); ++i) z_max = std::max(z_max, res.packing.centres(2, i));
    CHECK(z_max > tube.z_top + 2 * r);  // the bed really covers the rim
  }
}

TEST_CASE("drop: wedges too narrow anywhere are an input error", "[regression]") {
  // 16 plates in a 10 mm cylinder: between plates a 3 mm sphere needs rho >= 7.7 mm > R - r. The
  // scene is of 0.8 mm spheres (resolve refuses 3 mm ones): the packer's own guard is tested here.
  const Scene s = make_scene(0.01, 0.05, 0, 16, 0.0, 0.8e-3, 10);
  CHECK_THROWS_AS(drop_pack(s, std::vector<double>(10, r)), InputError);
  // The same plates leave room for 1 mm spheres near the wall.
  const DropResult ok = drop_pack(s, std::vector<double>(10, 0.4e-3));
  CHECK(ok.stats.placed == 10);
}

TEST_CASE("drop: spheres over the event bound are re-dropped, counted, and abandoned if need be",
          "[regression]") {
  Scene s = make_scene(0.02, 0.05, 0, 0, 0.0, 2 * r, 300);
  s.drop.max_events_per_sphere = 2;  // a fall and one roll: most spheres on a bed need more
  s.drop.max_redrops = 3;
  const DropResult res = drop_pack(s, std::vector<double>(300, r));
  CHECK(res.stats.redrops > 0);
  CHECK(res.stats.abandoned > 0);
  CHECK(res.stats.placed + res.stats.abandoned == 300);
  CHECK(static_cast<std::int64_t>(res.packing.size()) == res.stats.placed);
  CHECK(res.stats.max_events_one_sphere <= 2);
  const PackingCheck chk = check_packing(s, res.packing);
  CHECK(chk.max_sphere_overlap <= 1e-9);
  CHECK(chk.not_resting == 0);
}

TEST_CASE("drop: fill height stops the run at the bed level", "[regression]") {
  Scene raw = make_raw_scene(0.03, 0.1, 0, 0, 0.0, 2 * r, 5000);
  raw.amount.fill_height = 0.012;
  const Scene s = packbed::test::resolve_checked(raw);
  const DropResult res = drop_pack(s, std::vector<double>(5000, r));
  CHECK(res.stats.reached_fill_height);
  CHECK(res.stats.placed < 5000);
  std::vector<double> z;
  for (Eigen::Index i = 0; i < res.packing.centres.cols(); ++i) z.push_back(res.packing.centres(2, i));
  std::sort(z.begin(), z.end());
  CHECK(z.back() + r >= 0.012);
  CHECK(z.back() <= 0.012 + 6 * r);  // the median column top decides, a few stick out
}

TEST_CASE("drop: same seed gives an identical packing, another seed a different one",
          "[regression]") {
  const Scene s = make_scene(0.03, 0.1, 1, 4, 0.0, 2 * r, 800, 77);
  const auto radii = polydisperse_radii(800, 5);
  const DropResult a = drop_pack(s, radii), b = drop_pack(s, radii);
  REQUIRE(a.packing.size() == b.packing.size());
  CHECK((a.packing.centres.array() == b.packing.centres.array()).all());
  CHECK(a.stats.events == b.stats.events);
  Scene s2 = s;
  s2.seed = 78;
  const DropResult c = drop_pack(s2, radii);
  CHECK(!(c.packing.centres.cols() == a.packing.centres.cols() &&
          (c.packing.centres.array() == a.packing.centres.array()).all()));
}

TEST_CASE("drop: the Boost.Heap queue and the sorted-vector reference give the same packing",
          "[regression]") {
  const Scene s = make_scene(0.03, 0.1, 1, 3, 0.0, 2 * r, 600, 91);
  const auto radii = polydisperse_radii(600, 8);
  const DropResult heap = drop::pack(s, radii, {}, false), ref = drop::pack(s, radii, {}, true);
  REQUIRE(heap.packing.size() == ref.packing.size());
  CHECK((heap.packing.centres.array() == ref.packing.centres.array()).all());
  CHECK(heap.stats.events == ref.stats.events);
}
