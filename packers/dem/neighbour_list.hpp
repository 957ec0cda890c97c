#pragma once
// Verlet neighbour lists with a skin, built from a binned cell list: the half list of sphere pairs
// (i < j) closer than R_i + R_j + skin, and per sphere the walls closer than R_i + skin. Both are in
// compressed rows (offsets[i] .. offsets[i+1]) with partners sorted, so contact history is carried
// across rebuilds (and spatial re-sorting of the slots) by pair key with a binary search per pair.
#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <vector>

#include "geometry/wall_set.hpp"

namespace packbed::dem {

struct CompressedRows {
  std::vector<std::int32_t> offsets{0};  // size rows + 1
  std::vector<std::int32_t> partners;    // partner j (> i) or wall index, sorted within a row
  int rows() const { return static_cast<int>(offsets.size()) - 1; }
};

// Half pair list of the first n spheres. `threads` > 1 builds rows in parallel (same result).
void build_pair_list(const Eigen::Matrix3Xd& x, const Eigen::VectorXd& radius, int n, double skin,
                     int threads, CompressedRows& out);

// Brute-force reference for tests: same list, O(n^2).
void build_pair_list_brute_force(const Eigen::Matrix3Xd& x, const Eigen::VectorXd& radius, int n,
                                 double skin, CompressedRows& out);

// Walls whose solid lies within R_i + skin of each of the first n spheres.
void build_wall_list(const WallSet& walls, const Eigen::Matrix3Xd& x, const Eigen::VectorXd& radius,
                     int n, double skin, int threads, CompressedRows& out);

// Sphere slots ordered by cell of the same bins (geometry/point_bins.hpp cell_order, cells
// 2 r_max + skin wide): order[new_slot] = old slot. Spheres close in space get close slots, so a
// thread's block of slots is a slab of the bed and the arrays are walked nearly in memory order.
std::vector<std::int32_t> spatial_order(const Eigen::Matrix3Xd& x, const Eigen::VectorXd& radius, int n,
                                        double skin);

// For each sphere j, the pair indices k with partners[k] == j (rows i < j), ascending: the pairs whose
// reaction j collects. The order is fixed by the list alone, so the force sums do not depend on the
// thread count.
void incoming_pairs(const CompressedRows& pairs, CompressedRows& out);

// New history for `fresh` rows: the old value where the same pair of spheres existed, else zero.
// old_slot[s] is the old slot of the sphere now in slot s (empty: slots unchanged); a slot >= old.rows()
// is a new sphere. For pair rows (`pairs` true) a pair whose two spheres now come in the other order
// gets the reversed history, -h (the tangential spring seen from the other sphere); wall rows keep
// their wall index as partner.
template <class History>
void carry_history(const CompressedRows& old, const std::vector<History>& old_history,
                   const CompressedRows& fresh, std::vector<History>& fresh_history,
                   const std::vector<std::int32_t>& old_slot = {}, bool pairs = true) {
  fresh_history.resize(fresh.partners.size());
  const int old_rows = old.rows();
  auto old_of = [&](std::int32_t s) { return old_slot.empty() ? s : old_slot[s]; };
  // History of (row a, partner b) in the old list, zero if absent.
  auto lookup = [&](std::int32_t a, std::int32_t b) -> History {
    if (a >= old_rows) return History::Zero();
    const auto first = old.partners.begin() + old.offsets[a], last = old.partners.begin() + old.offsets[a + 1];
    const auto it = std::lower_bound(first, last, b);
    return it != last && *it == b ? old_history[it - old.partners.begin()] : History::Zero();
  };
  for (int i = 0; i < fresh.rows(); ++i) {
    const std::int32_t oi = old_of(i);
    for (std::int32_t k = fresh.offsets[i]; k < fresh.offsets[i + 1]; ++k) {
      const std::int32_t j = fresh.partners[k];
      if (!pairs) {
        fresh_history[k] = lookup(oi, j);
        continue;
      }
      const std::int32_t oj = old_of(j);
      fresh_history[k] = oi < oj ? lookup(oi, oj) : History(-lookup(oj, oi));
    }
  }
}

}  // namespace packbed::dem
