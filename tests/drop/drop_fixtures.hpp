#pragma once
// Scenes and independent checks for the drop-and-roll tests: overlaps by brute force over a grid,
// admissibility against every wall, and the rest condition recomputed from the final packing
// (contacts with earlier spheres and walls, "up" inside the cone of their normals).
#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "core/packing.hpp"
#include "core/rng.hpp"
#include "core/scene.hpp"
#include "geometry/cell_grid.hpp"
#include "geometry/wall_set.hpp"
#include "tests/resolved_by_hand.hpp"

namespace packbed::drop_test {

// A scene with the equidistant rule by hand (D' = D/(2n+1), tube k at (2k-1)D'/2, thick walls
// centred on the same radii, m plates at 2 pi k / m), resolved (tests/resolved_by_hand.hpp).
inline Scene make_raw_scene(double D, double H, int tubes, int plates, double thickness, double d,
                            std::int64_t count, std::uint64_t seed = 7) {
  Scene s;
  s.container.diameter = D;
  s.container.height = H;
  s.inserts.count = tubes;
  s.inserts.thickness = thickness;
  s.inserts.height = H;
  const double Dp = D / (2 * tubes + 1);
  for (int k = 1; k <= tubes; ++k) s.inserts.radii.push_back((2 * k - 1) * Dp / 2);
  s.plates.count = plates;
  s.plates.thickness = thickness;
  s.plates.height = H;
  for (int k = 0; k < plates; ++k) s.plates.angles.push_back(2 * M_PI * k / plates);
  s.sizes.classes = {{d, 1.0}};
  s.amount.count = count;
  s.seed = seed;
  return s;
}
inline Scene make_scene(double D, double H, int tubes, int plates, double thickness, double d,
                        std::int64_t count, std::uint64_t seed = 7) {
  return test::resolve_checked(make_raw_scene(D, H, tubes, plates, thickness, d, count, seed));
}

// The paper's polydisperse mix (mass fractions), drawn by number with n_i ~ w_i / d_i^3.
inline std::vector<double> polydisperse_radii(std::int64_t n, std::uint64_t seed, double scale = 1.0) {
  const double d[5] = {2.5e-3, 2.75e-3, 3.0e-3, 3.25e-3, 3.5e-3};
  const double w[5] = {0.1, 0.2, 0.4, 0.2, 0.1};
  double nf[5], sum = 0;
  for (int k = 0; k < 5; ++k) sum += nf[k] = w[k] / (d[k] * d[k] * d[k]);
  Rng rng(seed);
  std::vector<double> radii;
  for (std::int64_t i = 0; i < n; ++i) {
    double u = rng.uniform() * sum;
    int k = 0;
    while (k < 4 && u > nf[k]) u -= nf[k++];
    radii.push_back(scale * d[k] / 2);
  }
  return radii;
}

struct PackingCheck {
  double max_sphere_overlap = 0;  // relative to the smaller radius
  double max_wall_overlap = 0;    // relative to the radius
  int inadmissible = 0;
  int rest_three = 0, rest_flat = 0, rest_two = 0, not_resting = 0;
};

inline PackingCheck check_packing(const Scene& scene, const Packing& p) {
  PackingCheck out;
  const WallSet walls = build_walls(scene);
  const auto n = static_cast<int>(p.size());
  double r_max = 0, z_max = 0;
  for (int i = 0; i < n; ++i) {
    r_max = std::max(r_max, p.radii[i]);
    z_max = std::max(z_max, p.centres(2, i));
  }
  CellGrid grid(Vec3(-walls.radius, -walls.radius, 0), Vec3(walls.radius, walls.radius, z_max + 1e-9),
                2 * r_max);
  const Vec3 up = Vec3::UnitZ();
  for (int i = 0; i < n; ++i) {
    const Vec3 c = p.centres.col(i);
    const double r = p.radii[i];
    std::vector<Vec3> normals;
    grid.for_each_candidate(c, 2 * r_max, [&](std::int32_t j) {  // earlier spheres only
      const Vec3 q = p.centres.col(j);
      const double L = r + p.radii[j], dist = (c - q).norm();
      out.max_sphere_overlap = std::max(out.max_sphere_overlap, (L - dist) / std::min(r, p.radii[j]));
      if (dist - L <= 1e-8 * r) normals.push_back((c - q) / dist);
    });
    for (const Wall& w : walls.walls) {
      const WallPoint wp = closest_point(w, c);
      out.max_wall_overlap = std::max(out.max_wall_overlap, (r - wp.distance) / r);
      if (wp.distance - r <= 1e-8 * r) normals.push_back(wp.normal);
    }
    if (!admits(walls, c, r, 1e-9 * r)) ++out.inadmissible;
    grid.insert(i, c);
    // Rest: "up" = sum of non-negative multiples of at most three normals.
    bool flat = false, three = false, two = false;
    const int m = static_cast<int>(normals.size());
    for (int a = 0; a < m; ++a) flat = flat || normals[a].z() > 1 - 1e-9;
    for (int a = 0; a < m && !three; ++a)
      for (int b = a + 1; b < m && !three; ++b)
        for (int e = b + 1; e < m && !three; ++e) {
          Eigen::Matrix3d N;
          N << normals[a], normals[b], normals[e];
          if (std::abs(N.determinant()) < 1e-9) continue;
          const Eigen::Vector3d lam = N.inverse() * up;
          three = lam.minCoeff() >= -1e-7;
        }
    for (int a = 0; a < m && !two; ++a)
      for (int b = a + 1; b < m && !two; ++b) {
        const Vec3 cr = normals[a].cross(normals[b]);
        if (cr.norm() < 1e-9 || std::abs(cr.dot(up)) > 1e-7) continue;  // up must lie in their plane
        const double cc = normals[a].dot(normals[b]), det = 1 - cc * cc;
        const double la = (normals[a].z() - cc * normals[b].z()) / det;
        const double lb = (normals[b].z() - cc * normals[a].z()) / det;
        two = la >= -1e-7 && lb >= -1e-7;
      }
    if (flat) ++out.rest_flat;
    else if (three) ++out.rest_three;
    else if (two) ++out.rest_two;
    else ++out.not_resting;
  }
  return out;
}

// Monte Carlo solid fraction of the cylinder rho < a, z0 < z < z1 (standard error ~ 0.5/sqrt(N)).
inline double solid_fraction(const Packing& p, double a, double z0, double z1, int points,
                             std::uint64_t seed) {
  double r_max = 0, z_max = 0;
  for (Eigen::Index i = 0; i < p.radii.size(); ++i) {
    r_max = std::max(r_max, p.radii[i]);
    z_max = std::max(z_max, p.centres(2, i));
  }
  CellGrid grid(Vec3(-a - 2 * r_max, -a - 2 * r_max, 0), Vec3(a + 2 * r_max, a + 2 * r_max, z_max + 1e-9),
                2 * r_max);
  for (Eigen::Index i = 0; i < p.radii.size(); ++i) grid.insert(static_cast<std::int32_t>(i), p.centres.col(i));
  Rng rng(seed);
  int inside = 0;
  for (int k = 0; k < points; ++k) {
    double x, y;
    rng.in_disk(a, x, y);
    const Vec3 q(x, y, rng.uniform(z0, z1));
    bool hit = false;
    grid.for_each_candidate(q, r_max, [&](std::int32_t i) {
      if (!hit && (q - p.centres.col(i)).squaredNorm() < p.radii[i] * p.radii[i]) hit = true;
    });
    inside += hit;
  }
  return static_cast<double>(inside) / points;
}

}  // namespace packbed::drop_test
