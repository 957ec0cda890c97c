// first_entry (the sampled bracketing finder the drop packer uses for paths without a closed form)
// against brute force: dense sampling of the gap along the drop packer's two kinds of curved path,
// a circular arc and the curve that keeps its distance from a pivot and from a vertical axis,
// towards spheres, volume-less and thick tubes, plates (faces and edges), rims and the outer wall.
// Also the closed-form falls onto walls against a dense walk down the ray.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <functional>

#include "core/rng.hpp"
#include "geometry/first_hit.hpp"
#include "geometry/wall.hpp"

using namespace packbed;

namespace {

Vec3 random_unit(Rng& rng) {
  const double z = rng.uniform(-1, 1), phi = rng.uniform(0, 2 * M_PI), s = std::sqrt(1 - z * z);
  return {s * std::cos(phi), s * std::sin(phi), z};
}

// A path c(s), s in [0, s_max], with its velocity.
struct Path {
  std::function<void(double, Vec3&, Vec3&)> eval;
  double s_max = 0;
  int samples = 0;  // as the packer samples it: 10 on arcs, 24 on curves
  Vec3 at(double s) const {
    Vec3 x, v;
    eval(s, x, v);
    return x;
  }
};

// An arc about a random axis through `centre`, as a roll on one or two supports moves the centre.
Path random_arc(Rng& rng, const Vec3& centre, double radius) {
  Circle arc;
  arc.centre = centre;
  arc.radius = radius;
  arc.e1 = random_unit(rng);
  arc.e2 = arc.e1.cross(random_unit(rng)).normalized();
  Path p;
  p.eval = [arc](double s, Vec3& x, Vec3& v) {
    x = arc.at(s);
    v = arc.velocity(s);
  };
  p.s_max = rng.uniform(0.2, 0.5 * M_PI);
  p.samples = 10;
  return p;
}

// The centre at distance L from a pivot and rho_c from the z axis (a sphere rolling on a sphere
// along a tube face), upper branch, parametrised by the azimuth about the axis; s_max stops short of
// where the pivot falls below the equator. Empty (s_max = 0) if the curve does not exist there.
Path random_curve(Rng& rng, double rho_c, double L, double z_pivot) {
  const double psi0 = rng.uniform(0, 2 * M_PI), sigma = rng.uniform() < 0.5 ? 1.0 : -1.0;
  // pivot beside the start, horizontally within 0.9 L of it
  const double phi = rng.uniform(0, 2 * M_PI), dh = rng.uniform(0.1, 0.9) * L;
  const Vec3 start_h(rho_c * std::cos(psi0), rho_c * std::sin(psi0), 0);
  const Vec3 pivot = start_h + Vec3(dh * std::cos(phi), dh * std::sin(phi), z_pivot);
  Path p;
  p.eval = [=](double s, Vec3& x, Vec3& v) {
    const double psi = psi0 + sigma * s, cs = std::cos(psi), sn = std::sin(psi);
    const double px = rho_c * cs, py = rho_c * sn, dx = px - pivot.x(), dy = py - pivot.y();
    const double root = std::sqrt(std::max(1e-300, L * L - dx * dx - dy * dy));
    const double vx = -sigma * rho_c * sn, vy = sigma * rho_c * cs;
    x = Vec3(px, py, pivot.z() + root);
    v = Vec3(vx, vy, -(dx * vx + dy * vy) / root);
  };
  p.samples = 24;
  double s_max = rng.uniform(0.02, 1.0) * 2 * std::asin(std::min(1.0, L / rho_c));
  for (int i = 1; i <= 400; ++i) {  // keep clear of the branch point (vertical tangent)
    const double s = s_max * i / 400;
    const Vec3 x = p.at(s);
    if (x.z() - pivot.z() < 0.1 * L) { s_max = s_max * (i - 1) / 400; break; }
  }
  p.s_max = s_max;
  return p;
}

struct Brute {
  double first = kNoHit;  // first dense sample inside
  double deepest = 0;     // most negative gap seen
};

// Dense sampling of g along the path; entries count only after the gap has opened beyond tol (the
// finder's rule for a touched start).
template <class Gap>
Brute brute_force(const Path& p, Gap&& gap, double tol, int n) {
  Brute b;
  bool armed = false;
  for (int i = 0; i <= n; ++i) {
    const double s = p.s_max * i / n;
    const double g = gap(p.at(s));
    if (!armed) {
      armed = g > tol;
      continue;
    }
    if (g <= 0 && b.first == kNoHit) b.first = s;
    b.deepest = std::min(b.deepest, g);
  }
  return b;
}

// The fast finder on path p for a gap function of position and velocity (gap_deriv(x, v, dg)).
template <class GapDeriv>
double first_entry_along(const Path& p, GapDeriv&& gap_deriv, double tol) {
  return first_entry(
      [&](double s, double& dg) {
        Vec3 x, v;
        p.eval(s, x, v);
        return gap_deriv(x, v, dg);
      },
      p.s_max, p.samples, tol);
}

struct Tally {
  int hits = 0, grazes = 0, misses = 0;
};

// The finder against brute force for one path and one gap: a first hit must not come after the
// dense first entry nor be missed when brute force goes inside by more than `depth`; a hit it
// reports is a point on the surface (gap within tol) with nothing inside before it.
template <class Gap, class GapDeriv>
void compare(const Path& p, Gap&& gap, GapDeriv&& gap_deriv, double tol, double depth, Tally& tally) {
  if (!(p.s_max > 0)) return;
  const int n = 5000;
  const Brute b = brute_force(p, gap, tol, n);
  const double got = first_entry_along(p, gap_deriv, tol);
  const double step = p.s_max / n;
  if (b.first != kNoHit && b.deepest < -depth) {
    ++tally.hits;
    REQUIRE(got != kNoHit);
    CHECK(got <= b.first + 1e-12 * p.s_max);
  } else if (b.first != kNoHit) {
    ++tally.grazes;  // inside by less than depth: either answer, but a reported hit must be real
  } else {
    ++tally.misses;
  }
  if (got != kNoHit) {
    CHECK(gap(p.at(got)) == Approx(0).margin(tol));
    // nothing inside before the reported hit (dense samples up to one step before it)
    const Brute before = brute_force(Path{p.eval, std::max(0.0, got - step), p.samples}, gap, tol, 500);
    CHECK(before.deepest >= -tol);
  }
}

}  // namespace

TEST_CASE("first_entry on arcs and curves towards spheres matches dense sampling", "[unit]") {
  Rng rng(2024);
  const double r = 1.5e-3, tol = 2e-9 * r, depth = 1e-9 * r;
  Tally arcs, curves;
  for (int trial = 0; trial < 400; ++trial) {
    const bool arc = trial % 2 == 0;
    const double L_path = rng.uniform(2.5e-3, 3.5e-3);
    const Path p = arc ? random_arc(rng, Vec3(0.01, -0.02, 0.03), L_path)
                       : random_curve(rng, rng.uniform(5e-3, 0.06), L_path, 0.01);
    if (!(p.s_max > 0)) continue;
    // a sphere near a random point of the path, at about contact distance
    const double L = rng.uniform(2.5e-3, 3.5e-3);
    const Vec3 q = p.at(rng.uniform(0, p.s_max)) + rng.uniform(0.9, 1.15) * L * random_unit(rng);
    auto gap = [&](const Vec3& x) { return (x - q).norm() - L; };
    auto gap_deriv = [&](const Vec3& x, const Vec3& v, double& dg) {
      const Vec3 d = x - q;
      dg = d.dot(v) / d.norm();
      return d.norm() - L;
    };
    compare(p, gap, gap_deriv, tol, depth, arc ? arcs : curves);
  }
  INFO("arcs " << arcs.hits << " hits, curves " << curves.hits << " hits");
  CHECK(arcs.hits > 30);
  CHECK(curves.hits > 30);
  CHECK(arcs.misses + curves.misses > 30);
}

TEST_CASE("first_entry finds grazing dips between samples on arcs and curves", "[unit]") {
  // A sphere placed so that the path's closest approach, between two samples, is inside by a
  // hair (found) or outside by a hair (not found).
  Rng rng(77);
  const double r = 1.5e-3, tol = 2e-9 * r;
  int found = 0, trials = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const bool arc = trial % 2 == 0;
    const double L_path = rng.uniform(2.5e-3, 3.5e-3);
    const Path p = arc ? random_arc(rng, Vec3::Zero(), L_path)
                       : random_curve(rng, rng.uniform(5e-3, 0.06), L_path, 0.01);
    if (!(p.s_max > 0)) continue;
    // the closest approach at s*, halfway between two samples, along the normal away from the
    // path's curvature (so s* is the local minimum of the distance)
    const int k = static_cast<int>(rng.below(static_cast<std::uint64_t>(p.samples - 2))) + 1;
    const double s_star = p.s_max * (k + 0.5) / p.samples;
    Vec3 x, v;
    p.eval(s_star, x, v);
    const double h = 1e-6 * p.s_max;
    const Vec3 accel = (p.at(s_star + h) - 2 * x + p.at(s_star - h)) / (h * h);
    const Vec3 t = v.normalized();
    Vec3 normal = accel - accel.dot(t) * t;
    if (normal.norm() < 1e-9 * accel.norm()) continue;
    normal = -normal.normalized();  // away from the centre of curvature
    const double L = rng.uniform(0.3e-3, 1e-3);  // smaller than the radius of curvature
    for (const double dip : {1e-6 * r, -1e-6 * r}) {
      const Vec3 q = x + (L - dip) * normal;
      auto gap_deriv = [&](const Vec3& y, const Vec3& w, double& dg) {
        const Vec3 d = y - q;
        dg = d.dot(w) / d.norm();
        return d.norm() - L;
      };
      const double got = first_entry_along(p, gap_deriv, tol);
      if (dip > 0) {
        ++trials;
        if (got != kNoHit) ++found;
        CHECK(got != kNoHit);
        if (got != kNoHit) {  // the entry, on the way into the dip, in the sampled interval
          CHECK(got <= s_star);
          CHECK(got > s_star - p.s_max / p.samples);
          Vec3 y, w;
          p.eval(got, y, w);
          CHECK((y - q).norm() - L == Approx(0).margin(tol));
        }
      } else {
        CHECK(got == kNoHit);
      }
    }
  }
  CHECK(trials > 100);
  CHECK(found == trials);
}

TEST_CASE("first_entry on arcs and curves towards walls matches dense sampling", "[unit]") {
  // Tubes (volume-less and thick: faces and rims), plates (volume-less and thick: faces, vertical
  // and top edges) and the outer wall, placed where the path passes.
  Rng rng(99);
  const double r = 1.5e-3, tol = 2e-9 * r, depth = 1e-9 * r;
  Tally tally[5];
  for (int trial = 0; trial < 1500; ++trial) {
    const bool arc = rng.uniform() < 0.5;
    const double L_path = rng.uniform(2.5e-3, 3.5e-3);
    const double rho = rng.uniform(8e-3, 0.055);
    const Vec3 centre(rho * std::cos(trial * 0.7), rho * std::sin(trial * 0.7), rng.uniform(4e-3, 0.02));
    const Path p = arc ? random_arc(rng, centre, L_path) : random_curve(rng, rho, L_path, centre.z());
    if (!(p.s_max > 0)) continue;
    const Vec3 x = p.at(rng.uniform(0, p.s_max));
    const double rho_x = std::hypot(x.x(), x.y());
    const double thickness = rng.uniform() < 0.5 ? 0.0 : rng.uniform(0.5e-3, 2e-3);
    const int kind = trial % 5;
    Wall w;
    if (kind == 0) {  // tube face: the path passes about r from it
      const double a = rho_x + (rng.uniform() < 0.5 ? -1 : 1) * rng.uniform(0.8, 1.2) * r;
      w = Tube{a - 0.5 * thickness, a + 0.5 * thickness, 0.5};
    } else if (kind == 1) {  // tube rim: top near the path's height
      const double a = rho_x + rng.uniform(-1.2, 1.2) * r;
      w = Tube{a - 0.5 * thickness, a + 0.5 * thickness, x.z() - rng.uniform(0.0, 1.2) * r};
    } else if (kind == 2) {  // plate face or vertical edge
      const double ang = std::atan2(x.y(), x.x()) + rng.uniform(-1.2, 1.2) * r / rho_x;
      const double inner = rng.uniform() < 0.5 ? 0.0 : rho_x + rng.uniform(-1.5, 1.5) * r;
      w = Plate{ang, std::max(0.0, inner), 0.06, 0.5 * thickness, 0.5};
    } else if (kind == 3) {  // plate top edge
      const double ang = std::atan2(x.y(), x.x()) + rng.uniform(-1.2, 1.2) * r / rho_x;
      w = Plate{ang, 0.0, 0.06, 0.5 * thickness, x.z() - rng.uniform(0.0, 1.2) * r};
    } else {  // outer wall
      w = OuterWall{rho_x + rng.uniform(0.8, 1.2) * r};
    }
    auto gap = [&](const Vec3& y) { return signed_distance(w, y) - r; };
    auto gap_deriv = [&](const Vec3& y, const Vec3& v, double& dg) {
      const WallPoint wp = closest_point(w, y);
      dg = wp.normal.dot(v);
      return wp.distance - r;
    };
    if (!(gap(p.at(0)) > tol)) continue;  // the packer only follows walls it is clear of
    compare(p, gap, gap_deriv, tol, depth, tally[kind]);
  }
  for (int kind = 0; kind < 5; ++kind) {
    INFO("wall kind " << kind << ": " << tally[kind].hits << " hits, " << tally[kind].misses << " misses");
    CHECK(tally[kind].hits > 20);
    CHECK(tally[kind].misses > 20);
  }
}

TEST_CASE("first_hit_fall_wall matches a dense walk down the ray", "[unit]") {
  Rng rng(5);
  const double r = 1.5e-3;
  int hits = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const double thickness = rng.uniform() < 0.5 ? 0.0 : rng.uniform(0.5e-3, 2e-3);
    const double z_top = rng.uniform(0.01, 0.05);
    Wall w;
    Vec3 c0;
    if (trial % 2 == 0) {
      const double a = rng.uniform(0.01, 0.05);
      w = Tube{a - 0.5 * thickness, a + 0.5 * thickness, z_top};
      const double rho = a + rng.uniform(-1.5, 1.5) * (r + thickness), phi = rng.uniform(0, 2 * M_PI);
      c0 = Vec3(rho * std::cos(phi), rho * std::sin(phi), z_top + rng.uniform(1.1, 5) * r);
    } else {
      const double ang = rng.uniform(0, 2 * M_PI);
      w = Plate{ang, rng.uniform(0.0, 0.02), 0.06, 0.5 * thickness, z_top};
      const double u = rng.uniform(-0.01, 0.07), v = rng.uniform(-1.5, 1.5) * (r + thickness);
      c0 = Vec3(u * std::cos(ang) - v * std::sin(ang), u * std::sin(ang) + v * std::cos(ang),
                z_top + rng.uniform(1.1, 5) * r);
    }
    const double got = first_hit_fall_wall(w, c0, r);
    // dense walk down to the floor: first t with the sphere touching the wall
    const double t_max = c0.z() - r, dt = t_max / 50000;
    double ref = kNoHit;
    for (int i = 0; i <= 50000; ++i) {
      const double t = i * dt;
      if (signed_distance(w, c0 - t * Vec3::UnitZ()) - r <= 0) { ref = t; break; }
    }
    if (ref == kNoHit) {
      // a miss, or a touch too brief for the walk: then a reported hit grazes
      if (got != kNoHit && got < t_max)
        CHECK(signed_distance(w, c0 - got * Vec3::UnitZ()) - r == Approx(0).margin(1e-9 * r));
    } else {
      ++hits;
      REQUIRE(got != kNoHit);
      CHECK(got == Approx(ref).margin(1.01 * dt));
    }
  }
  CHECK(hits > 250);
}
