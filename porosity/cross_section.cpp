#include "porosity/cross_section.hpp"

#include <algorithm>
#include <cmath>

namespace packbed::porosity {
namespace {

// Area of the part of a disk of radius R beyond a chord at distance d from its centre (d may be
// negative: then the larger part). atan2 form keeps precision when the chord is near the rim.
double segment_area(double R, double d) {
  if (d >= R) return 0.0;
  if (d <= -R) return M_PI * R * R;
  const double h = std::sqrt((R - d) * (R + d));
  return R * R * std::atan2(h, d) - d * h;
}

struct Circle {
  double cx, cy, R;
};

// Everything below works in the frame of the query disk's centre, so areas of small disks near a
// large circle are not computed as differences of large numbers more than necessary.
struct Constraints {
  Circle circles[2];
  int n_circles = 0;
  HalfPlane lines[8];
  int n_lines = 0;

  double circle_value(int i, double px, double py) const {  // >= 0 inside
    const Circle& c = circles[i];
    return c.R - std::hypot(px - c.cx, py - c.cy);
  }
  double line_value(int k, double px, double py) const {
    return lines[k].nx * px + lines[k].ny * py - lines[k].offset;
  }
};

// Area of the intersection of the disks and half-planes by Green's theorem: walk each circle and
// each line, keep the parts inside every other constraint, and add (1/2) * integral of (x dy - y dx).
// The intersection of convex sets is convex, so each line contributes one segment; a circle may
// contribute several arcs (a strip crossing it), found by splitting at every crossing point.
double convex_area(const Constraints& k, double scale) {
  const double tol = 1e-13 * scale;
  double twice_area = 0.0;
  double angles[2 * 2 + 2 * 8 + 2];
  for (int i = 0; i < k.n_circles; ++i) {
    const Circle& ci = k.circles[i];
    int n = 0;
    for (int j = 0; j < k.n_circles; ++j) {
      if (j == i) continue;
      const Circle& cj = k.circles[j];
      const double dx = cj.cx - ci.cx, dy = cj.cy - ci.cy, c = std::hypot(dx, dy);
      if (c == 0.0 || c >= ci.R + cj.R || c <= std::fabs(ci.R - cj.R)) continue;
      const double base = std::atan2(dy, dx);
      const double cosang = (c * c + ci.R * ci.R - cj.R * cj.R) / (2 * c * ci.R);
      const double half = std::acos(std::clamp(cosang, -1.0, 1.0));
      angles[n++] = base - half;
      angles[n++] = base + half;
    }
    for (int l = 0; l < k.n_lines; ++l) {
      const HalfPlane& h = k.lines[l];
      const double dist = h.offset - (h.nx * ci.cx + h.ny * ci.cy);  // signed, along n
      if (std::fabs(dist) >= ci.R) continue;
      const double base = std::atan2(h.ny, h.nx);
      const double half = std::acos(dist / ci.R);
      angles[n++] = base - half;
      angles[n++] = base + half;
    }
    auto arc_inside = [&](double t) {
      const double px = ci.cx + ci.R * std::cos(t), py = ci.cy + ci.R * std::sin(t);
      for (int j = 0; j < k.n_circles; ++j)
        if (j != i && k.circle_value(j, px, py) < -tol) return false;
      for (int l = 0; l < k.n_lines; ++l)
        if (k.line_value(l, px, py) < -tol) return false;
      return true;
    };
    auto add_arc = [&](double ta, double tb) {
      twice_area += ci.R * ci.R * (tb - ta) +
                    ci.R * (ci.cx * (std::sin(tb) - std::sin(ta)) - ci.cy * (std::cos(tb) - std::cos(ta)));
    };
    if (n == 0) {
      if (arc_inside(0.0)) twice_area += 2 * M_PI * ci.R * ci.R;
      continue;
    }
    for (int m = 0; m < n; ++m) angles[m] = std::remainder(angles[m], 2 * M_PI);
    std::sort(angles, angles + n);
    for (int m = 0; m < n; ++m) {
      const double ta = angles[m], tb = m + 1 < n ? angles[m + 1] : angles[0] + 2 * M_PI;
      if (tb - ta <= 0.0) continue;
      if (arc_inside(0.5 * (ta + tb))) add_arc(ta, tb);
    }
  }
  for (int l = 0; l < k.n_lines; ++l) {
    const HalfPlane& h = k.lines[l];
    const double p0x = h.offset * h.nx, p0y = h.offset * h.ny;
    const double dx = h.ny, dy = -h.nx;  // direction with the kept side on the left
    double s_lo = -INFINITY, s_hi = INFINITY;
    bool empty = false;
    for (int j = 0; j < k.n_circles && !empty; ++j) {
      const Circle& c = k.circles[j];
      const double ox = p0x - c.cx, oy = p0y - c.cy;
      const double sm = -(ox * dx + oy * dy);
      const double q = c.R * c.R - (ox * ox + oy * oy - sm * sm);
      if (q <= 0) {
        empty = true;
        break;
      }
      const double w = std::sqrt(q);
      s_lo = std::max(s_lo, sm - w);
      s_hi = std::min(s_hi, sm + w);
    }
    for (int j = 0; j < k.n_lines && !empty; ++j) {
      if (j == l) continue;
      const HalfPlane& g = k.lines[j];
      const double a = g.nx * dx + g.ny * dy, b = g.offset - (g.nx * p0x + g.ny * p0y);
      if (std::fabs(a) < 1e-15) {
        if (b > tol) empty = true;
        continue;
      }
      if (a > 0) s_lo = std::max(s_lo, b / a);
      else s_hi = std::min(s_hi, b / a);
    }
    if (empty || !(s_hi > s_lo) || !std::isfinite(s_lo) || !std::isfinite(s_hi)) continue;
    const double ax = p0x + s_lo * dx, ay = p0y + s_lo * dy;
    const double bx = p0x + s_hi * dx, by = p0y + s_hi * dy;
    twice_area += ax * by - ay * bx;
  }
  return std::max(0.0, 0.5 * twice_area);
}

// Two plates half a turn apart bound the same half-plane up to rounding (sin(pi) != 0); one copy
// must go, or the shared boundary would be walked twice.
bool is_duplicate(const Constraints& k, const HalfPlane& h, double scale) {
  for (int j = 0; j < k.n_lines; ++j)
    if (std::fabs(k.lines[j].nx - h.nx) < 1e-12 && std::fabs(k.lines[j].ny - h.ny) < 1e-12 &&
        std::fabs(k.lines[j].offset - h.offset) < 1e-12 * scale)
      return true;
  return false;
}

// Constraint set for disk ∩ circle(a) ∩ half-planes, shifted to the disk's centre.
Constraints shifted(const ConvexPiece& piece, double a, double x, double y, double rho) {
  Constraints k;
  k.circles[k.n_circles++] = {0.0, 0.0, rho};
  if (!(std::fabs(x) < 1e-300 && std::fabs(y) < 1e-300 && a == rho))  // coincident circles: one is enough
    k.circles[k.n_circles++] = {-x, -y, a};
  for (const HalfPlane& h : piece.half_planes) {
    const HalfPlane s{h.nx, h.ny, h.offset - (h.nx * x + h.ny * y)};
    if (!is_duplicate(k, s, rho) && k.n_lines < 8) k.lines[k.n_lines++] = s;
  }
  return k;
}

double disk_in_circle_and_lines(const ConvexPiece& piece, double a, double x, double y, double rho) {
  if (piece.half_planes.empty()) return lens_area(rho, a, std::hypot(x, y));
  return convex_area(shifted(piece, a, x, y, rho), rho);
}

}  // namespace

ConvexPiece wedge_piece(double a_min, double a_max, double theta_min, double theta_max, double half_thickness) {
  ConvexPiece p{a_min, a_max, {}};
  // Left of the ray at theta_min, right of the ray at theta_max, each offset by the half-thickness.
  p.half_planes.push_back({-std::sin(theta_min), std::cos(theta_min), half_thickness});
  p.half_planes.push_back({std::sin(theta_max), -std::cos(theta_max), half_thickness});
  return p;
}

double lens_area(double r1, double r2, double c) {
  if (c >= r1 + r2) return 0.0;
  if (c <= std::fabs(r1 - r2)) {
    const double r = std::min(r1, r2);
    return M_PI * r * r;
  }
  // Chord of the radical line at distance d1 from centre 1, d2 from centre 2.
  const double d1 = (c * c + r1 * r1 - r2 * r2) / (2 * c);
  const double d2 = (c * c + r2 * r2 - r1 * r1) / (2 * c);
  return segment_area(r1, d1) + segment_area(r2, d2);
}

double disk_area_in(const ConvexPiece& piece, double x, double y, double rho) {
  if (rho <= 0) return 0.0;
  double a = disk_in_circle_and_lines(piece, piece.a_max, x, y, rho);
  if (piece.a_min > 0) a -= disk_in_circle_and_lines(piece, piece.a_min, x, y, rho);
  return std::max(0.0, a);
}

double disk_area_in(const CrossSection& section, double x, double y, double rho) {
  double a = 0.0;
  for (const SignedPiece& p : section.pieces) a += p.sign * disk_area_in(p.piece, x, y, rho);
  return std::max(0.0, a);
}

double area(const ConvexPiece& piece) {
  // The piece itself: circle(a) ∩ half-planes, via the same Green walk with one circle.
  auto part = [&](double a) {
    if (piece.half_planes.empty()) return M_PI * a * a;
    Constraints k;
    k.circles[k.n_circles++] = {0.0, 0.0, a};
    for (const HalfPlane& h : piece.half_planes) {
      if (!is_duplicate(k, h, a) && k.n_lines < 8) k.lines[k.n_lines++] = h;
    }
    return convex_area(k, a);
  };
  double s = part(piece.a_max);
  if (piece.a_min > 0) s -= part(piece.a_min);
  return std::max(0.0, s);
}

double area(const CrossSection& section) {
  double a = 0.0;
  for (const SignedPiece& p : section.pieces) a += p.sign * area(p.piece);
  return std::max(0.0, a);
}

namespace {
bool piece_contains(const ConvexPiece& piece, double x, double y) {
  const double r = std::hypot(x, y);
  if (r > piece.a_max || r < piece.a_min) return false;
  for (const HalfPlane& h : piece.half_planes)
    if (h.nx * x + h.ny * y < h.offset) return false;
  return true;
}
}  // namespace

bool contains(const CrossSection& section, double x, double y) {
  // Signed pieces: inside when the signed count of containing pieces is positive.
  double s = 0.0;
  for (const SignedPiece& p : section.pieces)
    if (piece_contains(p.piece, x, y)) s += p.sign;
  return s > 0.5;
}

void critical_radii(const ConvexPiece& piece, double x, double y, std::vector<double>& out) {
  const double c = std::hypot(x, y);
  double circles[2];
  int nc = 0;
  circles[nc++] = piece.a_max;
  if (piece.a_min > 0) circles[nc++] = piece.a_min;
  for (int i = 0; i < nc; ++i) {
    out.push_back(std::fabs(circles[i] - c));
    out.push_back(circles[i] + c);
  }
  const auto& hp = piece.half_planes;
  for (std::size_t l = 0; l < hp.size(); ++l) {
    out.push_back(std::fabs(hp[l].nx * x + hp[l].ny * y - hp[l].offset));
    // Vertices: line ∩ line.
    for (std::size_t j = l + 1; j < hp.size(); ++j) {
      const double det = hp[l].nx * hp[j].ny - hp[l].ny * hp[j].nx;
      if (std::fabs(det) < 1e-15) continue;
      const double vx = (hp[l].offset * hp[j].ny - hp[j].offset * hp[l].ny) / det;
      const double vy = (hp[l].nx * hp[j].offset - hp[j].nx * hp[l].offset) / det;
      out.push_back(std::hypot(vx - x, vy - y));
    }
    // Vertices: line ∩ circle.
    for (int i = 0; i < nc; ++i) {
      const double a = circles[i], d = hp[l].offset;
      if (std::fabs(d) >= a) continue;
      const double w = std::sqrt(a * a - d * d);
      const double px = d * hp[l].nx, py = d * hp[l].ny, tx = hp[l].ny, ty = -hp[l].nx;
      out.push_back(std::hypot(px + w * tx - x, py + w * ty - y));
      out.push_back(std::hypot(px - w * tx - x, py - w * ty - y));
    }
  }
}

int classify_disk(const ConvexPiece& piece, double x, double y, double rho) {
  const double c = std::hypot(x, y);
  if (c - rho >= piece.a_max || c + rho <= piece.a_min) return -1;
  bool inside = c + rho <= piece.a_max && c - rho >= piece.a_min;
  for (const HalfPlane& h : piece.half_planes) {
    const double v = h.nx * x + h.ny * y - h.offset;
    if (v <= -rho) return -1;
    if (v < rho) inside = false;
  }
  return inside ? 1 : 0;
}

}  // namespace packbed::porosity
