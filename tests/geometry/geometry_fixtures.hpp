#pragma once
// Test helpers for the geometry suite: scenes with the equidistant rule by hand, resolved (and that
// rule checked against resolve's, tests/resolved_by_hand.hpp), and inside-the-solid predicates
// written independently of geometry/wall.cpp.
#include <cmath>
#include <variant>

#include "core/scene.hpp"
#include "core/vec.hpp"
#include "geometry/wall.hpp"
#include "tests/resolved_by_hand.hpp"

namespace packbed::test {

// A resolved scene: n equidistant tubes (docs/design.md, "Scene model": D' = D/(2n+1), tube k at
// (2k-1)D'/2) of thickness t_tube, m plates at 2*pi*k/m of thickness t_plate from `inner_radius`.
inline Scene resolved_scene(double D, int n, double t_tube, int m, double t_plate, double inner_radius = 0.0,
                            double H = 0.15) {
  Scene s;
  s.container.diameter = D;
  s.container.height = H;
  s.inserts.count = n;
  s.inserts.thickness = t_tube;
  s.inserts.height = H;
  const double gap = D / (2 * n + 1);
  for (int k = 1; k <= n; ++k) s.inserts.radii.push_back((2 * k - 1) * gap / 2);
  s.plates.count = m;
  s.plates.thickness = t_plate;
  s.plates.inner_radius = inner_radius;
  s.plates.height = H;
  for (int k = 0; k < m; ++k) s.plates.angles.push_back(2 * M_PI * k / m);
  s.sizes.classes = {{0.003, 1.0}};
  s.amount.count = 100;  // a bed that fits the smallest container the tests use (30 mm x 20 mm)
  return resolve_checked(s);
}

// Whether p lies in the wall solid, grown by `tol` (closed sets, so points on faces count).
struct InsideSolid {
  const Vec3& p;
  double tol;
  bool operator()(const Floor&) const { return p.z() <= tol; }
  bool operator()(const OuterWall& w) const { return std::hypot(p.x(), p.y()) >= w.radius - tol; }
  bool operator()(const Tube& w) const {
    const double rho = std::hypot(p.x(), p.y());
    return rho >= w.r_inner - tol && rho <= w.r_outer + tol && p.z() >= -tol && p.z() <= w.z_top + tol;
  }
  bool operator()(const Plate& w) const {
    const double c = std::cos(w.angle), s = std::sin(w.angle);
    const double u = c * p.x() + s * p.y(), v = -s * p.x() + c * p.y();
    return u >= w.r_inner - tol && u <= w.r_outer + tol && std::abs(v) <= w.half_thickness + tol &&
           p.z() >= -tol && p.z() <= w.z_top + tol;
  }
};

inline bool inside_solid(const Wall& w, const Vec3& p, double tol) { return std::visit(InsideSolid{p, tol}, w); }

}  // namespace packbed::test
