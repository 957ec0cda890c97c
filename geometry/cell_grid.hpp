#pragma once
// A uniform cell grid (spatial hash) over a box, for sphere neighbour queries in both packers and
// the porosity layer. Cells are cubes of edge `cell_size`; indices outside the box are clamped to the
// boundary cells, so points may stray slightly outside without being lost.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/vec.hpp"

namespace packbed {

class CellGrid {
 public:
  CellGrid() = default;
  CellGrid(const Vec3& lo, const Vec3& hi, double cell_size) { reset(lo, hi, cell_size); }

  void reset(const Vec3& lo, const Vec3& hi, double cell_size) {
    lo_ = lo;
    inv_ = 1.0 / cell_size;
    for (int k = 0; k < 3; ++k)
      n_[k] = std::max(1, static_cast<int>(std::ceil((hi[k] - lo[k]) * inv_)));
    cells_.assign(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2], {});
  }

  void clear() {
    for (auto& c : cells_) c.clear();
  }

  void insert(std::int32_t id, const Vec3& x) { cells_[flat(coord(x))].push_back(id); }

  // Calls f(id) for every id stored in a cell that overlaps the box [x - reach, x + reach]
  // (a superset of the ids within `reach` of x; callers test the exact distance).
  template <class F>
  void for_each_candidate(const Vec3& x, double reach, F&& f) const {
    int a[3], b[3];
    for (int k = 0; k < 3; ++k) {
      a[k] = axis(x[k] - reach, k);
      b[k] = axis(x[k] + reach, k);
    }
    for (int i = a[0]; i <= b[0]; ++i)
      for (int j = a[1]; j <= b[1]; ++j)
        for (int l = a[2]; l <= b[2]; ++l)
          for (std::int32_t id : cells_[flat({i, j, l})]) f(id);
  }

  int cells_along(int k) const { return n_[k]; }

 private:
  struct Coord {
    int i, j, k;
  };
  int axis(double v, int k) const {
    // Clamp before the cast: a point far outside the box must not overflow int.
    const double c = std::clamp(std::floor((v - lo_[k]) * inv_), 0.0, static_cast<double>(n_[k] - 1));
    return static_cast<int>(c);
  }
  Coord coord(const Vec3& x) const { return {axis(x[0], 0), axis(x[1], 1), axis(x[2], 2)}; }
  std::size_t flat(Coord c) const {
    return (static_cast<std::size_t>(c.k) * n_[1] + c.j) * n_[0] + c.i;
  }

  Vec3 lo_ = Vec3::Zero();
  double inv_ = 1.0;
  int n_[3] = {1, 1, 1};
  std::vector<std::vector<std::int32_t>> cells_;
};

}  // namespace packbed
