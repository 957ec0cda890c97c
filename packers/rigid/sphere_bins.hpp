#pragma once
// Where the rigid world's spheres are, for contact finding: one box of cubic cells, lists on it,
// each with the positions copied in cell order so that a scan reads memory in order.
//  - The resting list holds the spheres that were asleep when it was last built (a sleeping sphere
//    does not move). It is rebuilt only when enough spheres have fallen asleep or woken since.
//  - The moving list holds every other sphere and is rebuilt each step.
// A query visits every cell overlapping the box x ± reach, so any reach works with any cell size;
// positions outside the box are clamped to its boundary cells (monotone, so nothing is missed).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/vec.hpp"
#include "geometry/cell_grid.hpp"

namespace packbed::rigid {

class SphereBins {
 public:
  struct Entry {
    double x, y, z, r;
    std::int32_t id;
  };

  // New box around `lo`..`hi` (cells of edge `cell`, capped for `spheres` spheres:
  // geometry/cell_grid.hpp capped_cell_counts) with the given
  // resting spheres; empties the moving and outside lists.
  void rebuild(const Vec3& lo, const Vec3& hi, double cell, std::size_t spheres, const std::vector<std::int32_t>& resting,
               const std::vector<Vec3>& x, const std::vector<double>& r);

  void set_moving(const std::vector<std::int32_t>& moving, const std::vector<Vec3>& x, const std::vector<double>& r) {
    fill(moving, x, r, moving_start_, moving_);
  }

  // The third list: the spheres outside the skin of the neighbour lists, which the spheres that walk
  // their lists scan apart (neighbour_lists.hpp).
  void set_outside(const std::vector<std::int32_t>& outside, const std::vector<Vec3>& x, const std::vector<double>& r) {
    fill(outside, x, r, outside_start_, outside_);
  }
  template <class F>
  void for_each_outside(const Vec3& x, double reach, F&& f) const {
    if (!outside_.empty()) scan(outside_start_, outside_, x, reach, f);
  }

  // The fourth list: the moving list's sleepers (asleep since the resting list was built), for the
  // wake test, which looks for sleeping spheres only.
  void set_new_sleepers(const std::vector<std::int32_t>& ids, const std::vector<Vec3>& x, const std::vector<double>& r) {
    fill(ids, x, r, new_sleepers_start_, new_sleepers_);
  }
  template <class F>
  void for_each_new_sleeper(const Vec3& x, double reach, F&& f) const {
    if (!new_sleepers_.empty()) scan(new_sleepers_start_, new_sleepers_, x, reach, f);
  }

  // The moving spheres in cell order.
  const std::vector<Entry>& moving() const { return moving_; }

  // f(entry) for each resting (moving) sphere in the cells overlapping x ± reach: a superset of
  // those within reach.
  template <class F>
  void for_each_resting(const Vec3& x, double reach, F&& f) const {
    scan(resting_start_, resting_, x, reach, f);
  }
  template <class F>
  void for_each_moving(const Vec3& x, double reach, F&& f) const {
    scan(moving_start_, moving_, x, reach, f);
  }

 private:
  int axis(double v, int k) const {
    const double c = std::clamp(std::floor((v - lo_[k]) / cell_), 0.0, static_cast<double>(dims_[k] - 1));
    return static_cast<int>(c);
  }
  int flat(const Vec3& x) const { return (axis(x.z(), 2) * dims_[1] + axis(x.y(), 1)) * dims_[0] + axis(x.x(), 0); }

  void fill(const std::vector<std::int32_t>& ids, const std::vector<Vec3>& x, const std::vector<double>& r,
            std::vector<std::int32_t>& start, std::vector<Entry>& entries);

  template <class F>
  void scan(const std::vector<std::int32_t>& start, const std::vector<Entry>& entries, const Vec3& x, double reach,
            F&& f) const {
    int a[3], b[3];
    for (int k = 0; k < 3; ++k) {
      a[k] = axis(x[k] - reach, k);
      b[k] = axis(x[k] + reach, k);
    }
    for (int k = a[2]; k <= b[2]; ++k)
      for (int j = a[1]; j <= b[1]; ++j) {
        // Cells a[0]..b[0] of one row are contiguous.
        const int row = (k * dims_[1] + j) * dims_[0];
        for (std::int32_t e = start[row + a[0]]; e < start[row + b[0] + 1]; ++e) f(entries[e]);
      }
  }

  Vec3 lo_ = Vec3::Zero();
  double cell_ = 1.0;
  int dims_[3] = {1, 1, 1};
  // Cell c holds entries[start[c] .. start[c+1]).
  std::vector<std::int32_t> resting_start_{0, 0}, moving_start_{0, 0}, outside_start_{0, 0}, new_sleepers_start_{0, 0};
  std::vector<Entry> resting_, moving_, outside_, new_sleepers_;
  std::vector<std::int32_t> cell_of_;  // scratch of fill
};

}  // namespace packbed::rigid
