#pragma once
// Region cells: the container split by its walls into annuli (between tubes) and sectors (between
// plates), for per-cell porosity tables and for telling which cells no particle fits into.
// Cells are vertical columns over the cross-section (the walls are treated as full height).
#include <string>
#include <vector>

#include "core/scene.hpp"

namespace packbed {

struct RegionCell {
  std::string name;        // "annulus 1", "annulus 2 / sector 3", ... (1-based in names; annuli inside out, sectors by angle)
  int annulus = 0;         // 0-based, inside out
  int sector = 0;          // 0-based from the first plate angle; 0 when the annulus is not split
  double r_min = 0.0;      // [m] free inner radius (wall faces excluded; 0 for the innermost cell)
  double r_max = 0.0;      // [m] free outer radius
  double theta_min = 0.0;  // [rad] centre-line angle of the bounding plate (0 when not split)
  double theta_max = 0.0;  // [rad] (2*pi when not split); theta_max > theta_min, may exceed 2*pi
  double half_thickness = 0.0;  // of the bounding plates; their material is excluded from the cell
  double area = 0.0;       // [m^2] free cross-section area (wall material excluded)
  double max_radius = 0.0; // [m] largest sphere radius whose centre can be placed in the cell
  double plate_inner_radius = 0.0;  // [m] where the bounding plates start (plates.inner_radius)
  bool split = false;      // bounded by plates (false: a whole annulus or disk)
};

// The cells of a resolved scene: annuli inside out, each split into one sector per plate (sector k
// between plates k and k+1 by angle) unless it lies entirely inside plates.inner_radius. Areas are
// exact (closed form); they sum to the free cross-section of the container.
std::vector<RegionCell> region_cells(const Scene& scene);

// Whether the horizontal point (x, y) lies in the free part of a cell (not in wall material).
bool contains(const RegionCell& cell, double x, double y);

// Names of the cells whose max_radius is below `radius`: no sphere of that radius fits into them.
std::vector<std::string> inaccessible_cells(const std::vector<RegionCell>& cells, double radius);

}  // namespace packbed
