#pragma once
// Horizontal cross-sections of analysis regions and the exact area of a disk inside them.
// A convex piece is an annulus a_min <= rho <= a_max (about the container axis) intersected with
// half-planes n.p >= offset; a region's cross-section is a signed sum of such pieces, which covers
// annulus cells, sectors between plates (two offset half-planes) and the single-plate case (an
// annulus minus the plate's strip). The area routines are the integrand of the exact void fraction.
#include <vector>

namespace packbed::porosity {

struct HalfPlane {
  double nx = 0.0, ny = 0.0;  // unit normal pointing into the kept side
  double offset = 0.0;        // kept: nx*x + ny*y >= offset
};

struct ConvexPiece {
  double a_min = 0.0;  // [m]; 0 = no inner circle
  double a_max = 0.0;  // [m]
  std::vector<HalfPlane> half_planes;
};

struct SignedPiece {
  ConvexPiece piece;
  double sign = 1.0;
};

struct CrossSection {
  std::vector<SignedPiece> pieces;
};

// The annulus [a_min, a_max] between the centre-lines of two plates at theta_min < theta_max
// (opening at most pi), minus each plate's half-thickness: the two half-planes on the inner side
// of the plates' faces.
ConvexPiece wedge_piece(double a_min, double a_max, double theta_min, double theta_max, double half_thickness);

// Area of the intersection of two disks (radii r1, r2, centres a distance c apart).
double lens_area(double r1, double r2, double c);

// Area of the disk (centre (x, y), radius rho) inside the piece / cross-section.
double disk_area_in(const ConvexPiece& piece, double x, double y, double rho);
double disk_area_in(const CrossSection& section, double x, double y, double rho);

// Area of the piece / cross-section itself.
double area(const ConvexPiece& piece);
double area(const CrossSection& section);

// Whether (x, y) lies in the cross-section (boundary counts as inside).
bool contains(const CrossSection& section, double x, double y);

// Radii at which the topology of disk-in-piece changes for a disk centred at (x, y): tangencies to
// each circle and line, passage through each vertex. The exact integrator splits its z range there.
void critical_radii(const ConvexPiece& piece, double x, double y, std::vector<double>& out);

// Quick classification of the disk of radius rho at (x, y): +1 wholly inside the piece, -1 wholly
// outside, 0 cut by its boundary (conservative: 0 is always safe).
int classify_disk(const ConvexPiece& piece, double x, double y, double rho);

}  // namespace packbed::porosity
