// The rigid world against cases with an exact answer: a bouncing sphere, a sphere on an incline,
// a sphere seated on three others, an isolated collision's momentum and energy, an awake column
// holding its weight, the sweeps that spheres on separate supports get, an overlap pushed out
// without a launch.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>

#include "geometry/wall_set.hpp"
#include "packers/rigid/rigid_world.hpp"

using namespace packbed;
using packbed::rigid::World;
using packbed::rigid::WorldSettings;

namespace {

constexpr double r = 1.5e-3;
constexpr double rho = 2500.0;

// A wide open floor: the outer wall far away.
WallSet floor_only() {
  WallSet w;
  w.radius = 1.0;
  w.height = 1.0;
  w.walls = {Floor{}, OuterWall{1.0}};
  return w;
}

WorldSettings settings(double dt, double mu, double e) {
  WorldSettings s;
  s.dt = dt;
  s.friction_pp = s.friction_pw = mu;
  s.restitution_pp = s.restitution_pw = e;
  return s;
}

// Settings for the sweep limit's depth rule: sleeping off (every sphere stays awake), 10 sweeps in
// a shallow bed, one per layer of 2r beyond that (sweeps_per_layer 0: always 10).
WorldSettings depth_rule_settings(double sweeps_per_layer) {
  WorldSettings s = settings(1e-4, 0.19, 0.5);
  s.sleeping = false;
  s.max_sweeps = 10;
  s.sweeps_per_layer = sweeps_per_layer;
  s.layer_height = 2 * r;
  return s;
}

// Steps a world whose sphere 0 bounces on the floor until it sleeps (or max_steps), calling
// after_step(position before the step) after each step; returns the apexes, the highest point of
// the centre above its rest height after each floor contact.
template <class F>
std::vector<double> bounce_apexes(World& world, int max_steps, F&& after_step) {
  std::vector<double> apexes;
  double prev_vz = 0.0, top = 0.0;
  bool rising = false;
  for (int step = 0; step < max_steps && world.awake(0); ++step) {
    const Vec3 before = world.position(0);
    world.step();
    after_step(before);
    const double vz = world.velocity(0).z(), z = world.position(0).z() - r;
    if (vz > 0 && prev_vz <= 0) rising = true, top = z;
    if (rising) top = std::max(top, z);
    if (rising && vz <= 0 && prev_vz > 0) {
      apexes.push_back(top);
      rising = false;
    }
    prev_vz = vz;
  }
  return apexes;
}

}  // namespace

TEST_CASE("rigid: a sphere dropped on the floor rebounds to e^2 of its height, bounce after bounce, then rests",
          "[physics]") {
  const double e = 0.8, h0 = 0.02, dt = 2e-6;  // drop height of the centre above its rest height
  WorldSettings s = settings(dt, 0.3, e);
  World world(floor_only(), s);
  world.add(Vec3(0, 0, r + h0), Vec3::Zero(), r, rho);
  const std::vector<double> apexes = bounce_apexes(world, 2'000'000, [](const Vec3&) {});
  REQUIRE(apexes.size() >= 4);
  double expected = h0;
  for (int k = 0; k < 4; ++k) {
    expected *= e * e;
    INFO("bounce " << k + 1);
    // Position error of the impact step: at most a step of travel at the impact speed.
    const double tolerance = 2 * std::sqrt(2 * 9.81 * h0) * dt + 1e-3 * expected;
    CHECK(apexes[k] == Approx(expected).margin(tolerance));
  }
  CHECK_FALSE(world.awake(0));  // came to rest and fell asleep
  CHECK(world.position(0).z() == Approx(r).margin(1e-9 * r));
  CHECK(world.position(0).x() == Approx(0.0).margin(1e-12));
}

// With adaptive steps a falling sphere's step shrinks as it speeds up, so that it never moves more
// than step_distance in a step, and grows back to dt_max near the apex; the bounces are events, so
// the apexes still follow e^2 per bounce.
TEST_CASE("rigid: adaptive steps keep the fastest sphere to step_distance per step, and the bounces to e^2",
          "[physics]") {
  const double e = 0.8, h0 = 0.02, dt = 1e-5;
  WorldSettings s = settings(dt, 0.3, e);
  s.dt_max = 2 * dt;
  // Reached at 0.4 m/s: the impact speed, sqrt(2 g h0) = 0.63 m/s, takes steps of 1.27e-5 s.
  s.step_distance = 0.4 * s.dt_max;
  World world(floor_only(), s);
  world.add(Vec3(0, 0, r + h0), Vec3::Zero(), r, rho);
  double shortest = INFINITY, longest = 0.0, farthest = 0.0;
  const std::vector<double> apexes = bounce_apexes(world, 200'000, [&](const Vec3& before) {
    shortest = std::min(shortest, world.last_dt());
    longest = std::max(longest, world.last_dt());
    farthest = std::max(farthest, (world.position(0) - before).norm());
  });
  CHECK(farthest <= s.step_distance * (1 + 1e-12));
  CHECK(longest == s.dt_max);
  CHECK(shortest >= dt);
  CHECK(shortest < 1.3e-5);
  REQUIRE(apexes.size() >= 3);
  double expected = h0;
  for (int k = 0; k < 3; ++k) {
    expected *= e * e;
    INFO("bounce " << k + 1);
    CHECK(apexes[k] == Approx(expected).margin(2 * std::sqrt(2 * 9.81 * h0) * s.dt_max + 1e-3 * expected));
  }
  CHECK_FALSE(world.awake(0));
}

// The step follows the speed that no more than a thousandth of the awake spheres exceed: in a cloud
// of N spheres falling apart at 0.5 m/s, N / 1000 faster ones leave the step at the cloud's speed,
// one more sets it by their own. Below a thousand awake spheres the fastest one sets it.
TEST_CASE("rigid: adaptive steps follow all but a thousandth of the awake spheres", "[physics]") {
  const double dt = 1e-5, slow = 0.5, fast = 3.0;
  WorldSettings s = settings(dt, 0.3, 0.5);
  s.dt_max = 2 * dt;
  s.step_distance = 0.75 * s.dt_max * slow;
  const double at_slow = s.step_distance / (slow + 9.81 * s.dt_max);  // between dt and dt_max
  REQUIRE(at_slow > dt);
  REQUIRE(at_slow < s.dt_max);
  // A lattice of spheres 10 r apart, far above the floor, nothing within reach of anything.
  const auto first_step = [&](int count, int fast_count) {
    World world(floor_only(), s);
    for (int k = 0; k < count; ++k) {
      const Vec3 x(10 * r * (k % 20 - 10), 10 * r * (k / 20 % 20 - 10), 0.5 + 10 * r * (k / 400));
      world.add(x, Vec3(0, 0, k < fast_count ? -fast : -slow), r, rho);
    }
    world.step();
    return world.last_dt();
  };
  CHECK(first_step(3000, 3) == Approx(at_slow).epsilon(1e-12));
  CHECK(first_step(3000, 4) == dt);  // 4 above a thousandth of 3,000: the step at 3 m/s, dt at least
  CHECK(first_step(999, 1) == dt);   // under a thousand: the fastest sphere
  CHECK(first_step(999, 0) == Approx(at_slow).epsilon(1e-12));
}

TEST_CASE("rigid: a sphere on an incline rolls without slipping below the friction angle, slides above it",
          "[physics]") {
  // Gravity tilted by theta about y is a floor inclined by theta. Rolling without slipping needs
  // tan(theta) <= 3.5 mu (from I = 0.4 m r^2); then a = 5/7 g sin(theta), else a = g (sin - mu cos).
  const double g = 9.81, mu = 0.2, t = 0.05;
  for (double theta_deg : {10.0, 30.0, 45.0}) {
    const double theta = theta_deg * M_PI / 180;
    WorldSettings s = settings(1e-4, mu, 0.5);
    s.gravity = Vec3(g * std::sin(theta), 0, -g * std::cos(theta));
    s.sleeping = false;
    World world(floor_only(), s);
    world.add(Vec3(0, 0, r), Vec3::Zero(), r, rho);
    const int steps = static_cast<int>(std::round(t / s.dt));
    for (int k = 0; k < steps; ++k) world.step();
    const bool rolls = std::tan(theta) <= 3.5 * mu;
    const double a = rolls ? 5.0 / 7.0 * g * std::sin(theta) : g * (std::sin(theta) - mu * std::cos(theta));
    INFO("theta " << theta_deg << " deg, " << (rolls ? "rolling" : "sliding"));
    CHECK(world.velocity(0).x() == Approx(a * t).epsilon(1e-6));
    CHECK(world.position(0).z() == Approx(r).margin(1e-9 * r));  // stays on the incline
    // Rolling: the contact point is at rest, v = omega_y r. Sliding: it slips forward.
    const double surface_speed = world.velocity(0).x() - world.angular_velocity(0).y() * r;
    if (rolls)
      CHECK(std::abs(surface_speed) <= 1e-9 * a * t);
    else
      CHECK(surface_speed > 0.1 * a * t);
  }
}

TEST_CASE("rigid: a sphere dropped into the pocket of three touching spheres rests on all three",
          "[physics]") {
  // The same seat as the drop packer's rest test: three spheres touching in a triangle on the
  // floor, the fourth on top at r + sqrt(4 r^2 - h^2), h the triangle's circumradius. A cylinder
  // touching the three holds them (free spheres would roll apart under the fourth).
  WorldSettings s = settings(5e-5, 0.5, 0.5);
  s.max_sweeps = 500;  // the seat at convergence
  s.sweep_tolerance = 1e-6;
  const double h = 2 * r / std::sqrt(3.0);
  WallSet cup;
  cup.radius = h + r;
  cup.height = 1.0;
  cup.walls = {Floor{}, OuterWall{h + r}};
  World world(cup, s);
  for (int k = 0; k < 3; ++k) world.add(Vec3(h * std::cos(2 * M_PI * k / 3), h * std::sin(2 * M_PI * k / 3), r), Vec3::Zero(), r, rho);
  world.add(Vec3(0, 0, 4 * r), Vec3::Zero(), r, rho);
  for (int k = 0; k < 40000 && world.awake_count() > 0; ++k) world.step();
  CHECK(world.awake_count() == 0);
  CHECK(world.position(3).z() == Approx(r + std::sqrt(4 * r * r - h * h)).epsilon(1e-6));
  for (int k = 0; k < 3; ++k) {
    CHECK(world.position(k).z() == Approx(r).margin(1e-9 * r));
    CHECK((world.position(3) - world.position(k)).norm() == Approx(2 * r).epsilon(1e-6));
  }
}

TEST_CASE("rigid: an isolated collision conserves momentum and angular momentum and loses (1 - e^2) of the normal energy",
          "[physics]") {
  const double e = 0.7, mu = 0.3;
  WorldSettings s = settings(1e-5, mu, e);
  s.gravity = Vec3::Zero();
  s.sleeping = false;
  WallSet none;
  none.radius = 10;
  none.height = 10;
  none.walls = {};
  World world(none, s);
  const double r2 = 2e-3;
  // Oblique: b is hit off-centre, with spin on a, so friction acts during the impact.
  world.add(Vec3(-5e-3, 0.8e-3, 0), Vec3(1.0, 0, 0), r, rho);
  world.add(Vec3(5e-3, 0, 0), Vec3(-0.5, 0.1, 0), r2, rho);
  world.set_angular_velocity(0, Vec3(0, 0, 200.0));
  const double m0 = rho * 4.0 / 3.0 * M_PI * r * r * r, m1 = rho * 4.0 / 3.0 * M_PI * r2 * r2 * r2;
  auto momentum = [&] { return Vec3(m0 * world.velocity(0) + m1 * world.velocity(1)); };
  auto angular = [&] {
    Vec3 L = Vec3::Zero();
    const double m[2] = {m0, m1}, rr[2] = {r, r2};
    for (int i = 0; i < 2; ++i)
      L += m[i] * world.position(i).cross(world.velocity(i)) + 0.4 * m[i] * rr[i] * rr[i] * world.angular_velocity(i);
    return L;
  };
  const Vec3 p0 = momentum(), L0 = angular();
  const double ke0 = world.kinetic_energy();
  // Normal relative velocity at impact, from the state just before it.
  double approach = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const Vec3 d = world.position(0) - world.position(1);
    const Vec3 n = d.normalized();
    const double un = (world.velocity(0) - world.velocity(1)).dot(n);
    world.step();
    const double un_after = (world.velocity(0) - world.velocity(1)).dot(n);
    if (un < 0 && un_after > 0) {
      approach = un;
      CHECK(un_after == Approx(-e * un).epsilon(1e-9));
      break;
    }
  }
  REQUIRE(approach < 0);
  const Vec3 p1 = momentum(), L1 = angular();
  CHECK((p1 - p0).norm() <= 1e-12 * p0.norm());
  CHECK((L1 - L0).norm() <= 1e-9 * L0.norm());
  // Energy: the normal part loses (1 - e^2) of m* un^2 / 2; friction can only take more.
  const double m_eff = m0 * m1 / (m0 + m1);
  const double normal_loss = 0.5 * m_eff * approach * approach * (1 - e * e);
  const double ke1 = world.kinetic_energy();
  CHECK(ke0 - ke1 >= normal_loss * (1 - 1e-9));
  CHECK(ke1 > 0);
  // Frictionless, the loss is exactly the normal part.
  {
    WorldSettings s0 = s;
    s0.friction_pp = 0.0;
    World w0(none, s0);
    w0.add(Vec3(-5e-3, 0.8e-3, 0), Vec3(1.0, 0, 0), r, rho);
    w0.add(Vec3(5e-3, 0, 0), Vec3(-0.5, 0.1, 0), r2, rho);
    const double before = w0.kinetic_energy();
    double un_before = 0.0;
    for (int k = 0; k < 2000; ++k) {
      const Vec3 n = (w0.position(0) - w0.position(1)).normalized();
      const double un = (w0.velocity(0) - w0.velocity(1)).dot(n);
      w0.step();
      if (un < 0 && (w0.velocity(0) - w0.velocity(1)).dot(n) > 0) {
        un_before = un;
        break;
      }
    }
    REQUIRE(un_before < 0);
    CHECK(before - w0.kinetic_energy() == Approx(0.5 * m_eff * un_before * un_before * (1 - e * e)).epsilon(1e-9));
  }
}

TEST_CASE("rigid: an awake column of 30 spheres gets the sweeps of 30 layers and holds its weight far better than with 10",
          "[physics]") {
  // A column of touching spheres in a tube just wider than them, on the floor, all awake (sleeping
  // off). Exact answer: it stays at rest, every contact carrying the weight above it. Gauss–Seidel
  // carries the weight about a layer per sweep, so with the step's sweeps limited to 10 the column
  // keeps sinking into its contacts (the overlap recovery pushing it back) and its spheres keep moving.
  constexpr int layers = 30;
  auto column_speed = [&](double sweeps_per_layer, int& limit) {
    const WorldSettings s = depth_rule_settings(sweeps_per_layer);
    WallSet tube;
    tube.radius = 1.02 * r;
    tube.height = 1.0;
    tube.walls = {Floor{}, OuterWall{1.02 * r}};
    World world(tube, s);
    for (int k = 0; k < layers; ++k) world.add(Vec3(0, 0, r + 2 * r * k), Vec3::Zero(), r, rho);
    for (int k = 0; k < 50; ++k) world.step();
    limit = world.counters().largest_sweep_limit;
    double fastest = 0.0;
    for (int k = 0; k < layers; ++k) fastest = std::max(fastest, world.velocity(k).norm());
    return fastest;
  };
  int limit_deep = 0, limit_fixed = 0;
  const double deep = column_speed(1.0, limit_deep);
  const double fixed = column_speed(0.0, limit_fixed);
  INFO("column speed after 50 steps: " << deep << " m/s with the depth rule, " << fixed << " m/s with 10 sweeps");
  CHECK(limit_deep == layers);
  CHECK(limit_fixed == 10);
  CHECK(fixed > 9.81 * 1e-4);  // more than one step's gravity left unbalanced
  CHECK(deep < 0.25 * fixed);
}

TEST_CASE("rigid: two spheres resting 30 layers apart, each on its own support, get the sweeps of one layer",
          "[physics]") {
  // One sphere on the floor, one on the flat top of a tube 60 r high, both awake (sleeping off).
  // Each carries its weight into a fixed support, so neither needs more sweeps than a single layer:
  // the sweep limit follows the deepest cluster of awake spheres joined by load-bearing contacts,
  // not the height the load-bearing spheres span (which would give 31). Both stay at rest.
  const WorldSettings s = depth_rule_settings(1.0);
  WallSet walls = floor_only();
  const double top = 60 * r;
  walls.walls.push_back(Tube{0.01, 0.02, top});
  World world(walls, s);
  world.add(Vec3(0, 0, r), Vec3::Zero(), r, rho);
  world.add(Vec3(0.015, 0, top + r), Vec3::Zero(), r, rho);
  for (int k = 0; k < 20; ++k) world.step();
  CHECK(world.counters().largest_sweep_limit == 10);
  CHECK(world.position(0).z() == Approx(r).epsilon(1e-6));
  CHECK(world.position(1).z() == Approx(top + r).epsilon(1e-6));
}

TEST_CASE("rigid: the final projection frees a compressed column of 60 spheres, which plain sweeps cannot",
          "[physics]") {
  // Every contact of a column in a snug tube overlaps by 1e-3 r. Pushing both spheres of a pair apart
  // moves the excess up a few layers per sweep: a round of 50 such sweeps runs out and leaves the
  // column compressed. The upward round it hands over to frees it within its budget (a fifth of
  // 50), and the column then stands at its exact height, the top centre at r + 59 x 2r.
  constexpr int layers = 60;
  WallSet tube;
  tube.radius = 1.02 * r;
  tube.height = 1.0;
  tube.walls = {Floor{}, OuterWall{1.02 * r}};
  World world(tube, settings(1e-4, 0.19, 0.5));
  const double pitch = 2 * r - 1e-3 * r;
  for (int k = 0; k < layers; ++k) world.add(Vec3(0, 0, r - 1e-3 * r + pitch * k), Vec3::Zero(), r, rho);
  const double worst = world.remove_overlaps(1e-9, 50);
  CHECK(worst <= 1e-9);
  CHECK(world.counters().final_sweeps > 50);       // the plain round ran out
  CHECK(world.counters().final_sweeps <= 50 + 10);  // the upward round finished within its budget
  CHECK(world.position(layers - 1).z() == Approx(r + (layers - 1) * 2 * r).epsilon(1e-7));
}

TEST_CASE("rigid: an overlap is pushed out by a fraction per step, the sphere rising no higher than that speed allows",
          "[physics]") {
  // A sphere at rest, sunk 0.05 r into the floor. Exact answers: the first step lifts it by
  // overlap_recovery x (overlap - slop), at the speed that does so; nothing pushes it faster, so it
  // rises at most v0²/2g above the floor, and it comes back to rest on the floor within the slop
  // (plus the g dt² a resting contact sinks in a step).
  const double dt = 1e-4, sunk = 0.05 * r;
  WorldSettings s = settings(dt, 0.19, 0.5);
  s.sleeping = false;
  World world(floor_only(), s);
  world.add(Vec3(0, 0, r - sunk), Vec3::Zero(), r, rho);
  const double lift = s.overlap_recovery * (sunk - s.overlap_slop_rel * r);
  world.step();
  CHECK(world.position(0).z() - (r - sunk) == Approx(lift).epsilon(1e-9));
  const double v0 = lift / dt;
  CHECK(world.velocity(0).z() == Approx(v0).epsilon(1e-9));
  double peak = 0.0;
  for (int k = 0; k < 3000; ++k) {
    world.step();
    peak = std::max(peak, world.position(0).z());
  }
  INFO("peak " << (peak - r) / r << " r above the floor, bound " << v0 * v0 / (2 * 9.81) / r << " r");
  CHECK(peak > r);  // pushed out, not merely stopped
  CHECK(peak - r <= v0 * v0 / (2 * 9.81) * (1 + 1e-6));
  const double resting_sink = r - world.position(0).z();
  CHECK(resting_sink >= 0);
  CHECK(resting_sink <= s.overlap_slop_rel * r + 9.81 * dt * dt * (1 + 1e-6));
  CHECK(world.velocity(0).norm() < 1e-6);
}
