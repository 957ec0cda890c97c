#include "porosity/cell_section.hpp"

#include <cmath>

namespace packbed::porosity {

CrossSection cell_section(const RegionCell& cell) {
  CrossSection s;
  if (!cell.split) {
    s.pieces.push_back({ConvexPiece{cell.r_min, cell.r_max, {}}, 1.0});
    return s;
  }
  const double t0 = cell.theta_min, t1 = cell.theta_max, h = cell.half_thickness;
  const double inner = cell.plate_inner_radius;
  const double opening = t1 - t0;
  if (opening > M_PI + 1e-9) {
    // One plate: annulus minus the strip |v| <= h, u >= inner along the plate at t0.
    s.pieces.push_back({ConvexPiece{cell.r_min, cell.r_max, {}}, 1.0});
    if (h > 0) {
      const double c = std::cos(t0), sn = std::sin(t0);
      ConvexPiece strip{cell.r_min, cell.r_max, {{-sn, c, -h}, {sn, -c, -h}, {c, sn, inner}}};
      s.pieces.push_back({strip, -1.0});
    }
    return s;
  }
  const HalfPlane w0{-std::sin(t0), std::cos(t0), 0.0}, w1{std::sin(t1), -std::cos(t1), 0.0};
  const HalfPlane a0{w0.nx, w0.ny, h}, a1{w1.nx, w1.ny, h};
  if (inner <= 0.0) {
    s.pieces.push_back({ConvexPiece{cell.r_min, cell.r_max, {a0, a1}}, 1.0});
    return s;
  }
  // B_k: u_k <= inner, u along plate k.
  const HalfPlane b0{-std::cos(t0), -std::sin(t0), -inner}, b1{-std::cos(t1), -std::sin(t1), -inner};
  // (A0 + B0 - A0 B0)(A1 + B1 - A1 B1), each product intersected with W = w0 ∩ w1.
  struct Term {
    std::vector<HalfPlane> planes;
    double sign;
  };
  const Term first[3] = {{{a0}, 1.0}, {{b0}, 1.0}, {{a0, b0}, -1.0}};
  const Term second[3] = {{{a1}, 1.0}, {{b1}, 1.0}, {{a1, b1}, -1.0}};
  for (const Term& f : first)
    for (const Term& g : second) {
      ConvexPiece p{cell.r_min, cell.r_max, {w0, w1}};
      p.half_planes.insert(p.half_planes.end(), f.planes.begin(), f.planes.end());
      p.half_planes.insert(p.half_planes.end(), g.planes.begin(), g.planes.end());
      s.pieces.push_back({p, f.sign * g.sign});
    }
  return s;
}

}  // namespace packbed::porosity
