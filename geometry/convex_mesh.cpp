#include "geometry/convex_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

namespace packbed {
namespace {

using Edge = std::pair<std::int32_t, std::int32_t>;

}  // namespace

TriangleMesh unit_icosphere(int subdivisions) {
  const double p = (1.0 + std::sqrt(5.0)) / 2.0;
  TriangleMesh m;
  for (const Vec3& v : {Vec3(-1, p, 0), Vec3(1, p, 0), Vec3(-1, -p, 0), Vec3(1, -p, 0), Vec3(0, -1, p),
                        Vec3(0, 1, p), Vec3(0, -1, -p), Vec3(0, 1, -p), Vec3(p, 0, -1), Vec3(p, 0, 1),
                        Vec3(-p, 0, -1), Vec3(-p, 0, 1)})
    m.vertices.push_back(v.normalized());
  m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int level = 0; level < subdivisions; ++level) {
    std::map<Edge, std::int32_t> midpoint;  // shared by the two triangles of an edge: no cracks
    auto middle = [&](std::int32_t a, std::int32_t b) {
      const Edge key = std::minmax(a, b);
      auto [it, fresh] = midpoint.try_emplace(key, static_cast<std::int32_t>(m.vertices.size()));
      if (fresh) m.vertices.push_back((m.vertices[a] + m.vertices[b]).normalized());
      return it->second;
    };
    std::vector<std::array<std::int32_t, 3>> finer;
    finer.reserve(4 * m.triangles.size());
    for (const auto& t : m.triangles) {
      const std::int32_t ab = middle(t[0], t[1]), bc = middle(t[1], t[2]), ca = middle(t[2], t[0]);
      finer.push_back({t[0], ab, ca});
      finer.push_back({t[1], bc, ab});
      finer.push_back({t[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    m.triangles = std::move(finer);
  }
  return m;
}

namespace {

// A convex body as polygon faces while it is being cut: a cut face stays one polygon, so later cuts
// clip it as a whole and the result is triangulated once at the end.
struct Polygon {
  std::vector<std::int32_t> corners;
  bool lid = false;  // a face a cut made (large, fanned from its centroid)
};
struct PolygonMesh {
  std::vector<Vec3> vertices;
  std::vector<Polygon> faces;
};

// The hole a cut leaves is bounded by the directed edges that no face traverses the other way;
// its lid runs round them backwards. The section of a convex body is convex: one loop.
std::vector<std::int32_t> hole_lid(const PolygonMesh& m) {
  std::map<Edge, int> directed;
  for (const Polygon& f : m.faces)
    for (std::size_t k = 0; k < f.corners.size(); ++k)
      directed[{f.corners[k], f.corners[(k + 1) % f.corners.size()]}] = 1;
  std::map<std::int32_t, std::int32_t> lid_next;  // lid edge b -> a for each open edge a -> b
  for (const auto& [edge, unused] : directed)
    if (!directed.count({edge.second, edge.first})) lid_next[edge.second] = edge.first;
  std::vector<std::int32_t> lid;
  if (lid_next.empty()) return lid;
  const std::int32_t start = lid_next.begin()->first;
  for (std::int32_t v = start;;) {
    lid.push_back(v);
    v = lid_next.at(v);
    if (v == start) break;
    if (lid.size() > lid_next.size()) throw std::logic_error("cut_by_planes: the section is not one loop");
  }
  return lid;
}

void cut(PolygonMesh& m, const CutPlane& plane, double eps) {
  std::vector<double> s(m.vertices.size());
  bool beyond = false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    s[i] = plane.normal.dot(m.vertices[i]) - plane.offset;
    beyond = beyond || s[i] > eps;
  }
  if (!beyond) return;
  // Vertices within eps of the plane count as on it (kept, and part of the lid), so a plane through a
  // vertex makes no sliver edge.
  auto kept = [&](std::int32_t v) { return s[v] <= eps; };
  std::map<Edge, std::int32_t> crossing;  // one new vertex per crossed edge, shared by both faces
  auto section_point = [&](std::int32_t a, std::int32_t b) {
    const Edge key = std::minmax(a, b);
    auto [it, fresh] = crossing.try_emplace(key, static_cast<std::int32_t>(m.vertices.size()));
    if (fresh) {
      // Computed from the ordered edge, so both faces get the same point bit for bit.
      const double t = s[key.first] / (s[key.first] - s[key.second]);
      m.vertices.push_back(m.vertices[key.first] + t * (m.vertices[key.second] - m.vertices[key.first]));
    }
    return it->second;
  };
  std::vector<Polygon> faces;
  for (const Polygon& f : m.faces) {
    Polygon clipped{{}, f.lid};
    const std::size_t n = f.corners.size();
    for (std::size_t k = 0; k < n; ++k) {
      const std::int32_t a = f.corners[k], b = f.corners[(k + 1) % n];
      if (kept(a)) clipped.corners.push_back(a);
      const std::int32_t inside = kept(a) ? a : b;
      if (kept(a) != kept(b) && s[inside] < -eps) clipped.corners.push_back(section_point(a, b));
    }
    if (clipped.corners.size() >= 3) faces.push_back(std::move(clipped));
  }
  m.faces = std::move(faces);
  Polygon lid{hole_lid(m), true};
  if (lid.corners.size() >= 3) m.faces.push_back(std::move(lid));
}

// Triangles of the kept faces, unused vertices dropped. A lid (many vertices, some possibly in a
// line) is fanned from its centroid so no triangle is degenerate; the rest from their first corner.
TriangleMesh triangulate(const PolygonMesh& m) {
  TriangleMesh out;
  std::vector<std::int32_t> index(m.vertices.size(), -1);
  auto use = [&](std::int32_t v) {
    if (index[v] < 0) {
      index[v] = static_cast<std::int32_t>(out.vertices.size());
      out.vertices.push_back(m.vertices[v]);
    }
    return index[v];
  };
  for (const Polygon& face : m.faces) {
    const std::vector<std::int32_t>& f = face.corners;
    if (!face.lid) {
      const std::int32_t a = use(f[0]);
      for (std::size_t k = 1; k + 1 < f.size(); ++k) out.triangles.push_back({a, use(f[k]), use(f[k + 1])});
      continue;
    }
    Vec3 centroid = Vec3::Zero();
    for (std::int32_t v : f) centroid += m.vertices[v];
    const auto c = static_cast<std::int32_t>(out.vertices.size());
    out.vertices.push_back(centroid / static_cast<double>(f.size()));
    for (std::size_t k = 0; k < f.size(); ++k) out.triangles.push_back({c, use(f[k]), use(f[(k + 1) % f.size()])});
  }
  return out;
}

}  // namespace

std::size_t icosphere_triangles(int subdivisions) { return std::size_t{20} << (2 * subdivisions); }

TriangleMesh placed(const TriangleMesh& unit, const Vec3& centre, double radius) {
  TriangleMesh m = unit;
  for (Vec3& v : m.vertices) v = centre + radius * v;
  return m;
}

TriangleMesh icosphere(const Vec3& centre, double radius, int subdivisions) {
  return placed(unit_icosphere(subdivisions), centre, radius);
}

TriangleMesh cut_by_planes(const TriangleMesh& convex, const std::vector<CutPlane>& planes) {
  if (planes.empty()) return convex;
  PolygonMesh m;
  m.vertices = convex.vertices;
  for (const auto& t : convex.triangles) m.faces.push_back({{t[0], t[1], t[2]}, false});
  double size = 0.0;
  for (const Vec3& v : m.vertices) size = std::max(size, (v - m.vertices.front()).norm());
  for (const CutPlane& p : planes) cut(m, p, 1e-9 * size);
  return triangulate(m);
}

TriangleMesh cylinder_between(const Vec3& a, const Vec3& b, double radius, int segments) {
  const Vec3 e = (b - a).normalized();
  // u, w, e right-handed, so the side triangles below face outwards.
  const Vec3 u = (std::abs(e.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(e).normalized();
  const Vec3 w = e.cross(u);
  TriangleMesh m;
  const auto n = static_cast<std::int32_t>(segments);
  for (const Vec3& end : {a, b})
    for (std::int32_t k = 0; k < n; ++k) {
      const double phi = 2 * M_PI * k / n;
      m.vertices.push_back(end + radius * (std::cos(phi) * u + std::sin(phi) * w));
    }
  m.vertices.push_back(a);
  m.vertices.push_back(b);
  const std::int32_t ca = 2 * n, cb = 2 * n + 1;
  for (std::int32_t k = 0; k < n; ++k) {
    const std::int32_t k1 = (k + 1) % n;
    m.triangles.push_back({k, k1, n + k1});
    m.triangles.push_back({k, n + k1, n + k});
    m.triangles.push_back({ca, k1, k});
    m.triangles.push_back({cb, n + k, n + k1});
  }
  return m;
}

}  // namespace packbed
