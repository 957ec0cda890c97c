#include "geometry/region_cells.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/wall_set.hpp"

namespace packbed {
namespace {

// A wedge cell in its own frame: the bounding plates' centre-lines at angles 0 and 2*alpha, each plate
// the solid {u >= inner, |v| <= h} in its (u along, v across) frame, clipped to the annulus [a, b].
// On the circle of radius rho a plate covers the arc [-beta, beta] about its centre-line (beta <= pi/2,
// see wedge_area), so any other plate's arc can reach into the wedge only through one of its ends and
// no farther than the bounding plate there: the bounding plates alone shape the cell, for any plate
// angles. Likewise the distance from a point to a plate grows with the angle between them (0..pi), so
// no other plate is nearer than the nearer bounding plate.
struct Wedge {
  double alpha, h, inner, a, b;
};

// Integrals of rho * acos(c/rho) and rho * asin(h/rho) (differentiate to check).
double acos_moment(double rho, double c) {
  return rho * rho / 2 * std::acos(std::min(1.0, c / rho)) - c / 2 * std::sqrt(std::max(0.0, rho * rho - c * c));
}
double asin_moment(double rho, double h) {
  return rho * rho / 2 * std::asin(std::min(1.0, h / rho)) + h / 2 * std::sqrt(std::max(0.0, rho * rho - h * h));
}

// Free area = integral over rho of rho * (free angle at rho). On the circle of radius rho a plate covers
// the angles [0, beta] from its centre-line with beta = 0 for rho <= inner, acos(inner/rho) while its
// inner edge face limits it (rho < hypot(inner, h)), asin(h/rho) beyond; the free angle is
// max(0, 2 alpha - 2 beta). The breakpoints split [a, b] into pieces with closed-form integrals.
double wedge_area(const Wedge& w) {
  const double corner = std::hypot(w.inner, w.h);  // radius of the plate's inner edge corner
  std::vector<double> breaks = {w.a, w.b, w.inner, corner};
  if (w.alpha < M_PI / 2) {  // radii where one plate alone covers half the wedge
    breaks.push_back(w.inner / std::cos(w.alpha));
    if (w.h > 0) breaks.push_back(w.h / std::sin(w.alpha));
  }
  for (double& r : breaks) r = std::clamp(r, w.a, w.b);
  std::sort(breaks.begin(), breaks.end());
  double area = 0;
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    const double p = breaks[k], q = breaks[k + 1];
    if (!(q > p)) continue;
    const double mid = (p + q) / 2, full = w.alpha * (q * q - p * p);
    if (mid <= w.inner) {
      area += full;
    } else if (mid < corner) {
      if (std::acos(w.inner / mid) < w.alpha)
        area += full - 2 * (acos_moment(q, w.inner) - acos_moment(p, w.inner));
    } else if (std::asin(w.h / mid) < w.alpha) {
      area += full - 2 * (asin_moment(q, w.h) - asin_moment(p, w.h));
    }
  }
  return area;
}

// Distance from the point at radius rho on the wedge's bisector to either bounding plate (0 inside).
double bisector_plate_distance(const Wedge& w, double rho) {
  const double du = std::max(0.0, w.inner - rho * std::cos(w.alpha));
  const double dv = std::max(0.0, rho * std::sin(w.alpha) - w.h);
  return std::hypot(du, dv);
}

// Largest inscribed sphere: at every radius the bisector is the best angle (the nearer plate's
// distance grows with the angle to it), so maximise over rho
//   s(rho) = min(b - rho, rho - a [only with a tube inside], plate distance(rho)).
// The first two form a concave tent, the plate distance is convex in rho (distance to a convex set
// along a line), so the maximum is at an end, the tent's apex, or where the plate distance meets one
// of the two lines. In each regime of the plate distance (inside, face, inner edge face, corner) that
// meeting point solves a linear equation (in the corner regime the rho^2 terms cancel because the
// lines have slope +-1); every solution is only a candidate, evaluated exactly.
double wedge_max_radius(const Wedge& w) {
  const bool tube_inside = w.a > 0;
  auto s = [&](double rho) {
    double v = std::min(w.b - rho, bisector_plate_distance(w, rho));
    if (tube_inside) v = std::min(v, rho - w.a);
    return v;
  };
  const double c = std::cos(w.alpha), sn = std::sin(w.alpha);
  std::vector<double> candidates = {w.a, w.b, (w.a + w.b) / 2};
  struct Line {
    double A, B;  // A + B rho
  };
  std::vector<Line> lines = {{w.b, -1}};
  if (tube_inside) lines.push_back({-w.a, 1});
  auto add = [&](double num, double den) {
    if (den != 0) candidates.push_back(num / den);
  };
  for (const Line& l : lines) {
    add(-l.A, l.B);                    // inside the plate: distance 0
    add(l.A + w.h, sn - l.B);          // broad face: rho sin(alpha) - h
    add(w.inner - l.A, l.B + c);       // inner edge face: inner - rho cos(alpha)
    add(l.A * l.A - w.inner * w.inner - w.h * w.h, -2 * (w.inner * c + w.h * sn + l.A * l.B));  // corner
  }
  double best = 0;
  for (double rho : candidates)
    if (std::isfinite(rho)) best = std::max(best, s(std::clamp(rho, w.a, w.b)));
  return best;
}

}  // namespace

std::vector<RegionCell> region_cells(const Scene& scene) {
  const double face = outer_face_radius(scene);
  const double ht = scene.inserts.count > 0 ? scene.inserts.thickness / 2 : 0.0;
  // Free radial intervals, inside out: axis .. first tube, between tubes, last tube .. outer wall.
  std::vector<double> bounds = {0.0};
  for (double r : scene.inserts.radii) {
    bounds.push_back(r - ht);
    bounds.push_back(r + ht);
  }
  bounds.push_back(face);

  std::vector<double> angles = scene.plates.angles;
  std::sort(angles.begin(), angles.end());
  const int m = static_cast<int>(angles.size());
  const double hp = scene.plates.thickness / 2, inner = scene.plates.inner_radius;

  std::vector<RegionCell> cells;
  for (std::size_t k = 0; k + 1 < bounds.size(); k += 2) {
    RegionCell base;
    base.annulus = static_cast<int>(k / 2);
    base.r_min = bounds[k];
    base.r_max = bounds[k + 1];
    base.name = "annulus " + std::to_string(base.annulus + 1);
    if (m == 0 || base.r_max <= inner) {
      base.theta_max = 2 * M_PI;
      base.area = M_PI * (base.r_max * base.r_max - base.r_min * base.r_min);
      base.max_radius = base.r_min > 0 ? (base.r_max - base.r_min) / 2 : base.r_max;
      cells.push_back(base);
      continue;
    }
    for (int j = 0; j < m; ++j) {
      RegionCell cell = base;
      cell.split = true;
      cell.sector = j;
      cell.name += " / sector " + std::to_string(j + 1);
      cell.theta_min = angles[j];
      cell.theta_max = j + 1 < m ? angles[j + 1] : angles[0] + 2 * M_PI;
      cell.half_thickness = hp;
      cell.plate_inner_radius = inner;
      const Wedge w{(cell.theta_max - cell.theta_min) / 2, hp, inner, cell.r_min, cell.r_max};
      cell.area = wedge_area(w);
      cell.max_radius = wedge_max_radius(w);
      cells.push_back(cell);
    }
  }
  return cells;
}

bool contains(const RegionCell& cell, double x, double y) {
  const double rho = std::hypot(x, y);
  if (rho < cell.r_min || rho > cell.r_max) return false;
  if (!cell.split) return true;
  const double width = cell.theta_max - cell.theta_min;
  double psi = std::fmod(std::atan2(y, x) - cell.theta_min, 2 * M_PI);
  if (psi < 0) psi += 2 * M_PI;
  if (psi > width) return false;
  // Angles from the two bounding plates' centre-lines; inside either plate is wall, not cell.
  for (double delta : {psi, width - psi}) {
    const double u = rho * std::cos(delta), v = rho * std::abs(std::sin(delta));
    if (u >= cell.plate_inner_radius && v <= cell.half_thickness) return false;
  }
  return true;
}

std::vector<std::string> inaccessible_cells(const std::vector<RegionCell>& cells, double radius) {
  std::vector<std::string> names;
  for (const RegionCell& c : cells)
    if (c.max_radius < radius) names.push_back(c.name);
  return names;
}

}  // namespace packbed
