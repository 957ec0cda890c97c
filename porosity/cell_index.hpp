#pragma once
// Which region cell a horizontal point lies in: the annulus by binary search on radius, the sector by
// angle, then the geometry layer's exact membership test (plate material belongs to no cell).
#include <vector>

#include "geometry/region_cells.hpp"

namespace packbed::porosity {

class CellIndex {
 public:
  explicit CellIndex(std::vector<RegionCell> cells);
  // Index into cells(), or -1 in wall material / outside the container.
  int locate(double x, double y) const;
  const std::vector<RegionCell>& cells() const { return cells_; }

 private:
  struct Annulus {
    double r_min, r_max;
    int first, count;  // cells of this annulus, by sector
  };
  std::vector<RegionCell> cells_;
  std::vector<Annulus> annuli_;
};

}  // namespace packbed::porosity
