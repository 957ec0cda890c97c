#pragma once
// Geometric first-hit kernels for the drop-and-roll packer: a sphere centre moving along a vertical
// ray, a circular arc or any parametrised path, against the offset surfaces of spheres, planes and
// walls. Free functions in the DynamO manner: numerically stable root forms (products of roots
// instead of differences), clamped, and with an explicit rule for obstacles already touched at the
// start of a motion (the caller says so; a touched obstacle is only hit again after the path has
// left it and comes back).
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/vec.hpp"
#include "geometry/wall.hpp"

namespace packbed {

constexpr double kNoHit = std::numeric_limits<double>::infinity();

// ---- vertical ray c(t) = c0 - t e_z, t >= 0 ----

// First t at which the centre reaches the offset sphere |c - q| = L from outside. A start inside
// the offset sphere while approaching it gives 0. Obstacles touched at the start are never hit
// again by a straight ray (offset spheres are convex), so callers skip them.
double first_hit_fall_sphere(const Vec3& c0, const Vec3& q, double L);

// First t at which a falling sphere of radius r meets a wall from above: the floor (z = r) or the
// top face, rim or top edge of a tube or plate (their offset surfaces). Vertical faces never stop a
// vertical ray. kNoHit if the ray passes beside the wall.
double first_hit_fall_wall(const Wall& wall, const Vec3& c0, double r);

// ---- circle c(theta) = centre + radius (cos theta e1 + sin theta e2), theta in [0, theta_max] ----

struct Circle {
  Vec3 centre = Vec3::Zero();
  Vec3 e1 = Vec3::UnitX();  // unit, from centre to the start point (theta = 0)
  Vec3 e2 = Vec3::UnitY();  // unit, perpendicular to e1: direction of motion at theta = 0
  double radius = 0.0;
  Vec3 at(double theta) const {
    return centre + radius * (std::cos(theta) * e1 + std::sin(theta) * e2);
  }
  Vec3 velocity(double theta) const {
    return radius * (-std::sin(theta) * e1 + std::cos(theta) * e2);
  }
};

// f(theta) = A + B cos theta + C sin theta. First theta in (0, theta_max] at which f changes sign
// relative to its sign just after 0 (f(0) = 0 counts by its derivative, then its curvature).
// kNoHit if none. Used for support loss and end-of-descent along arcs.
double first_sign_change_trig(double A, double B, double C, double theta_max);

// First theta at which the arc enters the offset sphere |c - q| = L. With `touching` the start is on
// the offset sphere already; then only a later re-entry counts (the closed form 2 atan2(C, B)).
double first_hit_circle_sphere(const Circle& path, double theta_max, const Vec3& q, double L,
                               bool touching);

// First theta at which the arc reaches the half-space boundary n . c = offset from the side
// n . c > offset (e.g. the floor's offset plane z = r with n = e_z).
double first_hit_circle_plane(const Circle& path, double theta_max, const Vec3& n, double offset,
                              bool touching);

// ---- any smooth path, by bracketing ----

// First s in [0, s_max] at which g(s) <= 0, for a gap function g with derivative dg (g(s, dg)
// returns g and writes dg), given its samples g_at[i], dg_at[i] at s_i = s_max i / samples,
// i = 0..samples (a stage's sample positions are shared by all its obstacles, so callers compute
// them once). A sign change is refined by regula falsi on g, and a sampled interval whose
// derivative goes from negative to positive is searched for its minimum first, so grazing dips
// between samples are found too. A start with g(0) <= tol counts as touching: the obstacle is armed
// only once the gap has opened beyond tol.
template <class GapFn>
double first_entry_sampled(GapFn&& g, const double* g_at, const double* dg_at, double s_max,
                           int samples, double tol) {
  bool armed = g_at[0] > tol;
  double sa = 0.0, dga = dg_at[0];
  auto bisect_root = [&](double lo, double hi) {
    // invariant: g(lo) > 0 >= g(hi). Illinois regula falsi: superlinear, and bracketing, so it
    // cannot leave the interval; stops once the bracket is far below the contact tolerance.
    double d;
    double glo = g(lo, d), ghi = g(hi, d);
    int side = 0;
    for (int it = 0; it < 100 && hi - lo > 1e-15 * s_max; ++it) {
      double mid = (lo * ghi - hi * glo) / (ghi - glo);
      if (!(mid > lo && mid < hi)) mid = 0.5 * (lo + hi);
      const double gm = g(mid, d);
      if (gm > 0) {
        lo = mid; glo = gm;
        if (side == -1) ghi *= 0.5;
        side = -1;
        if (gm < 1e-3 * tol) break;
      } else {
        hi = mid; ghi = gm;
        if (side == 1) glo *= 0.5;
        side = 1;
      }
    }
    return lo;  // the last point outside: the caller snaps onto the surface
  };
  for (int i = 1; i <= samples; ++i) {
    const double s = s_max * i / samples;
    const double gb = g_at[i], dgb = dg_at[i];
    if (!armed) {
      if (gb > tol) armed = true;
      sa = s; dga = dgb;
      continue;
    }
    if (gb <= 0) return bisect_root(sa, s);
    if (dga < 0 && dgb > 0) {  // a minimum inside: does it dip below zero?
      // Locate it by Illinois regula falsi on g' (superlinear, bracketing; plain bisection took
      // ~50 path evaluations), leaving as soon as a point inside is seen or the gap cannot close:
      // across a simple minimum |g'| stays below its values at the bracket ends, so
      // g >= g(mid) - max|g'| (hi - lo) on the bracket.
      double lo = sa, hi = s, dlo = dga, dhi = dgb;  // dlo, dhi: scaled by Illinois
      double slope = std::max(-dga, dgb);             // true |g'| bound at the bracket ends
      int side = 0;
      for (int it = 0; it < 100 && hi - lo > 1e-15 * s_max; ++it) {
        double mid = (lo * dhi - hi * dlo) / (dhi - dlo);
        if (!(mid > lo && mid < hi)) mid = 0.5 * (lo + hi);
        double d;
        const double gm = g(mid, d);
        if (gm <= 0) return bisect_root(sa, mid);
        if (d < 0) {
          lo = mid; dlo = d;
          if (side == -1) dhi *= 0.5;
          side = -1;
        } else {
          hi = mid; dhi = d;
          if (side == 1) dlo *= 0.5;
          side = 1;
        }
        slope = std::max(slope, std::abs(d));
        if (gm > slope * (hi - lo)) break;  // no dip below zero in what is left
      }
    }
    sa = s; dga = dgb;
  }
  return kNoHit;
}

// first_entry_sampled with the samples taken from g itself.
template <class GapFn>
double first_entry(GapFn&& g, double s_max, int samples, double tol) {
  std::vector<double> g_at(static_cast<std::size_t>(samples) + 1), dg_at(g_at.size());
  for (int i = 0; i <= samples; ++i) g_at[i] = g(s_max * i / samples, dg_at[i]);
  return first_entry_sampled(g, g_at.data(), dg_at.data(), s_max, samples, tol);
}

// First sign change of a scalar function f on (0, s_max] relative to the sign of f just after 0,
// by sampling and bisection; kNoHit if none is seen.
template <class Fn>
double first_sign_change(Fn&& f, double s_max, int samples) {
  double prev_s = 0.0;
  double f0 = f(0.0);
  int sign0 = 0;
  if (f0 > 0) sign0 = 1; else if (f0 < 0) sign0 = -1;
  for (int i = 1; i <= samples; ++i) {
    const double s = s_max * i / samples;
    const double fs = f(s);
    if (sign0 == 0) {  // f(0) = 0: adopt the sign of the first sample
      sign0 = fs > 0 ? 1 : (fs < 0 ? -1 : 0);
      prev_s = s;
      continue;
    }
    if (fs * sign0 <= 0) {
      double lo = prev_s, hi = s;
      for (int it = 0; it < 200 && hi - lo > 1e-15 * s_max; ++it) {
        const double mid = 0.5 * (lo + hi);
        if (f(mid) * sign0 > 0) lo = mid; else hi = mid;
      }
      return hi;
    }
    prev_s = s;
  }
  return kNoHit;
}

}  // namespace packbed
