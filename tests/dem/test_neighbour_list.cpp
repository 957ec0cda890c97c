// The Verlet lists against brute force, and history carried across rebuilds (nanoflann-style).
#include <catch2/catch.hpp>

#include <cmath>

#include "core/rng.hpp"
#include "packers/dem/neighbour_list.hpp"
#include "tests/dem/dem_test_support.hpp"

using namespace packbed;
using namespace packbed::dem;
using namespace packbed::dem::test;

TEST_CASE("Pair list from the cell bins equals brute force on random polydisperse input", "[unit]") {
  Rng rng(5);
  for (int trial = 0; trial < 4; ++trial) {
    const int n = 500 + 300 * trial;
    Eigen::Matrix3Xd x(3, n);
    Eigen::VectorXd r(n);
    for (int i = 0; i < n; ++i) {
      x.col(i) = Vec3(rng.uniform(0, 0.02), rng.uniform(0, 0.02), rng.uniform(0, 0.01 * (trial + 1)));
      r[i] = rng.uniform(0.4e-3, 1.2e-3);
    }
    if (trial == 3) x.col(7) = Vec3(0.01, 0.01, 50.0);  // one sphere flew far away
    CompressedRows fast, slow;
    build_pair_list(x, r, n, 2e-4, 1 + trial % 2, fast);
    build_pair_list_brute_force(x, r, n, 2e-4, slow);
    REQUIRE(fast.offsets == slow.offsets);
    REQUIRE(fast.partners == slow.partners);
    REQUIRE(fast.partners.size() > static_cast<std::size_t>(n));
  }
}

TEST_CASE("History carried by pair key: new rows, kept pairs, vanished pairs", "[unit]") {
  CompressedRows old_rows, new_rows;
  old_rows.offsets = {0, 2, 3, 3};
  old_rows.partners = {1, 2, 2};
  std::vector<Vec3> old_history = {Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(3, 0, 0)};
  new_rows.offsets = {0, 2, 2, 3, 3};  // (0,2), (0,3); (2,3); row 1 lost (1,2); sphere 3 is new
  new_rows.partners = {2, 3, 3};
  std::vector<Vec3> new_history;
  carry_history(old_rows, old_history, new_rows, new_history);
  REQUIRE(new_history.size() == 3);
  CHECK(new_history[0] == Vec3(2, 0, 0));
  CHECK(new_history[1] == Vec3::Zero());
  CHECK(new_history[2] == Vec3::Zero());
}

namespace {
Eigen::Matrix3Xd pile(double skin, std::int64_t* rebuilds, int threads = 1, int steps = 30000) {
  WallSet walls;
  walls.radius = 5e-3;
  walls.height = 0.05;
  walls.walls = {Floor{}, OuterWall{walls.radius}};
  const double r0 = 1e-3;
  const auto pp = params(0.4, 0.6);
  StepperSettings set = settings(0.1 * rayleigh_time(r0, glass()), Vec3(0, 0, -9.81), skin);
  set.threads = threads;
  set.min_particles_per_thread = 1;  // exercise the threaded path even on 40 spheres
  Stepper<HertzHistory> s(walls, pp, pp, set, 40);
  Rng rng(9);
  for (int i = 0; i < 40; ++i) {
    double x, y;
    rng.in_disk(3.5e-3, x, y);
    s.add(Vec3(x, y, 1.2e-3 + 2.1e-3 * i), Vec3::Zero(), r0 * rng.uniform(0.9, 1.0), 2500);
  }
  s.run(steps);
  *rebuilds = s.rebuilds();
  return s.particles().position.leftCols(s.size());
}
}  // namespace

TEST_CASE("Trajectories do not depend on the skin: history survives every rebuild", "[regression]") {
  std::int64_t many = 0, few = 0;
  const Eigen::Matrix3Xd a = pile(2e-6, &many), b = pile(1.5e-3, &few);
  INFO("rebuilds: " << many << " vs " << few);
  REQUIRE(many > 20 * few);
  // Same contacts visited in the same order: identical to round-off, not merely close.
  CHECK((a - b).cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("Two threads: reproducible run to run, and close to one thread", "[regression]") {
  std::int64_t rebuilds = 0;
  // Short (thread fork/join per step is slow on a busy machine); the spheres have landed by then.
  const Eigen::Matrix3Xd a = pile(1e-4, &rebuilds, 2, 4000), b = pile(1e-4, &rebuilds, 2, 4000);
  CHECK((a - b).cwiseAbs().maxCoeff() == 0.0);
  const Eigen::Matrix3Xd c = pile(1e-4, &rebuilds, 1, 4000);
  // Different summation order only: equal to well below a micrometre this early.
  CHECK((a - c).cwiseAbs().maxCoeff() < 1e-6);
}
