#pragma once
// Region cells: the container split by its walls into annuli (between tubes) and sectors (between
// plates), for per-cell porosity tables and for telling which cells no particle fits into.
#include <string>
#include <vector>

#include "core/scene.hpp"

namespace packbed {

struct RegionCell {
  std::string name;        // "annulus 1", "annulus 2 / sector 3", ... (annuli inside out, sectors by angle)
  int annulus = 0;         // 0-based, inside out
  int sector = 0;          // 0-based from +x; 0 when there are no plates
  double r_min = 0.0;      // [m] free inner radius (wall faces excluded)
  double r_max = 0.0;      // [m] free outer radius
  double theta_min = 0.0;  // [rad] centre-line angle of the bounding plate (0 with no plates)
  double theta_max = 0.0;  // [rad] (2*pi with no plates)
  double half_thickness = 0.0;  // of the bounding plates; their material is excluded from the cell
  double area = 0.0;       // [m^2] free cross-section area (wall material excluded)
  double max_radius = 0.0; // [m] largest sphere radius whose centre can be placed in the cell
};

std::vector<RegionCell> region_cells(const Scene& scene);

// Whether the horizontal point (x, y) lies in the free part of a cell.
bool contains(const RegionCell& cell, double x, double y);

}  // namespace packbed
