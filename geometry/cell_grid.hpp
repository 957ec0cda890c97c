#pragma once
// A uniform cell grid (spatial hash) over a box, for sphere neighbour queries in both packers and
// the porosity layer. Cells are cubes of edge `cell_size`; indices outside the box are clamped to the
// boundary cells, so points may stray slightly outside without being lost.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/vec.hpp"

namespace packbed {

// Cells per axis for a grid over a box of size `extent` with cells of about `cell`, capped at
// 4 n + 64 cells for n spheres: a sphere flown far away widens the cells (the longest axis halved
// until the grid fits) instead of allocating an enormous grid. `round_up`: counts from ceil (the
// caller then widens the cells to cover the box) or from floor (cells at least `cell` wide).
inline std::array<int, 3> capped_cell_counts(const Vec3& extent, double cell, std::size_t n, bool round_up) {
  const double max_cells = 4.0 * static_cast<double>(n) + 64.0;
  auto rounded = [round_up](double v) { return std::max(1.0, round_up ? std::ceil(v) : std::floor(v)); };
  double count[3];
  for (int k = 0; k < 3; ++k) count[k] = rounded(extent[k] / cell);
  while (count[0] * count[1] * count[2] > max_cells) {
    const int k = static_cast<int>(std::max_element(count, count + 3) - count);
    count[k] = rounded(count[k] / 2);
  }
  return {static_cast<int>(count[0]), static_cast<int>(count[1]), static_cast<int>(count[2])};
}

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
