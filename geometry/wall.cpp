#include "geometry/wall.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace packbed {
namespace {

// Unit radial direction of x; on the axis every direction is equally near, +x keeps it deterministic.
Vec3 radial_direction(const Vec3& x, double rho) {
  return rho > 0 ? Vec3(x.x() / rho, x.y() / rho, 0) : Vec3(1, 0, 0);
}

// A free face of a box-like solid seen from a point inside it: how deep the point is below the face
// and the face's outward normal.
struct Face {
  double depth;
  Vec3 normal;
};

// The face the point is least deep below; ties go to the first listed (deterministic).
WallPoint leave_by_nearest(const Vec3& x, const Face* faces, int count) {
  int best = 0;
  for (int k = 1; k < count; ++k)
    if (faces[k].depth < faces[best].depth) best = k;
  return {x + faces[best].depth * faces[best].normal, faces[best].normal, -faces[best].depth};
}

struct ClosestVisitor {
  const Vec3& x;

  WallPoint operator()(const Floor&) const {
    return {Vec3(x.x(), x.y(), 0.0), Vec3(0, 0, 1), x.z()};
  }

  WallPoint operator()(const OuterWall& w) const {
    const double rho = std::hypot(x.x(), x.y());
    const Vec3 er = radial_direction(x, rho);
    return {Vec3(w.radius * er.x(), w.radius * er.y(), x.z()), -er, w.radius - rho};
  }

  // In the half-plane (rho, z) the tube is the rectangle [r_inner, r_outer] x [0, z_top]; outside it
  // the clamp gives faces, the rim edges and the top in one formula.
  WallPoint operator()(const Tube& w) const {
    const double rho = std::hypot(x.x(), x.y());
    const Vec3 er = radial_direction(x, rho), ez(0, 0, 1);
    const double ca = std::clamp(rho, w.r_inner, w.r_outer), cz = std::clamp(x.z(), 0.0, w.z_top);
    const double da = rho - ca, dz = x.z() - cz, d = std::hypot(da, dz);
    if (d > 0) return {ca * er + cz * ez, (da * er + dz * ez) / d, d};
    // On a volume-less sheet: report the outer face (either face would do; this one is fixed).
    if (w.r_inner == w.r_outer) return {x, er, 0.0};
    // Inside a thick tube: leave by the nearest free face. The bottom face rests on the floor, so it
    // is no way out.
    const Face faces[3] = {{rho - w.r_inner, -er}, {w.r_outer - rho, er}, {w.z_top - x.z(), ez}};
    return leave_by_nearest(x, faces, 3);
  }

  // In the plate's frame (u along it, v across it, z up) the plate is a box; same clamp as the tube.
  WallPoint operator()(const Plate& w) const {
    const Vec3 eu(std::cos(w.angle), std::sin(w.angle), 0), ev(-eu.y(), eu.x(), 0), ez(0, 0, 1);
    const double u = x.dot(eu), v = x.dot(ev), z = x.z();
    const double cu = std::clamp(u, w.r_inner, w.r_outer);
    const double cv = std::clamp(v, -w.half_thickness, w.half_thickness);
    const double cz = std::clamp(z, 0.0, w.z_top);
    // Decide inside/outside on the frame coordinates, not on |x - p|: rebuilding p from them rounds,
    // and a point inside a rotated plate would come out a hair "outside" with a meaningless normal.
    const Vec3 d = (u - cu) * eu + (v - cv) * ev + (z - cz) * ez;
    const double dist = std::sqrt((u - cu) * (u - cu) + (v - cv) * (v - cv) + (z - cz) * (z - cz));
    if (dist > 0) return {x - d, d / dist, dist};
    if (w.half_thickness == 0.0) return {x, ev, 0.0};  // on a volume-less plate: the +v face
    // Inside a thick plate: the bottom rests on the floor and the outer end meets the outer wall, so
    // the ways out are the two broad faces, the inner edge face and the top.
    const Face faces[4] = {{v + w.half_thickness, -ev}, {w.half_thickness - v, ev},
                           {u - w.r_inner, -eu}, {w.z_top - z, ez}};
    return leave_by_nearest(x, faces, 4);
  }
};

struct DescribeVisitor {
  std::string operator()(const Floor&) const { return "floor"; }
  std::string operator()(const OuterWall& w) const {
    std::ostringstream s;
    s << "outer wall (r = " << w.radius << " m)";
    return s.str();
  }
  std::string operator()(const Tube& w) const {
    std::ostringstream s;
    if (w.r_inner == w.r_outer)
      s << "tube (r = " << w.r_inner << " m, volume-less)";
    else
      s << "tube (r = " << w.r_inner << ".." << w.r_outer << " m)";
    return s.str();
  }
  std::string operator()(const Plate& w) const {
    std::ostringstream s;
    s << "plate (angle = " << w.angle * 180 / M_PI << " deg)";
    return s.str();
  }
};

}  // namespace

WallPoint closest_point(const Wall& wall, const Vec3& x) { return std::visit(ClosestVisitor{x}, wall); }

double signed_distance(const Wall& wall, const Vec3& x) { return closest_point(wall, x).distance; }

std::string describe(const Wall& wall) { return std::visit(DescribeVisitor{}, wall); }

}  // namespace packbed
