#pragma once
// Closed convex bodies as triangle meshes, for particle-resolved CFD: spheres (icospheres), spheres
// flattened by planes (the "caps" contact treatment), and cylinders between two points ("bridges").
// Every mesh here is closed and consistently oriented (outwards).
#include <vector>

#include "core/vec.hpp"
#include "geometry/triangle_mesh.hpp"

namespace packbed {

// The half-space normal . x <= offset, with `normal` a unit vector: what a cut keeps.
struct CutPlane {
  Vec3 normal;
  double offset = 0.0;
};

// The icosahedron with each face split into 4^subdivisions triangles, vertices on the sphere: an
// inscribed polyhedron (its volume is below the sphere's, see icosphere_triangles for the count).
TriangleMesh icosphere(const Vec3& centre, double radius, int subdivisions);
std::size_t icosphere_triangles(int subdivisions);  // 20 * 4^subdivisions
// The same around the origin with radius 1, and a copy of a unit body scaled and moved: a bed builds
// the unit sphere once and places it for every particle.
TriangleMesh unit_icosphere(int subdivisions);
TriangleMesh placed(const TriangleMesh& unit, const Vec3& centre, double radius);

// A closed convex mesh cut by half-spaces: every plane that crosses it removes what lies beyond and
// closes the hole with a flat polygon face. The result is closed and convex again.
TriangleMesh cut_by_planes(const TriangleMesh& convex, const std::vector<CutPlane>& planes);

// A closed cylinder (a prism over a regular polygon with `segments` sides, vertices on the circle)
// from a to b.
TriangleMesh cylinder_between(const Vec3& a, const Vec3& b, double radius, int segments);

}  // namespace packbed
