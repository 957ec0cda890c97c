#pragma once
// D'/d, the gap between walls over the particle diameter: per cell (the diameter of the largest circle
// inscribed in it) and for a whole design (the free-area weighted mean over the cells particles can
// enter). One owner for the analysis, the sweep's records and `packbed estimate`.
#include <vector>

#include "core/scene.hpp"
#include "geometry/region_cells.hpp"

namespace packbed::porosity {

// D' [m] of a cell: the annulus width, the innermost cylinder's diameter, or a sector's inscribed
// circle (twice the largest centre-placeable radius).
double cell_gap(const RegionCell& cell);

struct CellGap {
  double area = 0.0;        // free cross-section [m^2]
  double gap_over_d = 0.0;  // D'/d
  bool accessible = true;   // some particle fits
};

// Free-area weighted mean of the accessible cells' D'/d; `D_over_d` when no cell is accessible. For
// concentric inserts alone every cell has the same gap, D' = D/(2n+1) - t.
double design_gap_over_d(const std::vector<CellGap>& cells, double D_over_d);

// The same before anything is packed: the scene plan's cells, d = the number-mean diameter of the size
// distribution (a packing's drawn mean differs from it by the sampling noise only), a cell accessible
// when it admits some size. `scene` is resolved.
double planned_gap_over_d(const Scene& scene);

}  // namespace packbed::porosity
