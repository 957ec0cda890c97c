#include "porosity/radial_profile.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/wall_set.hpp"
#include "porosity/cell_section.hpp"
#include "porosity/gauss_legendre.hpp"
#include "porosity/region.hpp"

namespace packbed::porosity {
namespace {

// Angle of the circle rho (about the axis) inside a disk of radius q whose centre is c from the axis.
double arc_angle(double rho, double c, double q) {
  if (q <= 0) return 0.0;
  if (rho + c <= q) return 2 * M_PI;
  if (std::fabs(rho - c) >= q) return 0.0;
  const double cosang = (rho * rho + c * c - q * q) / (2 * rho * c);
  return 2 * std::acos(std::clamp(cosang, -1.0, 1.0));
}

// Integral of rho * arc_angle over [a, b]; the only non-smooth points are the piece ends.
double arc_integral(double rho, double c, const Vec3& centre, double r, double a, double b) {
  if (b <= a) return 0.0;
  const auto& g = mapped_gauss_10();
  double s = 0.0;
  for (int i = 0; i < 10; ++i) {
    const double z = a + (b - a) * g.s[i], u = z - centre.z();
    s += g.w[i] * arc_angle(rho, c, std::sqrt(std::max(0.0, r * r - u * u)));
  }
  return rho * s * (b - a);
}

// Spheres (of `ids`, or all when empty) that reach into z_min..z_max, sorted by distance of their
// centre from the axis, so each radius visits only those that can reach it; and their largest radius.
// What a radius needs of a sphere is stored beside its distance: the visits run through memory in
// order instead of jumping through the packing (a million spheres do not fit in a cache).
struct AxisSphere {
  double c, z, r;
  std::int32_t id;
  bool operator<(const AxisSphere& o) const { return c < o.c || (c == o.c && id < o.id); }
};
struct AxisSortedSpheres {
  std::vector<AxisSphere> by_c;
  double r_max = 0.0;
  // The first sphere with c >= v.
  std::vector<AxisSphere>::const_iterator from(double v) const {
    return std::lower_bound(by_c.begin(), by_c.end(), v, [](const AxisSphere& a, double x) { return a.c < x; });
  }
};

AxisSortedSpheres spheres_by_axis_distance(const Packing& packing, const std::vector<std::int32_t>& ids,
                                           double z_min, double z_max) {
  AxisSortedSpheres out;
  const auto consider = [&](std::int32_t i) {
    const double z = packing.centres(2, i), r = packing.radii[i];
    if (z + r <= z_min || z - r >= z_max) return;
    out.by_c.push_back({std::hypot(packing.centres(0, i), packing.centres(1, i)), z, r, i});
    out.r_max = std::max(out.r_max, r);
  };
  if (ids.empty())
    for (std::int32_t i = 0; i < static_cast<std::int32_t>(packing.size()); ++i) consider(i);
  else
    for (std::int32_t i : ids) consider(i);
  std::sort(out.by_c.begin(), out.by_c.end());
  return out;
}

}  // namespace

double sphere_area_on_cylinder(const Vec3& centre, double r, double rho, double z_min, double z_max) {
  const double c = std::hypot(centre.x(), centre.y());
  const double gap = std::fabs(rho - c);
  if (gap >= r || rho <= 0) return 0.0;
  const double w = std::sqrt((r - gap) * (r + gap));  // half-height of the band the circle meets
  const double far = rho + c;
  const double w2 = far < r ? std::sqrt((r - far) * (r + far)) : 0.0;  // band where the circle is inside
  const double z1 = std::max(z_min, centre.z() - w), z2 = std::min(z_max, centre.z() + w);
  if (z2 <= z1) return 0.0;
  // Pieces: [zc-w, zc-w2], full circle on [zc-w2, zc+w2], [zc+w2, zc+w], each clipped.
  auto clip = [&](double a, double b) { return std::pair<double, double>(std::max(a, z1), std::min(b, z2)); };
  double area = 0.0;
  const double zc = centre.z();
  if (z1 <= zc - w && z2 >= zc + w) {  // not clipped: symmetric about the equator, do one half
    area = 2 * arc_integral(rho, c, centre, r, zc + w2, zc + w);
    area += 2 * M_PI * rho * 2 * w2;
    return area;
  }
  auto [a1, b1] = clip(zc - w, zc - w2);
  area += arc_integral(rho, c, centre, r, a1, b1);
  auto [a2, b2] = clip(zc - w2, zc + w2);
  if (b2 > a2) area += 2 * M_PI * rho * (b2 - a2);
  auto [a3, b3] = clip(zc + w2, zc + w);
  area += arc_integral(rho, c, centre, r, a3, b3);
  return area;
}

double wall_fraction_on_circle(const Scene& scene, double rho) {
  if (scene.inserts.count > 0 && scene.inserts.thickness > 0) {
    const double ht = scene.inserts.thickness / 2;
    for (double t : scene.inserts.radii)
      if (rho > t - ht && rho < t + ht) return 1.0;
  }
  const int m = static_cast<int>(scene.plates.angles.size());
  const double h = scene.plates.thickness / 2, inner = scene.plates.inner_radius;
  if (m == 0 || h <= 0 || rho <= inner) return 0.0;
  // Angle a plate covers on each side of its centre-line (same regimes as the cell areas).
  const double beta = rho < std::hypot(inner, h) ? std::acos(std::min(1.0, inner / rho)) : std::asin(std::min(1.0, h / rho));
  return std::min(1.0, m * 2 * beta / (2 * M_PI));
}

std::vector<ProfilePoint> surface_profile(const Packing& packing, const std::vector<std::int32_t>& ids_in,
                                          const Scene& scene, double z_min, double z_max, double spacing) {
  const double R = outer_face_radius(scene);
  const AxisSortedSpheres sorted = spheres_by_axis_distance(packing, ids_in, z_min, z_max);
  const auto& by_c = sorted.by_c;
  const double r_max = sorted.r_max;
  std::vector<ProfilePoint> points;
  for (int k = 0;; ++k) {
    const double s = k * spacing, rho = R - s;
    if (rho <= 1e-9 * R) break;
    points.push_back({s, rho, 1.0});
  }
  // Every tube face is sampled too, wherever it falls between grid points: the profile is 1 there.
  const double ht = scene.inserts.count > 0 ? scene.inserts.thickness / 2 : 0.0;
  for (double t : scene.inserts.radii)
    for (double face : {t - ht, t + ht})
      if (face > 0 && face < R) points.push_back({R - face, face, 1.0});
  std::sort(points.begin(), points.end(), [](const ProfilePoint& a, const ProfilePoint& b) { return a.distance < b.distance; });
  points.erase(std::unique(points.begin(), points.end(),
                           [&](const ProfilePoint& a, const ProfilePoint& b) { return std::fabs(a.distance - b.distance) < 1e-12 * R; }),
               points.end());
  const int n = static_cast<int>(points.size());
#pragma omp parallel for schedule(dynamic, 8)
  for (int k = 0; k < n; ++k) {
    ProfilePoint& p = points[static_cast<std::size_t>(k)];
    const double free_fraction = 1.0 - wall_fraction_on_circle(scene, p.radius);
    if (free_fraction <= 0) {
      p.porosity = std::nan("");  // inside wall material: dropped below
      continue;
    }
    double solid = 0.0;
    // The area depends on the centre only through its distance c from the axis and its height.
    for (auto it = sorted.from(p.radius - r_max); it != by_c.end() && it->c < p.radius + r_max; ++it)
      solid += sphere_area_on_cylinder(Vec3(it->c, 0.0, it->z), it->r, p.radius, z_min, z_max);
    const double free_area = 2 * M_PI * p.radius * (z_max - z_min) * free_fraction;
    p.porosity = 1.0 - solid / free_area;
  }
  points.erase(std::remove_if(points.begin(), points.end(), [](const ProfilePoint& p) { return std::isnan(p.porosity); }),
               points.end());
  return points;
}

std::vector<ProfilePoint> shell_profile(const Packing& packing, const std::vector<std::int32_t>& ids_in,
                                        const std::vector<RegionCell>& cells, double R, double z_min, double z_max,
                                        double spacing) {
  const AxisSortedSpheres sorted = spheres_by_axis_distance(packing, ids_in, z_min, z_max);
  const auto& by_c = sorted.by_c;
  const double r_max = sorted.r_max;
  std::vector<CrossSection> sections;
  for (const RegionCell& c : cells) sections.push_back(cell_section(c));
  const int n = std::max(1, static_cast<int>(std::ceil(R / spacing - 1e-9)));
  std::vector<ProfilePoint> points(static_cast<std::size_t>(n));
#pragma omp parallel for schedule(dynamic, 4)
  for (int k = 0; k < n; ++k) {
    const double rho2 = R - k * spacing, rho1 = std::max(0.0, R - (k + 1) * spacing);
    // The shell's part of every cell: the cell's pieces with their radial range clipped.
    CrossSection shell;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (cells[c].r_max <= rho1 || cells[c].r_min >= rho2) continue;
      for (SignedPiece p : sections[c].pieces) {
        p.piece.a_min = std::max(p.piece.a_min, rho1);
        p.piece.a_max = std::min(p.piece.a_max, rho2);
        if (p.piece.a_max > p.piece.a_min) shell.pieces.push_back(p);
      }
    }
    ProfilePoint& out = points[static_cast<std::size_t>(k)];
    out.distance = (k + 0.5) * spacing;
    out.radius = 0.5 * (rho1 + rho2);
    const double free_volume = area(shell) * (z_max - z_min);
    if (!(free_volume > 0)) {
      out.porosity = std::nan("");
      continue;
    }
    const Region region{z_min, z_max, shell};
    double solid = 0.0;
    for (auto it = sorted.from(rho1 - r_max); it != by_c.end() && it->c < rho2 + r_max; ++it)
      solid += sphere_volume_in(region, packing.centres.col(it->id), it->r);
    out.porosity = 1.0 - solid / free_volume;
  }
  points.erase(std::remove_if(points.begin(), points.end(), [](const ProfilePoint& p) { return std::isnan(p.porosity); }),
               points.end());
  return points;
}

}  // namespace packbed::porosity
