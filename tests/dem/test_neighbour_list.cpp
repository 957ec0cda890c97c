// The Verlet lists against brute force, and history carried across rebuilds (nanoflann-style).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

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

TEST_CASE("History carried across a re-sort of the slots: follows the spheres, reversed when a pair swaps", "[unit]") {
  // Old slots 0, 1, 2 with pairs (0,1) and (0,2) and (1,2); the re-sort puts old 2 first: old_slot = {2, 0, 1}.
  CompressedRows old_rows, new_rows;
  old_rows.offsets = {0, 2, 3, 3};
  old_rows.partners = {1, 2, 2};
  std::vector<Vec3> old_history = {Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(3, 0, 0)};
  const std::vector<std::int32_t> old_slot = {2, 0, 1};
  // New pairs: (0,1) = old (2,0) swapped, (0,2) = old (2,1) swapped, (1,2) = old (0,1) same order.
  new_rows.offsets = {0, 2, 3, 3};
  new_rows.partners = {1, 2, 2};
  std::vector<Vec3> new_history;
  carry_history(old_rows, old_history, new_rows, new_history, old_slot, true);
  REQUIRE(new_history.size() == 3);
  CHECK(new_history[0] == Vec3(-2, 0, 0));
  CHECK(new_history[1] == Vec3(-3, 0, 0));
  CHECK(new_history[2] == Vec3(1, 0, 0));
  // Wall rows: the row moves with its sphere, the partner (a wall index) and the sign stay.
  CompressedRows old_walls, new_walls;
  old_walls.offsets = {0, 1, 1, 3};
  old_walls.partners = {0, 0, 1};
  std::vector<Vec3> old_wall_history = {Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(3, 0, 0)};
  new_walls.offsets = {0, 1, 2, 2};  // new slot 0 = old 2 keeps wall 1 only; new slot 1 = old 0 keeps wall 0
  new_walls.partners = {1, 0};
  std::vector<Vec3> new_wall_history;
  carry_history(old_walls, old_wall_history, new_walls, new_wall_history, old_slot, false);
  CHECK(new_wall_history[0] == Vec3(3, 0, 0));
  CHECK(new_wall_history[1] == Vec3(1, 0, 0));
}

TEST_CASE("Spatial order is a permutation that brings list partners close in slot", "[unit]") {
  Rng rng(11);
  const int n = 3000;
  Eigen::Matrix3Xd x(3, n);
  Eigen::VectorXd r(n);
  for (int i = 0; i < n; ++i) {
    x.col(i) = Vec3(rng.uniform(0, 0.03), rng.uniform(0, 0.03), rng.uniform(0, 0.06));
    r[i] = 1e-3;
  }
  const std::vector<std::int32_t> order = spatial_order(x, r, n, 2e-4);
  std::vector<std::int32_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::int32_t> identity(n);
  std::iota(identity.begin(), identity.end(), 0);
  REQUIRE(sorted == identity);
  auto mean_slot_gap = [&](const Eigen::Matrix3Xd& y) {
    CompressedRows rows;
    build_pair_list(y, r, n, 2e-4, 1, rows);
    double gap = 0;
    for (int i = 0; i < n; ++i)
      for (std::int32_t k = rows.offsets[i]; k < rows.offsets[i + 1]; ++k) gap += rows.partners[k] - i;
    return gap / rows.partners.size();
  };
  Eigen::Matrix3Xd y(3, n);
  for (int s = 0; s < n; ++s) y.col(s) = x.col(order[s]);
  const double before = mean_slot_gap(x), after = mean_slot_gap(y);
  INFO("mean slot distance of list partners: " << before << " -> " << after);
  CHECK(after < 0.1 * before);
}

TEST_CASE("Incoming pairs list every pair under its partner, in ascending pair index", "[unit]") {
  CompressedRows pairs, incoming;
  pairs.offsets = {0, 2, 3, 3, 3};
  pairs.partners = {1, 3, 3};
  incoming_pairs(pairs, incoming);
  CHECK(incoming.offsets == std::vector<std::int32_t>{0, 0, 1, 1, 3});
  CHECK(incoming.partners == std::vector<std::int32_t>{0, 1, 2});
}

namespace {
// 40 spheres dropped into a 10 mm cylinder, inserted from the bottom up (or in a scrambled order of
// heights); positions returned by insertion id. *reordered: the slots ended up not in insertion order.
Eigen::Matrix3Xd pile(double skin, std::int64_t* rebuilds, int threads = 1, int steps = 30000, bool sort = false,
                      bool scrambled = false, bool* reordered = nullptr) {
  WallSet walls;
  walls.radius = 5e-3;
  walls.height = 0.05;
  walls.walls = {Floor{}, OuterWall{walls.radius}};
  const double r0 = 1e-3;
  const auto pp = params(0.4, 0.6);
  StepperSettings set = settings(0.1 * rayleigh_time(glass(), r0), Vec3(0, 0, -9.81), skin);
  set.threads = threads;
  set.min_particles_per_thread = 1;  // exercise the threaded path even on 40 spheres
  set.sort_spatially = sort;
  Stepper<HertzHistory> s(walls, pp, pp, set, 40);
  Rng rng(9);
  for (int i = 0; i < 40; ++i) {
    double x, y;
    rng.in_disk(3.5e-3, x, y);
    const int level = scrambled ? (17 * i) % 40 : i;
    s.add(Vec3(x, y, 1.2e-3 + 2.1e-3 * level), Vec3::Zero(), r0 * rng.uniform(0.9, 1.0), 2500);
  }
  s.run(steps);
  *rebuilds = s.rebuilds();
  if (reordered) {
    *reordered = false;
    for (int slot = 0; slot < s.size(); ++slot) *reordered = *reordered || s.ids()[slot] != slot;
  }
  Eigen::Matrix3Xd by_id(3, s.size());
  for (int slot = 0; slot < s.size(); ++slot) by_id.col(s.ids()[slot]) = s.particles().position.col(slot);
  return by_id;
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

TEST_CASE("Any thread count gives a bit-identical trajectory, sorted slots or not", "[regression]") {
  std::int64_t rebuilds = 0;
  // 0.03 s: the lowest spheres have landed and pushed on each other (fork/join per step is slow on a busy machine).
  for (bool sort : {false, true}) {
    INFO("sort_spatially " << sort);
    const Eigen::Matrix3Xd one = pile(1e-4, &rebuilds, 1, 12000, sort, sort);
    for (int threads : {2, 3}) {
      INFO("threads " << threads);
      // Every force is summed in list order whatever the team: equal, not merely close.
      CHECK((pile(1e-4, &rebuilds, threads, 12000, sort, sort) - one).cwiseAbs().maxCoeff() == 0.0);
    }
  }
}

TEST_CASE("Re-sorting the slots changes only the order of summation: the same pile to round-off", "[regression]") {
  std::int64_t rebuilds = 0;
  bool reordered = false;
  const Eigen::Matrix3Xd plain = pile(1e-4, &rebuilds, 1, 30000, false, true);
  const Eigen::Matrix3Xd sorted = pile(1e-4, &rebuilds, 1, 30000, true, true, &reordered);
  REQUIRE(reordered);  // the re-sort did happen (else this test proves nothing)
  // A swapped pair gives the exactly negated force, so only sums of three or more terms may round
  // differently.
  const double moved = (plain - sorted).cwiseAbs().maxCoeff();
  INFO("largest difference " << moved << " m");
  CHECK(moved < 1e-9);  // 1e-6 of the radius
}
