#pragma once
// A plain triangle mesh, the hand-over from the mesh builders (geometry/convex_mesh, wall_mesh) to
// the STL writer (report/stl_writer). Triangles list their vertices counter-clockwise seen from the
// side the normal points to (right-hand rule); for a closed body that is outwards.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>  // cross

#include "core/vec.hpp"

namespace packbed {

struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<std::int32_t, 3>> triangles;
  std::size_t size() const { return triangles.size(); }
};

// Adds `part`'s triangles (and vertices) to `mesh`; bodies stay separate (no vertex is shared).
void append(TriangleMesh& mesh, const TriangleMesh& part);

// Unit normal of triangle t (zero for a degenerate triangle).
Vec3 triangle_normal(const TriangleMesh& mesh, std::size_t t);

// Volume enclosed by a closed, consistently oriented mesh (divergence theorem: the sum of the signed
// tetrahedra from the origin). Positive when the triangles face outwards; meaningless when open.
double enclosed_volume(const TriangleMesh& mesh);

}  // namespace packbed
