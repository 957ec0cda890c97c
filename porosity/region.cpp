#include "porosity/region.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "porosity/gauss_legendre.hpp"

namespace packbed::porosity {

double volume(const Region& region) { return area(region.section) * (region.z_max - region.z_min); }

double sphere_slab_volume(double z_centre, double radius, double z1, double z2) {
  const double u1 = std::clamp(z1 - z_centre, -radius, radius);
  const double u2 = std::clamp(z2 - z_centre, -radius, radius);
  if (u2 <= u1) return 0.0;
  return M_PI * (radius * radius * (u2 - u1) - (u2 * u2 * u2 - u1 * u1 * u1) / 3.0);
}

double overlap_volume(double r1, double r2, double d) {
  if (d >= r1 + r2) return 0.0;
  if (d <= std::fabs(r1 - r2)) {
    const double r = std::min(r1, r2);
    return 4.0 / 3.0 * M_PI * r * r * r;
  }
  const double h = r1 + r2 - d;
  return M_PI * h * h * (d * d + 2 * d * (r1 + r2) - 3 * (r1 - r2) * (r1 - r2)) / (12 * d);
}

CrossSection annulus_section(double a_min, double a_max) {
  CrossSection s;
  s.pieces.push_back({ConvexPiece{a_min, a_max, {}}, 1.0});
  return s;
}

namespace {

double piece_volume(const ConvexPiece& piece, const Vec3& c, double r, double z1, double z2) {
  // Largest cross-section radius over [z1, z2].
  const double u_near = (z1 <= c.z() && c.z() <= z2) ? 0.0 : std::min(std::fabs(z1 - c.z()), std::fabs(z2 - c.z()));
  const double rho_max = std::sqrt(std::max(0.0, r * r - u_near * u_near));
  const int cls = classify_disk(piece, c.x(), c.y(), rho_max);
  if (cls < 0) return 0.0;
  if (cls > 0) return sphere_slab_volume(c.z(), r, z1, z2);

  thread_local std::vector<double> radii, cuts;
  radii.clear();
  cuts.clear();
  critical_radii(piece, c.x(), c.y(), radii);
  cuts.push_back(z1);
  cuts.push_back(z2);
  for (double rho : radii) {
    if (!(rho > 0.0 && rho < r)) continue;
    const double u = std::sqrt((r - rho) * (r + rho));
    for (double z : {c.z() - u, c.z() + u})
      if (z > z1 && z < z2) cuts.push_back(z);
  }
  std::sort(cuts.begin(), cuts.end());
  const auto& g = mapped_gauss_24();
  double v = 0.0;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double a = cuts[k], b = cuts[k + 1], len = b - a;
    if (len <= 1e-15 * r) continue;
    double s = 0.0;
    for (int i = 0; i < 24; ++i) {
      const double z = a + len * g.s[i], u = z - c.z();
      const double rho2 = r * r - u * u;
      if (rho2 <= 0) continue;
      s += g.w[i] * disk_area_in(piece, c.x(), c.y(), std::sqrt(rho2));
    }
    v += s * len;
  }
  return v;
}

}  // namespace

double sphere_volume_in(const Region& region, const Vec3& centre, double radius) {
  const double z1 = std::max(region.z_min, centre.z() - radius);
  const double z2 = std::min(region.z_max, centre.z() + radius);
  if (z2 <= z1) return 0.0;
  double v = 0.0;
  for (const SignedPiece& p : region.section.pieces) v += p.sign * piece_volume(p.piece, centre, radius, z1, z2);
  return std::max(0.0, v);
}

}  // namespace packbed::porosity
