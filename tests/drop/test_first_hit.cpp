// First-hit kernels against brute force: dense sampling of the gap along the path.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include "core/rng.hpp"
#include "geometry/first_hit.hpp"

using namespace packbed;

namespace {

// First sample s in [0, s_max] with gap(s) <= 0 (brute force), kNoHit if none.
template <class F>
double brute_first(F&& gap, double s_max, int n) {
  for (int i = 0; i <= n; ++i) {
    const double s = s_max * i / n;
    if (gap(s) <= 0) return s;
  }
  return kNoHit;
}

Vec3 random_unit(Rng& rng) {
  const double z = rng.uniform(-1, 1), phi = rng.uniform(0, 2 * M_PI), s = std::sqrt(1 - z * z);
  return {s * std::cos(phi), s * std::sin(phi), z};
}

}  // namespace

TEST_CASE("first hit: vertical ray against an offset sphere, stable root", "[unit]") {
  const Vec3 q(0, 0, 0);
  // Straight down onto the top: hits at distance h - L exactly.
  CHECK(first_hit_fall_sphere(Vec3(0, 0, 5), q, 2) == Approx(3.0).epsilon(1e-15));
  // Offset by x: z_hit = sqrt(L^2 - x^2).
  CHECK(first_hit_fall_sphere(Vec3(1.2, 0, 5), q, 2) == Approx(5 - std::sqrt(4 - 1.44)).epsilon(1e-14));
  CHECK(first_hit_fall_sphere(Vec3(2.0, 0, 5), q, 2) == kNoHit);   // grazing: no entry
  CHECK(first_hit_fall_sphere(Vec3(0, 0, -5), q, 2) == kNoHit);    // below, falling away
  CHECK(first_hit_fall_sphere(Vec3(0, 0, 1.9), q, 2) == 0.0);      // inside and approaching
  // Tiny clearance above a large offset sphere: the product form keeps full relative precision.
  const double eps = 1e-12;
  CHECK(first_hit_fall_sphere(Vec3(0, 0, 2 + eps), q, 2) == Approx(eps).epsilon(1e-3));
}

TEST_CASE("first hit: falling onto walls (floor, tube rim, thick top, plate edge)", "[unit]") {
  const double r = 1.0;
  CHECK(first_hit_fall_wall(Floor{}, Vec3(0.3, 0.1, 7), r) == Approx(6.0));
  CHECK(first_hit_fall_wall(OuterWall{10}, Vec3(0, 0, 7), r) == kNoHit);
  const Tube thin{5, 5, 2};
  CHECK(first_hit_fall_wall(thin, Vec3(5, 0, 7), r) == Approx(7 - 3));                   // on the rim
  CHECK(first_hit_fall_wall(thin, Vec3(5.6, 0, 7), r) == Approx(7 - 2 - std::sqrt(1 - 0.36)));
  CHECK(first_hit_fall_wall(thin, Vec3(6.0, 0, 7), r) == kNoHit);
  CHECK(first_hit_fall_wall(thin, Vec3(5.5, 0, 1.5), r) == kNoHit);  // below the top: beside it
  const Tube thick{4, 6, 2};
  CHECK(first_hit_fall_wall(thick, Vec3(0, 5, 7), r) == Approx(7 - 3));  // flat top
  const Plate plate{M_PI / 2, 0, 10, 0.25, 3};
  // Above the plate's long edge, 0.5 across from its centre plane: 0.25 outside the face.
  CHECK(first_hit_fall_wall(plate, Vec3(0.5, 4, 9), r) ==
        Approx(9 - 3 - std::sqrt(1 - 0.0625)).epsilon(1e-14));
}

TEST_CASE("first hit: arcs against spheres and planes match dense sampling", "[unit]") {
  Rng rng(42);
  int hits = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Circle arc;
    arc.centre = Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    arc.e1 = random_unit(rng);
    arc.e2 = arc.e1.cross(random_unit(rng)).normalized();
    arc.radius = rng.uniform(0.5, 2);
    const double theta_max = rng.uniform(0.2, M_PI);
    const double L = rng.uniform(0.3, 1.5);
    const Vec3 q = arc.at(rng.uniform(0, theta_max)) + rng.uniform(0.5, 1.3) * L * random_unit(rng);
    if ((arc.at(0) - q).norm() <= L) continue;  // start outside
    const double got = first_hit_circle_sphere(arc, theta_max, q, L, false);
    const double ref = brute_first([&](double t) { return (arc.at(t) - q).norm() - L; }, theta_max, 50000);
    if (ref == kNoHit) {
      // a miss, or a dip too shallow for the sampling: then the closed form grazes
      if (got != kNoHit) CHECK((arc.at(got) - q).norm() - L == Approx(0).margin(1e-9));
    } else {
      ++hits;
      CHECK(got == Approx(ref).margin(theta_max / 50000 * 1.01));
      CHECK((arc.at(got) - q).norm() == Approx(L).epsilon(1e-12));
    }
    // Plane n.x = offset approached from the positive side.
    const Vec3 n = random_unit(rng);
    const double offset = n.dot(arc.at(0)) - rng.uniform(0.01, 1.5);
    const double gp = first_hit_circle_plane(arc, theta_max, n, offset, false);
    const double rp = brute_first([&](double t) { return n.dot(arc.at(t)) - offset; }, theta_max, 50000);
    if (rp != kNoHit) CHECK(gp == Approx(rp).margin(theta_max / 50000 * 1.01));
    else if (gp != kNoHit) CHECK(n.dot(arc.at(gp)) - offset == Approx(0).margin(1e-9));
  }
  CHECK(hits > 50);
}

TEST_CASE("first hit: a touched sphere is only hit again on re-entry", "[unit]") {
  // Unit circle in the xy-plane starting at (1,0,0) moving towards +y; an offset sphere through the
  // start point re-entered later: centre (0,0,0)... choose q on the far side so the arc leaves it.
  Circle arc;
  arc.radius = 1;
  const Vec3 q(1.5, -0.5, 0);
  const double L = (arc.at(0) - q).norm();
  const double t = first_hit_circle_sphere(arc, 2 * M_PI, q, L, true);
  // The circle leaves the offset sphere at theta = 0 and re-enters where |at - q| = L again.
  REQUIRE(t != kNoHit);
  CHECK((arc.at(t) - q).norm() == Approx(L).epsilon(1e-12));
  CHECK(t > 0.1);
  const double ref = brute_first([&](double s) { return s < 1e-3 ? 1.0 : (arc.at(s) - q).norm() - L; }, 2 * M_PI, 400000);
  CHECK(t == Approx(ref).margin(2 * M_PI / 400000 * 1.01));
}

TEST_CASE("first hit: bracketing finds grazing dips between samples", "[unit]") {
  // g(s) = (s - 0.537)^2 - 1e-10: a dip of depth 1e-10 between coarse samples.
  auto g = [](double s, double& dg) {
    dg = 2 * (s - 0.537);
    return (s - 0.537) * (s - 0.537) - 1e-10;
  };
  const double s = first_entry(g, 1.0, 8, 1e-12);
  REQUIRE(s != kNoHit);
  CHECK(s == Approx(0.537 - 1e-5).margin(1e-9));
  // Without the dip below zero there is no hit.
  auto g2 = [](double s, double& dg) {
    dg = 2 * (s - 0.537);
    return (s - 0.537) * (s - 0.537) + 1e-10;
  };
  CHECK(first_entry(g2, 1.0, 8, 1e-12) == kNoHit);
  // A touched start (g = 0) that moves away and comes back is found on the way back.
  auto g3 = [](double s, double& dg) {
    dg = std::cos(6 * s);
    return std::sin(6 * s) / 6;
  };
  CHECK(first_entry(g3, 1.0, 16, 1e-12) == Approx(M_PI / 6).margin(1e-9));
}

TEST_CASE("first hit: sign changes of A + B cos + C sin", "[unit]") {
  Rng rng(3);
  for (int trial = 0; trial < 300; ++trial) {
    const double A = rng.uniform(-1, 1), B = rng.uniform(-1, 1), C = rng.uniform(-1, 1);
    const double tmax = rng.uniform(0.1, 2 * M_PI);
    auto f = [&](double t) { return A + B * std::cos(t) + C * std::sin(t); };
    const double got = first_sign_change_trig(A, B, C, tmax);
    double ref = kNoHit;
    const int n = 100000;
    for (int i = 1; i <= n; ++i)
      if (f(tmax * i / n) * f(0) <= 0) { ref = tmax * i / n; break; }
    if (ref != kNoHit) CHECK(got == Approx(ref).margin(tmax / n * 1.01));
    else if (got != kNoHit) CHECK(std::abs(f(got)) < 1e-6);  // a tangency the sampling missed
  }
}
