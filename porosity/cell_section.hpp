#pragma once
// The cross-section of a region cell (geometry/region_cells.hpp) as signed convex pieces, so the exact
// integrator can measure spheres in it.
#include "geometry/region_cells.hpp"
#include "porosity/cross_section.hpp"

namespace packbed::porosity {

// Free part of the cell: the annulus [r_min, r_max], and for a split cell the wedge between the two
// bounding plates' centre-lines minus each plate's solid {u >= plate_inner_radius, |v| <= h}.
// With plates from the axis (inner radius 0) and at most a half-turn between them, the free wedge is
// just the two half-planes beyond the plate faces. With plates starting off the axis the free set is
// not convex; inside the wedge W it is W ∩ (A0 ∪ B0) ∩ (A1 ∪ B1) with A = beyond the face and
// B = before the plate's inner edge, expanded by inclusion-exclusion into nine convex pieces.
// A single plate (a full turn) is the annulus minus the plate's strip.
CrossSection cell_section(const RegionCell& cell);

}  // namespace packbed::porosity
