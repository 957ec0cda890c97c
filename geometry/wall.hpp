#pragma once
// Wall shapes: a closed set of solids, each answering closest-point queries for sphere centres.
// Every wall is a solid (possibly of zero thickness); a sphere of radius r centred at x touches or
// overlaps a wall when closest_point(wall, x).distance <= r. Faces, rims and edges all come out of the
// same clamp-to-solid query, so packers and porosity never special-case them.
#include <string>
#include <variant>

#include "core/vec.hpp"

namespace packbed {

// The floor: solid z <= 0.
struct Floor {};

// The container's cylinder: solid r >= radius (the wall's inside face is at `radius`).
struct OuterWall {
  double radius = 0.0;
};

// A concentric tube: solid r_inner <= r <= r_outer, 0 <= z <= z_top. r_inner == r_outer is a
// volume-less tube (both faces active, a sharp circular rim at z_top).
struct Tube {
  double r_inner = 0.0;
  double r_outer = 0.0;
  double z_top = 0.0;
};

// A radial plate at `angle` from +x: in its frame (u along the plate, v across it, z up) the solid
// r_inner <= u <= r_outer, |v| <= half_thickness, 0 <= z <= z_top. half_thickness == 0 is volume-less.
struct Plate {
  double angle = 0.0;
  double r_inner = 0.0;
  double r_outer = 0.0;
  double half_thickness = 0.0;
  double z_top = 0.0;
};

using Wall = std::variant<Floor, OuterWall, Tube, Plate>;

// The point of the wall solid closest to x, the unit normal from that point towards x, and the
// signed distance: a sphere of radius r at x overlaps the wall by r - distance along `normal`, which
// is the direction that pushes it out (the contact normal for the force on the sphere).
// Outside a solid, point/normal/distance are the Euclidean closest point; faces, rims and edges all
// come from the same clamp. Inside a thick tube or plate the distance is minus the depth below the
// nearest free face, and the normal is that face's outward normal: faces resting on the floor (the
// bottom of tubes and plates) and a plate's outer end (it meets the outer wall) are not ways out.
// Exactly on a volume-less wall the distance is 0 and the normal is its outer (tube) or +v (plate)
// face normal.
struct WallPoint {
  Vec3 point;
  Vec3 normal;
  double distance = 0.0;
};

WallPoint closest_point(const Wall& wall, const Vec3& x);
double signed_distance(const Wall& wall, const Vec3& x);

// Human-readable name for messages and reports, e.g. "tube 2 (r = 0.0240 m)".
std::string describe(const Wall& wall);

}  // namespace packbed
