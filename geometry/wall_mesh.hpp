#pragma once
// The walls of a WallSet as named triangle surfaces, for a CFD mesher (snappyHexMesh or a commercial
// one): one surface per wall, built from the wall's own dimensions (geometry/wall.hpp).
//
// - The container: `outer` (the cylinder face), `floor` (z = 0) and `top` (z = height, the open top,
//   an outlet or inlet for the flow) are open patches that together close the fluid domain; their
//   triangles face out of it.
// - A thick tube or plate is a closed solid (triangles facing out of the wall material).
// - A volume-less tube or plate is one open sheet: a zero-thickness wall cannot bound a volume, so it
//   is a two-sided patch (a baffle in snappyHexMesh terms); its triangles face +r (tube) or +v (plate).
//
// Cylinders are regular polygons of `segments` sides placed so that no face enters the fluid: faces
// the fluid sees from inside (the outer wall, a tube's inner face, the floor and top discs) are
// circumscribed about the true circle, faces it sees from outside (a tube's outer face) inscribed. A
// packing that touches a wall then never overlaps the meshed wall. A volume-less tube has fluid on
// both sides; its vertices lie on the circle.
#include <string>
#include <vector>

#include "geometry/triangle_mesh.hpp"
#include "geometry/wall_set.hpp"

namespace packbed {

struct WallSurface {
  std::string name;   // outer, floor, top, tube_1 .. (inside out), plate_1 .. (by angle)
  std::string wall;   // describe(wall) for reports
  TriangleMesh mesh;
  bool closed = false;  // a solid; else an open patch
};

std::vector<WallSurface> wall_surfaces(const WallSet& walls, int segments);

// Radius of the polygon vertices for a circle of radius r that the fluid sees from inside
// (circumscribed polygon: its edges touch the circle).
double circumscribed_radius(double r, int segments);

}  // namespace packbed
