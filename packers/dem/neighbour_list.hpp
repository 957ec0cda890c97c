#pragma once
// Verlet neighbour lists with a skin, built from a binned cell list: the half list of sphere pairs
// (i < j) closer than R_i + R_j + skin, and per sphere the walls closer than R_i + skin. Both are in
// compressed rows (offsets[i] .. offsets[i+1]) with partners sorted, so contact history is carried
// across rebuilds by pair key with one merge walk per sphere.
#include <Eigen/Core>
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

// New history for `fresh` rows: the old value where the same (row, partner) existed, else zero.
// Rows beyond old.rows() are new spheres.
template <class History>
void carry_history(const CompressedRows& old, const std::vector<History>& old_history,
                   const CompressedRows& fresh, std::vector<History>& fresh_history) {
  fresh_history.resize(fresh.partners.size());
  const int old_rows = old.rows();
  for (int i = 0; i < fresh.rows(); ++i) {
    std::int32_t a = i < old_rows ? old.offsets[i] : 0, a_end = i < old_rows ? old.offsets[i + 1] : 0;
    for (std::int32_t k = fresh.offsets[i]; k < fresh.offsets[i + 1]; ++k) {
      const std::int32_t j = fresh.partners[k];
      while (a < a_end && old.partners[a] < j) ++a;
      if (a < a_end && old.partners[a] == j)
        fresh_history[k] = old_history[a];
      else
        fresh_history[k] = History::Zero();
    }
  }
}

}  // namespace packbed::dem
