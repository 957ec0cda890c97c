#pragma once
// Levelling, the first stage of the analysis: the height of the bed's free surface, and for every
// region cell whether it has filled up to it.
//
// Cells fill at different rates. A cell that admits every particle size ("bulk cell") fills like the
// open bed; a narrow cell that admits only the smaller sizes (the wedges round the axis with many
// plates, tight annuli) receives only part of the stream and lags behind. The paper levelled "according
// to the height of the lowest annular region" and dropped the innermost region where it "became too
// small for the spheres to enter"; here every cell gets its own level:
// - Bed level: square columns `column_width` wide over the cross-section; a column's top is the
//   highest sphere top (z + r) among the spheres centred in it, and the level is the lowest top over
//   the columns wholly inside the outer wall's face that meet no slow cell and hold one of the largest
//   tenth of the particles (by number; the narrow inner end of a wedge admits only small ones even in
//   a cell that admits all). With one particle size and no slow cell this is the lowest non-empty
//   column top over the whole cross-section.
// - Bulk cells: those whose max_radius reaches the largest particle radius (when no cell does, those
//   with the largest max_radius). Slow cells: the other cells some particle fits into.
// - Slow cell level: the cell cut into polar patches about `column_width` on a side (one ring when the
//   cell is narrower, one patch per ring when it is shorter); the lowest non-empty patch top, 0 when
//   the cell holds no sphere.
// A slow cell is under-filled when its own levelled top (its level minus the largest radius it admits)
// is below the bed's (the level minus the largest radius): its porosity is then taken up to its own
// top and it is left out of the control windows (see analysis.hpp).
#include <vector>

#include "core/packing.hpp"
#include "geometry/region_cells.hpp"
#include "geometry/wall_set.hpp"
#include "porosity/cell_index.hpp"

namespace packbed::porosity {

struct CellLevel {
  bool accessible = true;        // some particle fits (max_radius >= smallest particle radius)
  bool admits_all_sizes = true;  // bulk cell: its level sets the bed's
  double level = 0.0;            // [m] slow cells only (bulk cells: the bed level)
  double top = 0.0;              // [m] level minus the largest radius the cell admits
  bool under_filled = false;     // slow cell whose top is below the bed span's top
};

struct BedLevel {
  double level = 0.0;         // [m]
  double column_width = 0.0;  // [m]
  int columns = 0;            // columns that set the level
  double level_x = 0.0, level_y = 0.0;  // centre of the column that set it [m]
  std::vector<CellLevel> cells;         // one per region cell, in the index's order
};

// `min_radius`, `max_radius`: of the packing's particles.
BedLevel level_bed(const Packing& packing, const CellIndex& cells, const WallSet& walls, double column_width,
                   double min_radius, double max_radius);

}  // namespace packbed::porosity
