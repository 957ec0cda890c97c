// The rigid world's neighbour lists are a faster way to the same contacts: a pour with them must be
// bit for bit the pour without them (which scans the cell grid for every sphere every step).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "geometry/wall_set.hpp"
#include "packers/rigid/rigid_world.hpp"

using namespace packbed;
using packbed::rigid::World;
using packbed::rigid::WorldSettings;

namespace {

// A 40 mm cylinder with a tube and four plates (thick, with ends), rained into in layers of
// polydisperse spheres: fast spheres that scan, a bed that walks its lists, sleepers and wakes.
struct Pour {
  std::vector<Vec3> x;
  std::int64_t list_builds = 0, wakes = 0, sleeps = 0;
};

Pour pour(bool lists) {
  WallSet walls;
  walls.radius = 0.02;
  walls.height = 0.1;
  walls.walls = {Floor{}, OuterWall{0.02}, Tube{0.0095, 0.0105, 0.02}};
  for (int k = 0; k < 4; ++k) walls.walls.push_back(Plate{k * M_PI / 2, 0.0105, 0.02, 0.0005, 0.015});
  WorldSettings s;
  s.dt = 2e-4;
  s.max_sweeps = 10;
  s.sweeps_per_layer = 1.0;
  s.layer_height = 3e-3;
  s.sleep_speed = 1.5e-3;
  s.sleep_time = 0.02;
  s.wake_speed = 1.5e-2;
  s.neighbour_lists = lists;
  World world(walls, s);
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int step = 0; step < 2500; ++step) {
    if (step % 60 == 0 && step < 1200) {
      // A layer of about 60 spheres on a jittered square lattice at 50 mm, falling at 0.5 m/s.
      for (double px = -0.018; px <= 0.018; px += 0.0045)
        for (double py = -0.018; py <= 0.018; py += 0.0045) {
          const double r = 1.25e-3 + 0.5e-3 * unit(rng);
          const Vec3 c(px + 0.4e-3 * unit(rng), py + 0.4e-3 * unit(rng), 0.05 + 1e-3 * unit(rng));
          if (std::hypot(c.x(), c.y()) + r < 0.0195 && std::abs(std::hypot(c.x(), c.y()) - 0.01) > r + 0.001 &&
              std::abs(c.x()) > r + 0.001 && std::abs(c.y()) > r + 0.001)
            world.add(c, Vec3(0, 0, -0.5), r, 2500.0);
        }
    }
    world.step();
  }
  Pour p;
  for (int i = 0; i < world.size(); ++i) p.x.push_back(world.position(i));
  p.list_builds = world.counters().list_builds;
  p.wakes = world.counters().wakes;
  p.sleeps = world.counters().sleeps;
  return p;
}

}  // namespace

TEST_CASE("rigid: a pour with neighbour lists is the pour without them, bit for bit", "[regression]") {
  const Pour plain = pour(false), listed = pour(true);
  INFO(listed.x.size() << " spheres, " << listed.list_builds << " list builds, " << listed.sleeps << " sleeps, "
                       << listed.wakes << " wakes");
  CHECK(plain.list_builds == 0);
  // The lists were built again as the bed grew, and spheres fell asleep and woke with them.
  CHECK(listed.list_builds >= 3);
  CHECK(listed.sleeps > static_cast<std::int64_t>(listed.x.size()) / 2);
  CHECK(listed.wakes > 0);
  REQUIRE(plain.x.size() == listed.x.size());
  REQUIRE(listed.x.size() > 400);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < plain.x.size(); ++i) differ += plain.x[i] != listed.x[i];
  CHECK(differ == 0);
}
