#include "geometry/wall.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace packbed {
namespace {

// Closest point of the rectangle [a0,a1] x [b0,b1] to (a,b) in a 2-D half-plane; returns the point and
// the signed distance (negative inside).
struct Closest2 {
  double a, b, distance, na, nb;
};

Closest2 closest_in_rectangle(double a, double b, double a0, double a1, double b0, double b1) {
  const bool inside = a >= a0 && a <= a1 && b >= b0 && b <= b1;
  if (!inside) {
    const double ca = std::clamp(a, a0, a1), cb = std::clamp(b, b0, b1);
    const double da = a - ca, db = b - cb, d = std::hypot(da, db);
    return {ca, cb, d, da / d, db / d};
  }
  // Inside: the nearest face wins; ties go to the first face tested (deterministic).
  const double faces[4] = {a - a0, a1 - a, b - b0, b1 - b};
  int best = 0;
  for (int k = 1; k < 4; ++k)
    if (faces[k] < faces[best]) best = k;
  switch (best) {
    case 0: return {a0, b, -faces[0], -1, 0};
    case 1: return {a1, b, -faces[1], 1, 0};
    case 2: return {a, b0, -faces[2], 0, -1};
    default: return {a, b1, -faces[3], 0, 1};
  }
}

struct ClosestVisitor {
  const Vec3& x;

  WallPoint operator()(const Floor&) const {
    return {Vec3(x.x(), x.y(), 0.0), Vec3(0, 0, 1), x.z()};
  }

  WallPoint operator()(const OuterWall& w) const {
    const double rho = std::hypot(x.x(), x.y());
    // On the axis every direction is equally near; pick +x so the answer is deterministic.
    const Vec3 er = rho > 0 ? Vec3(x.x() / rho, x.y() / rho, 0) : Vec3(1, 0, 0);
    return {Vec3(w.radius * er.x(), w.radius * er.y(), x.z()), -er, w.radius - rho};
  }

  WallPoint operator()(const Tube& w) const {
    const double rho = std::hypot(x.x(), x.y());
    const Vec3 er = rho > 0 ? Vec3(x.x() / rho, x.y() / rho, 0) : Vec3(1, 0, 0);
    Closest2 c = closest_in_rectangle(rho, x.z(), w.r_inner, w.r_outer, 0.0, w.z_top);
    if (c.distance == 0.0) {  // exactly on a volume-less face: take the side x came from
      c.na = rho < w.r_inner ? -1.0 : 1.0;
      c.nb = 0.0;
    }
    return {Vec3(c.a * er.x(), c.a * er.y(), c.b), c.na * er + Vec3(0, 0, c.nb), c.distance};
  }

  WallPoint operator()(const Plate& w) const {
    const Vec3 eu(std::cos(w.angle), std::sin(w.angle), 0), ev(-eu.y(), eu.x(), 0);
    const double u = x.dot(eu), v = x.dot(ev), z = x.z();
    // Box clamp in (u, v, z): distance outside, nearest face inside.
    const double cu = std::clamp(u, w.r_inner, w.r_outer);
    const double cv = std::clamp(v, -w.half_thickness, w.half_thickness);
    const double cz = std::clamp(z, 0.0, w.z_top);
    const Vec3 p = cu * eu + cv * ev + Vec3(0, 0, cz);
    const Vec3 d = x - p;
    const double dist = d.norm();
    if (dist > 0) return {p, d / dist, dist};
    const double faces[6] = {u - w.r_inner, w.r_outer - u, v + w.half_thickness,
                             w.half_thickness - v, z, w.z_top - z};
    const Vec3 normals[6] = {-eu, eu, -ev, ev, Vec3(0, 0, -1), Vec3(0, 0, 1)};
    int best = 0;
    for (int k = 1; k < 6; ++k)
      if (faces[k] < faces[best]) best = k;
    if (w.half_thickness == 0.0) best = 3;  // on a volume-less plate: report the +v face
    return {x - faces[best] * normals[best], normals[best], -faces[best]};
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
    s << "tube (r = " << w.r_inner << ".." << w.r_outer << " m)";
    return s.str();
  }
  std::string operator()(const Plate& w) const {
    std::ostringstream s;
    s << "plate (angle = " << w.angle << " rad)";
    return s.str();
  }
};

}  // namespace

WallPoint closest_point(const Wall& wall, const Vec3& x) { return std::visit(ClosestVisitor{x}, wall); }

double signed_distance(const Wall& wall, const Vec3& x) { return closest_point(wall, x).distance; }

std::string describe(const Wall& wall) { return std::visit(DescribeVisitor{}, wall); }

}  // namespace packbed
