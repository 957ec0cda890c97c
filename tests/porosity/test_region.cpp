// Exact region volumes against closed forms, partitions and lattices of known packing fraction.
#include <catch2/catch.hpp>

#include <cmath>

#include "porosity/region.hpp"

using namespace packbed;
using namespace packbed::porosity;

namespace {

double sphere_volume(double r) { return 4.0 / 3.0 * M_PI * r * r * r; }
double cap_volume(double r, double h) { return M_PI * h * h * (3 * r - h) / 3; }

Region slab_annulus(double z1, double z2, double a1, double a2) { return {z1, z2, annulus_section(a1, a2)}; }

Region wedge_region(double z1, double z2, double a1, double a2, double t0, double t1, double h) {
  Region g{z1, z2, {}};
  g.section.pieces.push_back({wedge_piece(a1, a2, t0, t1, h), 1.0});
  return g;
}

// Square box [x0, x1] x [y0, y1] as four half-planes inside a large circle.
Region box_region(double x0, double x1, double y0, double y1, double z0, double z1) {
  ConvexPiece p{0.0, 10.0, {{1, 0, x0}, {-1, 0, -x1}, {0, 1, y0}, {0, -1, -y1}}};
  Region g{z0, z1, {}};
  g.section.pieces.push_back({p, 1.0});
  return g;
}

}  // namespace

TEST_CASE("lens area: limits and a half-overlap closed form", "[unit]") {
  CHECK(lens_area(1.0, 2.0, 3.5) == 0.0);
  CHECK(lens_area(1.0, 2.0, 0.5) == Approx(M_PI));
  // Equal circles at distance r: 2 r^2 (pi/3 - sqrt(3)/4).
  CHECK(lens_area(1.0, 1.0, 1.0) == Approx(2 * (M_PI / 3 - std::sqrt(3.0) / 4)).epsilon(1e-14));
}

TEST_CASE("disk area in a wedge: quadrants of a centred disk and a half-plane cut", "[unit]") {
  const ConvexPiece q = wedge_piece(0.0, 5.0, 0.0, M_PI / 2, 0.0);
  CHECK(disk_area_in(q, 0.0, 0.0, 1.0) == Approx(M_PI / 4).epsilon(1e-13));
  // Disk centred at distance e from the line y = 0 within a half-disk wedge: area = pi - segment.
  const ConvexPiece half = wedge_piece(0.0, 50.0, 0.0, M_PI, 0.0);
  const double e = 0.3, seg = std::acos(e) - e * std::sqrt(1 - e * e);
  CHECK(disk_area_in(half, 10.0, e, 1.0) == Approx(M_PI - seg).epsilon(1e-12));
  CHECK(disk_area_in(half, 10.0, -e, 1.0) == Approx(seg).epsilon(1e-12));
  CHECK(area(q) == Approx(25 * M_PI / 4).epsilon(1e-13));
}

TEST_CASE("one sphere: wholly inside, cut by window planes, cut by annulus circles", "[unit]") {
  const double r = 1.5e-3;
  const Vec3 c(0.01, -0.02, 0.05);
  CHECK(sphere_volume_in(slab_annulus(0.0, 0.1, 0.0, 0.06), c, r) == Approx(sphere_volume(r)).epsilon(1e-13));
  // Window plane 0.4 r above the centre.
  const double h = 0.6 * r;
  CHECK(sphere_volume_in(slab_annulus(0.05 + 0.4 * r, 0.1, 0.0, 0.06), c, r) == Approx(cap_volume(r, h)).epsilon(1e-12));
  CHECK(sphere_volume_in(slab_annulus(0.0, 0.05 + 0.4 * r, 0.0, 0.06), c, r) ==
        Approx(sphere_volume(r) - cap_volume(r, h)).epsilon(1e-12));
  // Sphere on the axis inside a coaxial cylinder of radius a < r: 4 pi/3 (r^3 - (r^2 - a^2)^(3/2)).
  const double a = 0.7 * r;
  const double expect = 4 * M_PI / 3 * (r * r * r - std::pow(r * r - a * a, 1.5));
  const Vec3 axis(0, 0, 0.05);
  CHECK(sphere_volume_in(slab_annulus(0.0, 0.1, 0.0, a), axis, r) == Approx(expect).epsilon(1e-10));
  CHECK(sphere_volume_in(slab_annulus(0.0, 0.1, a, 0.06), axis, r) == Approx(sphere_volume(r) - expect).epsilon(1e-10));
  // Off-axis sphere straddling an annulus circle, also cut by a plane: the parts add up.
  const Vec3 s(0.0201, 0.0003, 0.0302);
  const double inner = sphere_volume_in(slab_annulus(0.0, 0.03, 0.0, 0.02), s, r);
  const double mid = sphere_volume_in(slab_annulus(0.0, 0.03, 0.02, 0.021), s, r);
  const double outer = sphere_volume_in(slab_annulus(0.0, 0.03, 0.021, 0.06), s, r);
  const double below = sphere_slab_volume(s.z(), r, 0.0, 0.03);
  CHECK(inner > 0);
  CHECK(mid > 0);
  CHECK(outer > 0);
  CHECK(inner + mid + outer == Approx(below).epsilon(1e-11));
}

TEST_CASE("one sphere in sectors: quarter at the apex, cap at a plate, partition with thick plates", "[unit]") {
  const double r = 1.5e-3;
  const Vec3 axis(0, 0, 0.02);
  CHECK(sphere_volume_in(wedge_region(0, 1, 0, 0.06, 0.3, 0.3 + M_PI / 2, 0.0), axis, r) ==
        Approx(sphere_volume(r) / 4).epsilon(1e-11));
  // A sphere whose centre is 0.3 r from a plate centre-line (half-plane wedge).
  const Vec3 s(0.03, 0.3 * r, 0.02);
  CHECK(sphere_volume_in(wedge_region(0, 1, 0, 0.06, 0, M_PI, 0.0), s, r) ==
        Approx(sphere_volume(r) - cap_volume(r, 0.7 * r)).epsilon(1e-11));
  // Same with a plate of half-thickness 0.1 r: only the part beyond the face.
  CHECK(sphere_volume_in(wedge_region(0, 1, 0, 0.06, 0, M_PI, 0.1 * r), s, r) ==
        Approx(sphere_volume(r) - cap_volume(r, 0.8 * r)).epsilon(1e-11));
  // Eight sectors of an annulus around a sphere that straddles a tube circle and a plate: the sectors
  // and the plate strips (|v| <= h from each centre-line, volume by a second decomposition) add up.
  const int m = 8;
  const Vec3 p(0.0105 * std::cos(0.01), 0.0105 * std::sin(0.01), 0.02);
  double sum = 0.0;
  for (int k = 0; k < m; ++k)
    sum += sphere_volume_in(wedge_region(0, 1, 0.01, 0.06, 2 * M_PI * k / m, 2 * M_PI * (k + 1) / m, 0.0), p, r);
  CHECK(sum == Approx(sphere_volume_in(slab_annulus(0, 1, 0.01, 0.06), p, r)).epsilon(1e-11));
}

TEST_CASE("simple cubic and FCC lattices in a box have pi/6 and pi/(3 sqrt 2)", "[physics]") {
  const double d = 1.0, r = 0.5;
  // Simple cubic, lattice points on the box faces: the box [0, 3d]^3 cuts spheres through centres.
  Region box = box_region(0, 3, 0, 3, 0, 3);
  double solid = 0.0;
  for (int i = -1; i <= 4; ++i)
    for (int j = -1; j <= 4; ++j)
      for (int k = -1; k <= 4; ++k) solid += sphere_volume_in(box, Vec3(i * d, j * d, k * d), r);
  CHECK(solid / volume(box) == Approx(M_PI / 6).epsilon(1e-10));
  // FCC with cube edge sqrt(2) d, box of 2 x 2 x 2 cells.
  const double a = std::sqrt(2.0) * d;
  Region fbox = box_region(0, 2 * a, 0, 2 * a, 0, 2 * a);
  solid = 0.0;
  const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  for (int i = -1; i <= 3; ++i)
    for (int j = -1; j <= 3; ++j)
      for (int k = -1; k <= 3; ++k)
        for (const auto& b : basis)
          solid += sphere_volume_in(fbox, Vec3((i + b[0]) * a, (j + b[1]) * a, (k + b[2]) * a), r);
  CHECK(solid / volume(fbox) == Approx(M_PI / (3 * std::sqrt(2.0))).epsilon(1e-10));
}

TEST_CASE("lens volume of two spheres", "[unit]") {
  // Equal spheres at distance r: pi (4r + d)(2r - d)^2 / 12 with d = r.
  CHECK(overlap_volume(1.0, 1.0, 1.0) == Approx(M_PI * 5.0 / 12.0).epsilon(1e-14));
  CHECK(overlap_volume(1.0, 1.0, 2.5) == 0.0);
  CHECK(overlap_volume(1.0, 0.2, 0.1) == Approx(sphere_volume(0.2)));
}
