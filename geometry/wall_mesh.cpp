#include "geometry/wall_mesh.hpp"

#include <cmath>

namespace packbed {
namespace {

// Polygon vertex k of `segments` at radius r and height z; the first vertex on +x for every ring,
// so rings line up and output does not depend on anything but the dimensions.
Vec3 ring_point(double r, int k, int segments, double z) {
  const double phi = 2 * M_PI * k / segments;
  return {r * std::cos(phi), r * std::sin(phi), z};
}

// A ring of quads between z0 and z1 at radius r, facing +r (outwards) or -r.
void add_cylinder_side(TriangleMesh& m, double r, double z0, double z1, int segments, bool outwards) {
  const auto base = static_cast<std::int32_t>(m.vertices.size());
  for (int k = 0; k < segments; ++k) {
    m.vertices.push_back(ring_point(r, k, segments, z0));
    m.vertices.push_back(ring_point(r, k, segments, z1));
  }
  for (int k = 0; k < segments; ++k) {
    const std::int32_t a = base + 2 * k, b = base + 2 * ((k + 1) % segments);  // bottom corners
    if (outwards) {
      m.triangles.push_back({a, b, b + 1});
      m.triangles.push_back({a, b + 1, a + 1});
    } else {
      m.triangles.push_back({a, b + 1, b});
      m.triangles.push_back({a, a + 1, b + 1});
    }
  }
}

// An annulus r0 < r1 (r0 = 0: a disc fanned from the centre) at height z, facing +z or -z.
void add_annulus(TriangleMesh& m, double r0, double r1, double z, int segments, bool up) {
  const auto base = static_cast<std::int32_t>(m.vertices.size());
  auto emit = [&](std::int32_t a, std::int32_t b, std::int32_t c) {
    if (up) m.triangles.push_back({a, b, c});
    else m.triangles.push_back({a, c, b});
  };
  if (r0 == 0.0) {
    m.vertices.push_back({0, 0, z});
    for (int k = 0; k < segments; ++k) m.vertices.push_back(ring_point(r1, k, segments, z));
    for (int k = 0; k < segments; ++k) emit(base, base + 1 + k, base + 1 + (k + 1) % segments);
    return;
  }
  for (int k = 0; k < segments; ++k) {
    m.vertices.push_back(ring_point(r0, k, segments, z));
    m.vertices.push_back(ring_point(r1, k, segments, z));
  }
  for (int k = 0; k < segments; ++k) {
    const std::int32_t a = base + 2 * k, b = base + 2 * ((k + 1) % segments);  // inner corners
    emit(a, a + 1, b + 1);
    emit(a, b + 1, b);
  }
}

void add_quad(TriangleMesh& m, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const auto base = static_cast<std::int32_t>(m.vertices.size());
  m.vertices.insert(m.vertices.end(), {a, b, c, d});
  m.triangles.push_back({base, base + 1, base + 2});
  m.triangles.push_back({base, base + 2, base + 3});
}

TriangleMesh tube_mesh(const Tube& t, int segments) {
  TriangleMesh m;
  if (t.r_inner == t.r_outer) {
    add_cylinder_side(m, t.r_inner, 0.0, t.z_top, segments, true);
    return m;
  }
  const double r_in = circumscribed_radius(t.r_inner, segments), r_out = t.r_outer;
  add_cylinder_side(m, r_out, 0.0, t.z_top, segments, true);
  add_cylinder_side(m, r_in, 0.0, t.z_top, segments, false);
  add_annulus(m, r_in, r_out, t.z_top, segments, true);
  add_annulus(m, r_in, r_out, 0.0, segments, false);
  return m;
}

// The plate in its frame: u along it, v across, z up; corners listed counter-clockwise seen from
// outside the box.
TriangleMesh plate_mesh(const Plate& p) {
  const Vec3 eu(std::cos(p.angle), std::sin(p.angle), 0), ev(-eu.y(), eu.x(), 0), ez(0, 0, 1);
  auto at = [&](double u, double v, double z) -> Vec3 { return u * eu + v * ev + z * ez; };
  const double u0 = p.r_inner, u1 = p.r_outer, h = p.half_thickness, z1 = p.z_top;
  TriangleMesh m;
  if (h == 0.0) {  // one sheet facing +v
    add_quad(m, at(u0, 0, 0), at(u0, 0, z1), at(u1, 0, z1), at(u1, 0, 0));
    return m;
  }
  add_quad(m, at(u0, h, 0), at(u0, h, z1), at(u1, h, z1), at(u1, h, 0));        // +v
  add_quad(m, at(u0, -h, 0), at(u1, -h, 0), at(u1, -h, z1), at(u0, -h, z1));    // -v
  add_quad(m, at(u0, -h, z1), at(u1, -h, z1), at(u1, h, z1), at(u0, h, z1));    // top
  add_quad(m, at(u0, -h, 0), at(u0, h, 0), at(u1, h, 0), at(u1, -h, 0));        // bottom
  add_quad(m, at(u0, -h, 0), at(u0, -h, z1), at(u0, h, z1), at(u0, h, 0));      // inner end
  add_quad(m, at(u1, -h, 0), at(u1, h, 0), at(u1, h, z1), at(u1, -h, z1));      // outer end
  return m;
}

}  // namespace

double circumscribed_radius(double r, int segments) { return r / std::cos(M_PI / segments); }

std::vector<WallSurface> wall_surfaces(const WallSet& walls, int segments) {
  std::vector<WallSurface> out;
  const double rc = circumscribed_radius(walls.radius, segments);
  int tubes = 0, plates = 0;
  for (const Wall& wall : walls.walls) {
    WallSurface s;
    s.wall = describe(wall);
    if (std::holds_alternative<Floor>(wall)) {
      s.name = "floor";
      add_annulus(s.mesh, 0.0, rc, 0.0, segments, false);
    } else if (std::holds_alternative<OuterWall>(wall)) {
      s.name = "outer";
      add_cylinder_side(s.mesh, rc, 0.0, walls.height, segments, true);
    } else if (const auto* t = std::get_if<Tube>(&wall)) {
      s.name = "tube_" + std::to_string(++tubes);
      s.mesh = tube_mesh(*t, segments);
      s.closed = t->r_inner < t->r_outer;
    } else if (const auto* p = std::get_if<Plate>(&wall)) {
      s.name = "plate_" + std::to_string(++plates);
      s.mesh = plate_mesh(*p);
      s.closed = p->half_thickness > 0;
    }
    out.push_back(std::move(s));
  }
  WallSurface top;
  top.name = "top";
  top.wall = "open top (z = " + std::to_string(walls.height) + " m)";
  add_annulus(top.mesh, 0.0, rc, walls.height, segments, true);
  out.push_back(std::move(top));
  return out;
}

}  // namespace packbed
