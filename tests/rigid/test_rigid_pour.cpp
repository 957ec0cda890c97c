// Rigid pours of small versions of the paper's systems and of the hard cases: every sphere inside
// its cell, no overlap beyond 1e-9 r, settled, deterministic; nothing hangs, explodes or tunnels.
#include <catch2/catch.hpp>

#include <cmath>

#include "packers/resolve/scene_resolution.hpp"
#include "core/size_distribution.hpp"
#include "geometry/wall_set.hpp"
#include "packers/rigid/rigid_packer.hpp"
#include "tests/refused_key.hpp"

using namespace packbed;

namespace {

// A small scene through the real resolution (the pour's slab and rate come from it).
Scene small_scene(double D, int tubes, int plates, double thickness, std::vector<SizeClass> sizes,
                  std::int64_t count, std::uint64_t seed = 5) {
  Scene s;
  s.container.diameter = D;
  s.container.height = 0.08;
  s.inserts.count = tubes;
  s.inserts.thickness = thickness;
  s.plates.count = plates;
  s.plates.thickness = thickness;
  s.sizes.classes = std::move(sizes);
  s.amount.count = count;
  s.seed = seed;
  return resolve(s);
}

std::vector<SizeClass> mono(double d) { return {{d, 1.0}}; }
std::vector<SizeClass> poly() {
  return {{2.5e-3, 0.1}, {2.75e-3, 0.2}, {3e-3, 0.4}, {3.25e-3, 0.2}, {3.5e-3, 0.1}};
}

struct Check {
  double max_sphere_overlap_rel = 0.0;  // over the smaller radius
  double max_wall_overlap_rel = 0.0;
  int outside = 0;                      // not admitted by the walls (1e-9 r tolerance)
};

Check check(const Scene& scene, const Packing& p) {
  const WallSet walls = build_walls(scene);
  Check c;
  const int n = static_cast<int>(p.size());
  for (int i = 0; i < n; ++i) {
    const Vec3 x = p.centres.col(i);
    const double r = p.radii[i];
    if (!admits(walls, x, r, 1e-9 * r)) ++c.outside;
    for (const Wall& w : walls.walls) c.max_wall_overlap_rel = std::max(c.max_wall_overlap_rel, (r - signed_distance(w, x)) / r);
    for (int j = i + 1; j < n; ++j) {
      const double overlap = r + p.radii[j] - (x - p.centres.col(j)).norm();
      c.max_sphere_overlap_rel = std::max(c.max_sphere_overlap_rel, overlap / std::min(r, p.radii[j]));
    }
  }
  return c;
}

RigidResult pour(const Scene& s) { return rigid_pack(s, draw_radii(s), 1); }

// The key of the InputError a pour of `s` is refused with ("" if it is not refused).
std::string refused_key(const Scene& s) {
  return packbed::test::refused_key([&] { pour(s); });
}

void require_valid(const Scene& s, const RigidResult& res) {
  const Check c = check(s, res.packing);
  INFO(s.inserts.count << " tubes, " << s.plates.count << " plates, t = " << s.inserts.thickness);
  INFO("steps " << res.stats.steps << ", sweeps/step " << res.stats.mean_sweeps_per_step << ", awake "
                << res.stats.mean_awake_fraction << ", unconverged " << res.stats.unconverged_steps);
  std::string warnings;
  for (const std::string& w : res.stats.warnings) warnings += w + "; ";
  INFO("warnings: " << warnings);
  CHECK(res.stats.settled);
  CHECK(res.stats.inserted == res.stats.requested);
  CHECK(c.outside == 0);
  CHECK(c.max_sphere_overlap_rel <= 1e-9);
  CHECK(c.max_wall_overlap_rel <= 1e-9);
  // Most of the bed asleep (a few spheres may still roll slowly on a flat floor or the bed top).
  CHECK(res.stats.asleep_at_end >= res.stats.inserted * 9 / 10);
  // No energy from nowhere: every sphere ends below the top of the insertion slab.
  CHECK(res.packing.centres.row(2).maxCoeff() < s.dem.insertion_z_max);
}

}  // namespace

TEST_CASE("rigid: small systems a-g pour, stay in their cells and leave no overlap", "[physics]") {
  SECTION("a: monodisperse, 3 volume-less inserts") { const Scene s = small_scene(0.04, 3, 0, 0.0, mono(3e-3), 400); require_valid(s, pour(s)); }
  SECTION("b: polydisperse, 2 volume-less inserts") { const Scene s = small_scene(0.04, 2, 0, 0.0, poly(), 400); require_valid(s, pour(s)); }
  SECTION("d: monodisperse, 1 thick insert (faces and rims)") { const Scene s = small_scene(0.04, 1, 0, 1e-3, mono(3e-3), 400); require_valid(s, pour(s)); }
  SECTION("f: 8 volume-less plates") { const Scene s = small_scene(0.04, 0, 8, 0.0, poly(), 400); require_valid(s, pour(s)); }
  SECTION("g: 1 thick tube x 4 thick plates") { const Scene s = small_scene(0.04, 1, 4, 1e-3, poly(), 400); require_valid(s, pour(s)); }
}

TEST_CASE("rigid: hard cases neither hang, explode, tunnel nor overlap", "[regression]") {
  SECTION("16 plates meeting on the axis: wedges near the axis too narrow for any sphere") {
    const Scene s = small_scene(0.04, 0, 16, 0.0, mono(3e-3), 500);
    require_valid(s, pour(s));
  }
  SECTION("spheres that barely fit the gap between two tubes (gap 1.02 d)") {
    // One tube in a 4.08 d cylinder: D' = D/3 = 1.36 d, so the annulus is 1.36 d wide; the core too.
    const double d = 3e-3;
    const Scene s = small_scene(3 * 1.02 * d, 1, 0, 0.0, mono(d), 150);
    require_valid(s, pour(s));
  }
  SECTION("cells no sphere fits into (1 tube x 16 plates: the core's sectors are too narrow)") {
    const Scene s = small_scene(0.04, 1, 16, 0.0, mono(3e-3), 400);
    require_valid(s, pour(s));
  }
  SECTION("monodisperse spheres on a flat floor in a narrow cylinder order without creeping forever") {
    const Scene s = small_scene(0.02, 0, 0, 0.0, mono(3e-3), 400);
    require_valid(s, pour(s));
  }
}

TEST_CASE("rigid: a sphere wedged between a plate edge and a tube is held, not pushed through", "[regression]") {
  // A plate running from a tube outward and a sphere dropped onto the corner they make.
  Scene raw;
  raw.container.diameter = 0.03;
  raw.container.height = 0.05;
  raw.inserts.count = 1;
  raw.plates.count = 1;
  raw.plates.inner_radius = 0.005;  // the plate ends at the tube (tube at D/6 = 5 mm)
  raw.sizes.classes = mono(3e-3);
  raw.amount.count = 200;
  const Scene s = resolve(raw);
  require_valid(s, pour(s));
}

TEST_CASE("rigid: the same seed gives an identical packing, another seed a different one", "[regression]") {
  const Scene s = small_scene(0.04, 2, 4, 0.0, poly(), 500, 11);
  const RigidResult a = pour(s), b = pour(s);
  REQUIRE(a.packing.size() == b.packing.size());
  CHECK(a.packing.centres == b.packing.centres);
  CHECK(a.packing.radii == b.packing.radii);
  Scene other = s;
  other.seed = 12;
  const RigidResult c = pour(other);
  CHECK_FALSE(c.packing.centres == a.packing.centres);
}

TEST_CASE("rigid: two threads give the packing of one", "[regression]") {
  // Large enough that the contact finding, the slab sweeps and the end-of-pour projection run on
  // two threads (at least 256 awake spheres and 1,024 contacts in a step; the end-of-pour
  // projection has thousands of contacts, three per sphere or more, and runs hundreds of sweeps).
  const Scene s = small_scene(0.05, 1, 0, 0.0, poly(), 1500, 7);
  const RigidResult one = rigid_pack(s, draw_radii(s), 1), two = rigid_pack(s, draw_radii(s), 2);
  REQUIRE(two.stats.threads_used == 2);
  REQUIRE(two.stats.final_projection_sweeps > 100);
  REQUIRE(one.packing.size() == two.packing.size());
  CHECK(one.packing.centres == two.packing.centres);
}

TEST_CASE("rigid: friction matters: a nearly frictionless pour packs denser than a rough one", "[physics]") {
  // Same spheres, same pour; only the particle-particle and particle-wall friction differ.
  auto solid_height = [](const Scene& s) {
    const RigidResult r = pour(s);
    // Mean height of the lowest 80 % of spheres: a denser bed is lower.
    // (A row of the column-major centres is strided: copied element by element, not from data().)
    std::vector<double> z(r.packing.size());
    for (std::size_t i = 0; i < z.size(); ++i) z[i] = r.packing.centres(2, static_cast<Eigen::Index>(i));
    std::sort(z.begin(), z.end());
    double sum = 0.0;
    const std::size_t n = z.size() * 8 / 10;
    for (std::size_t i = 0; i < n; ++i) sum += z[i];
    return sum / n;
  };
  // Three seeds a side: one pour of 500 spheres is chaotic enough to flip the order on its own.
  double smooth_sum = 0.0, rough_sum = 0.0;
  for (std::uint64_t seed : {3, 4, 5}) {
    Scene rough = small_scene(0.04, 0, 0, 0.0, mono(3e-3), 500, seed);
    Scene smooth = rough;
    rough.particle_particle.friction = rough.particle_wall.friction = 0.5;
    smooth.particle_particle.friction = smooth.particle_wall.friction = 0.02;
    smooth_sum += solid_height(smooth);
    rough_sum += solid_height(rough);
  }
  INFO("mean height of the lowest 80 %, summed over 3 seeds: smooth " << smooth_sum << " m, rough " << rough_sum << " m");
  CHECK(smooth_sum < rough_sum);
}

TEST_CASE("rigid: a pour of 100,000 spheres settles without overlap", "[slow]") {
  Scene s;
  s.container.diameter = 0.12;
  s.container.height = 0.35;
  s.inserts.count = 3;
  s.sizes.classes = poly();
  s.amount.count = 100000;
  s = resolve(s);
  const RigidResult res = pour(s);
  CHECK(res.stats.settled);
  CHECK(res.stats.final_max_overlap_rel <= 1e-9);
}

TEST_CASE("rigid: a pour cut short by rigid.max_time is reported unsettled, with the sweeps to raise", "[regression]") {
  Scene s = small_scene(0.03, 0, 0, 0.0, mono(3e-3), 200, 4);
  s.rigid.max_time = 0.02;  // the spheres are still falling
  const RigidResult r = pour(s);
  CHECK_FALSE(r.stats.settled);
  bool named = false;
  for (const std::string& w : r.stats.warnings)
    named = named || (w.find("not settled") != std::string::npos && w.find("rigid.sweeps_per_layer (now 1)") != std::string::npos &&
                      w.find("rigid.max_sweeps (now 10)") != std::string::npos);
  CHECK(named);
}

TEST_CASE("rigid: a rain slab edited upside down after resolve is refused with its key", "[unit]") {
  Scene s = small_scene(0.04, 1, 0, 0.0, poly(), 50);
  std::swap(s.dem.insertion_z_min, s.dem.insertion_z_max);
  CHECK(refused_key(s) == "dem.insertion_z_max");
}

TEST_CASE("rigid: a rigid key edited out of range after resolve is refused with its key", "[unit]") {
  // The packer runs rigid's own checks (rigid_plan) on the scene it is given, as resolve does.
  const Scene resolved = small_scene(0.04, 1, 0, 0.0, poly(), 50);
  auto edited = [&](auto edit) {
    Scene s = resolved;
    edit(s.rigid);
    return s;
  };
  CHECK(refused_key(edited([](RigidParameters& r) { r.max_sweeps = 0; })) == "rigid.max_sweeps");
  CHECK(refused_key(edited([](RigidParameters& r) { r.step_fraction = 0.6; })) == "rigid.step_fraction");
  CHECK(refused_key(edited([](RigidParameters& r) { r.settle_awake_fraction = 1.0; })) ==
        "rigid.settle_awake_fraction");
}
