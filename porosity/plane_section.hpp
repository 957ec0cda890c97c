#pragma once
// Plane sections of a packed bed, the data of the cross-section figures (report/slice_svg.hpp):
// - horizontal, at height z: the disc where each sphere meets the plane (radius sqrt(r^2 - (z - zc)^2)),
//   the wall material in the plane, and each region cell's porosity in that plane (the area fraction
//   of void in the cell's free area, the same cross-sections the exact volume integrates over z);
// - vertical, through the axis at an angle: the discs where spheres meet that plane and the walls as
//   rectangles.
// Every sphere of the packing is cut, including those above the level (a picture shows what is
// there). Cells are the analysis's (walls treated as full height); the walls drawn are the geometry
// layer's solids, so a tube or plate shorter than the plane's height is not in it.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/packing.hpp"
#include "core/scene.hpp"
#include "porosity/analysis.hpp"

namespace packbed::porosity {

// A sphere cut by the plane: the disc's centre in the plane's coordinates (horizontal: x, y;
// vertical: s along the plane's trace, z) and its radius [m].
struct SectionDisc {
  std::int32_t sphere = 0;     // index in the packing
  double u = 0.0, v = 0.0;
  double radius = 0.0;
  std::size_t size_class = 0;  // the scene's size class nearest the sphere's diameter
};

// Wall material in a horizontal plane. Rings: the outer wall (from its face outwards, as thick as the
// tubes, docs/design.md "Container and walls") and the tubes; r_inner == r_outer is volume-less.
struct WallRing {
  double r_inner = 0.0, r_outer = 0.0;
};

// A plate in a horizontal plane: in its frame (u along, v across), u_min <= u <= u_max, |v| <= half_thickness.
struct WallStrip {
  double angle = 0.0;
  double u_min = 0.0, u_max = 0.0;
  double half_thickness = 0.0;
};

// One region cell in a horizontal plane.
struct CellCut {
  std::size_t cell = 0;     // index into region_cells(scene)
  double free_area = 0.0;   // [m^2] the cell's free cross-section
  double solid_area = 0.0;  // [m^2] of the discs inside it (wall material excluded)
  double porosity = 0.0;    // 1 - solid / free
  double label_x = 0.0, label_y = 0.0;  // a point inside the cell for its label [m]
  double label_room = 0.0;  // [m] the cell's width there: the smaller of its radial and its angular width
};

struct HorizontalSection {
  double z = 0.0;
  double outer_face = 0.0;  // [m]
  std::vector<SectionDisc> discs;  // in packing order
  std::vector<WallRing> rings;
  std::vector<WallStrip> plates;
  std::vector<CellCut> cells;      // in region_cells order
  double free_area = 0.0, solid_area = 0.0;  // sums over the cells
  double porosity = 0.0;           // 1 - solid / free over the whole plane
};

// Wall material in the vertical plane: s_min <= s <= s_max, z_min <= z <= z_max (a zero extent is a
// volume-less wall, or the floor at z = 0).
struct WallRect {
  double s_min = 0.0, s_max = 0.0, z_min = 0.0, z_max = 0.0;
};

struct VerticalSection {
  double angle = 0.0;       // [rad] of the plane's trace from +x; s > 0 towards that angle
  double outer_face = 0.0;  // [m]
  double height = 0.0;      // container height [m]
  std::vector<SectionDisc> discs;  // in packing order
  std::vector<WallRect> walls;
};

// The middle of the levelled bed span the analysis measured over (porosity/analysis.hpp).
double mid_bed(const AnalysisReport& analysis);

// The default vertical plane: angle 0 (the plane y = 0) without plates; with m plates half a sector
// past plate 0 when m is even, a quarter when odd, so that neither half of the plane runs inside a plate.
double default_section_angle(const Scene& scene);

HorizontalSection horizontal_section(const Packing& packing, const Scene& scene, double z);
VerticalSection vertical_section(const Packing& packing, const Scene& scene, double angle);

}  // namespace packbed::porosity
