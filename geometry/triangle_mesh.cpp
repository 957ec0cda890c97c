#include "geometry/triangle_mesh.hpp"

namespace packbed {

void append(TriangleMesh& mesh, const TriangleMesh& part) {
  const auto offset = static_cast<std::int32_t>(mesh.vertices.size());
  mesh.vertices.insert(mesh.vertices.end(), part.vertices.begin(), part.vertices.end());
  // No reserve(size + part): exact reserves on every append defeat the vector's geometric growth and
  // make appending n bodies quadratic.
  for (const auto& t : part.triangles) mesh.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

Vec3 triangle_normal(const TriangleMesh& mesh, std::size_t t) {
  const auto& tri = mesh.triangles[t];
  const Vec3& a = mesh.vertices[tri[0]];
  const Vec3 n = (mesh.vertices[tri[1]] - a).cross(mesh.vertices[tri[2]] - a);
  const double length = n.norm();
  return length > 0 ? Vec3(n / length) : Vec3::Zero();
}

double enclosed_volume(const TriangleMesh& mesh) {
  // Relative to the first vertex rather than the origin: a small body far from the origin would
  // otherwise lose digits to cancellation.
  if (mesh.vertices.empty()) return 0.0;
  const Vec3 o = mesh.vertices.front();
  double six_v = 0.0;
  for (const auto& t : mesh.triangles)
    six_v += (mesh.vertices[t[0]] - o).dot((mesh.vertices[t[1]] - o).cross(mesh.vertices[t[2]] - o));
  return six_v / 6.0;
}

}  // namespace packbed
