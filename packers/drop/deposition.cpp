#include "packers/drop/deposition.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <type_traits>
#include <variant>

#include "geometry/first_hit.hpp"
#include "packers/drop/contact_cone.hpp"

namespace packbed::drop {

// The local shape of a touched obstacle, as the motion of the centre sees it (outside the anonymous
// namespace: Contact, declared in the header, holds one).
enum class Shape {
  pivot,     // a point the centre keeps a fixed distance from: a sphere centre, a rim/edge/corner
  plane,     // a vertical flat face (plate side)
  cylinder,  // a vertical cylindrical face (tube, outer wall) or a plate's vertical edge line
  flat,      // a face whose normal is up (the floor, a thick wall's top): supports on its own
};

namespace {

bool trace_on() {
  static const bool on = std::getenv("PACKBED_DROP_TRACE") != nullptr;
  return on;
}

const Vec3 kUp = Vec3::UnitZ();

// Whether a touched point with an upward normal lies inside a flat face (floor, the top of a thick
// tube or plate) rather than on a rim or edge, where the sphere would roll off.
bool on_flat_top(const Wall& w, const Vec3& p) {
  const double eps = 1e-12;
  if (std::holds_alternative<Floor>(w)) return true;
  if (const Tube* t = std::get_if<Tube>(&w)) {
    const double rho = std::sqrt(p.x() * p.x() + p.y() * p.y());
    return rho > t->r_inner + eps && rho < t->r_outer - eps;
  }
  if (const Plate* q = std::get_if<Plate>(&w)) {
    const double u = p.x() * std::cos(q->angle) + p.y() * std::sin(q->angle);
    const double v = -p.x() * std::sin(q->angle) + p.y() * std::cos(q->angle);
    return u > q->r_inner + eps && u < q->r_outer - eps && std::abs(v) < q->half_thickness - eps;
  }
  return false;
}

// closest_point for the common cases of the packing loop, without the general clamp: the faces of
// the outer wall and of tubes below their top (radial distance and normal). Everything else, rims
// and tops included, goes to the general query. Same conventions as geometry/wall.cpp.
WallPoint fast_wall_point(const Wall& w, const Vec3& x) {
  if (const OuterWall* o = std::get_if<OuterWall>(&w)) {
    const double rho = std::sqrt(x.x() * x.x() + x.y() * x.y());
    const Vec3 er = rho > 0 ? Vec3(x.x() / rho, x.y() / rho, 0) : Vec3(1, 0, 0);
    return {Vec3(o->radius * er.x(), o->radius * er.y(), x.z()), -er, o->radius - rho};
  }
  if (const Tube* t = std::get_if<Tube>(&w)) {
    const double rho = std::sqrt(x.x() * x.x() + x.y() * x.y());
    if (x.z() <= t->z_top && x.z() >= 0 && rho > 0 && (rho < t->r_inner || rho > t->r_outer)) {
      const Vec3 er(x.x() / rho, x.y() / rho, 0);
      if (rho < t->r_inner)
        return {Vec3(t->r_inner * er.x(), t->r_inner * er.y(), x.z()), -er, t->r_inner - rho};
      return {Vec3(t->r_outer * er.x(), t->r_outer * er.y(), x.z()), er, rho - t->r_outer};
    }
  }
  return closest_point(w, x);
}

Vec3 horizontal_unit(const Vec3& v) {
  Vec3 h(v.x(), v.y(), 0);
  const double n = h.norm();
  return n > 0 ? Vec3(h / n) : Vec3(1, 0, 0);
}

}  // namespace

struct Contact {
  int obstacle = -1;
  Shape shape = Shape::pivot;
  Vec3 normal = Vec3::Zero();  // unit, from the obstacle towards the centre
  Vec3 point = Vec3::Zero();   // pivot point; for a cylinder a point on its vertical axis
  double L = 0;                // pivot: distance kept; cylinder: radius of the centre's path
};

// One motion stage: a fall, an arc (one pivot, two pivots, pivot + plane), or the curve on which
// the centre keeps its distance from a pivot and from a vertical cylinder axis (no closed form
// worth having: it is followed through its parametrisation by the azimuth about the axis).
struct MotionStage {
  enum class Kind { fall, arc, curve } kind = Kind::fall;
  Vec3 c0 = Vec3::Zero();
  Circle arc;
  // Curve: the centre stays axis_distance from the vertical axis through wall_axis and
  // pivot_distance from the pivot; s is the azimuth turned about that axis since start_azimuth,
  // in the direction turn (+1 anticlockwise, -1 clockwise seen from above).
  Vec3 wall_axis = Vec3::Zero();
  double axis_distance = 0, start_azimuth = 0, turn = 1;
  Vec3 pivot = Vec3::Zero();
  double pivot_distance = 0;
  double s_end = 0;

  Vec3 at(double s) const {
    if (kind == Kind::fall) return c0 - s * kUp;
    if (kind == Kind::arc) return arc.at(s);
    const double psi = start_azimuth + turn * s;
    const double x = wall_axis.x() + axis_distance * std::cos(psi), y = wall_axis.y() + axis_distance * std::sin(psi);
    const double dx = x - pivot.x(), dy = y - pivot.y(), L = pivot_distance;
    return {x, y, pivot.z() + std::sqrt(std::max(0.0, L * L - dx * dx - dy * dy))};
  }
  // Position and velocity with one evaluation of the trigonometric functions.
  void eval(double s, Vec3& x, Vec3& v) const {
    if (kind == Kind::fall) {
      x = c0 - s * kUp;
      v = -kUp;
      return;
    }
    if (kind == Kind::arc) {
      const double cs = std::cos(s), sn = std::sin(s);
      x = arc.centre + arc.radius * (cs * arc.e1 + sn * arc.e2);
      v = arc.radius * (-sn * arc.e1 + cs * arc.e2);
      return;
    }
    const double psi = start_azimuth + turn * s, cs = std::cos(psi), sn = std::sin(psi);
    const double px = wall_axis.x() + axis_distance * cs, py = wall_axis.y() + axis_distance * sn;
    const double dx = px - pivot.x(), dy = py - pivot.y(), L = pivot_distance;
    const double root = std::sqrt(std::max(1e-300, L * L - dx * dx - dy * dy));
    const double vx = -turn * axis_distance * sn, vy = turn * axis_distance * cs;
    x = Vec3(px, py, pivot.z() + root);
    v = Vec3(vx, vy, -(dx * vx + dy * vy) / root);
  }
  // A ball that contains the whole stage path (for neighbour coverage and prefilters).
  void bounds(Vec3& centre, double& radius) const {
    if (kind == Kind::arc) {
      centre = arc.at(0.5 * s_end);
      radius = 2 * arc.radius * std::sin(0.25 * std::min(s_end, 2 * M_PI)) * (1 + 1e-12);
    } else {
      // Curve: box of samples, widened by the longest chord between neighbouring samples.
      Vec3 lo = c0, hi = c0, prev = c0;
      double chord = 0;
      for (int i = 1; i <= 16; ++i) {
        const Vec3 x = at(s_end * i / 16);
        lo = lo.cwiseMin(x);
        hi = hi.cwiseMax(x);
        chord = std::max(chord, (x - prev).norm());
        prev = x;
      }
      centre = 0.5 * (lo + hi);
      radius = 0.5 * (hi - lo).norm() + chord;
    }
  }
};

namespace {

// What a stage planner decided: follow the stage it filled in, or rest where the sphere is, carried
// by `supports` contacts.
struct Plan {
  bool rests = false;
  int supports = 0;
};
constexpr Plan kMove{};
Plan rest_on(int supports) { return {true, supports}; }

// Roll on one pivot a: the great circle of the offset sphere in the vertical plane of the downhill
// direction, until the contact normal is horizontal (the equator: support lost, the sphere falls).
// Exactly on top of the pivot (forced, or no downhill component) any downhill great circle that no
// other contact blocks will do: its azimuth is drawn; boxed in, the sphere rests on its contacts.
Plan plan_roll_on_one(const Contact& a, const Vec3& c, const Vec3& downhill, bool forced,
                      const std::vector<Vec3>& normals, Rng& rng, MotionStage& st) {
  st.kind = MotionStage::Kind::arc;
  st.arc.centre = a.point;
  st.arc.radius = (c - a.point).norm();
  st.arc.e1 = (c - a.point) / st.arc.radius;
  Vec3 e2 = downhill - downhill.dot(st.arc.e1) * st.arc.e1;
  if (forced || e2.norm() < 1e-12) {
    bool free = false;
    for (int attempt = 0; attempt < 64 && !free; ++attempt) {
      const double phi = 2 * M_PI * rng.uniform();
      e2 = Vec3(std::cos(phi), std::sin(phi), 0);
      e2 -= e2.dot(st.arc.e1) * st.arc.e1;
      free = true;
      for (const Vec3& n : normals) free = free && n.dot(e2) >= -1e-8 * e2.norm();
    }
    if (!free) return rest_on(static_cast<int>(normals.size()));
  }
  st.arc.e2 = e2.normalized();
  st.s_end = std::atan2(st.arc.e1.z(), -st.arc.e2.z());
  if (!(st.s_end > 0)) st.s_end = 0.5 * M_PI;
  return kMove;
}

// Roll on two: pivot a with a second pivot b (rotation about the line through both) or with a plate
// face b (rotation about the face's normal through a). The arc ends at its lowest point or where one
// support is lost. Exactly above the line of the supports (forced) the sphere goes either way down
// the groove that no other contact blocks; at the bottom of the circle it rests on the two.
Plan plan_roll_on_two(const Contact& a, const Contact& b, const Vec3& c, const Vec3& downhill, bool forced,
                      const std::vector<Vec3>& normals, Rng& rng, MotionStage& st) {
  st.kind = MotionStage::Kind::arc;
  const Vec3 axis = b.shape == Shape::pivot ? Vec3((b.point - a.point).normalized()) : b.normal;
  const Vec3 o = a.point + (c - a.point).dot(axis) * axis;  // centre of the arc: the foot of c on the axis
  st.arc.centre = o;
  st.arc.radius = (c - o).norm();
  st.arc.e1 = (c - o) / st.arc.radius;
  Vec3 e2 = axis.cross(st.arc.e1).normalized();
  if (e2.dot(downhill) < 0) e2 = -e2;
  if (forced) {
    if (st.arc.e1.z() < 0) return rest_on(2);  // bottom of the circle: a genuine two-support rest
    if (rng.uniform() < 0.5) e2 = -e2;
    auto blocked = [&](const Vec3& t) {
      for (const Vec3& n : normals)
        if (n.dot(t) < -1e-8) return true;
      return false;
    };
    if (blocked(e2)) e2 = -e2;
    if (blocked(e2)) return rest_on(static_cast<int>(normals.size()));
  }
  st.arc.e2 = e2;
  const Vec3& e1 = st.arc.e1;
  const double rho = st.arc.radius;
  const double lowest = std::min(M_PI, first_sign_change_trig(0.0, e2.z(), -e1.z(), M_PI));
  // Descent ends at the lowest point of the circle, where the vertical velocity changes sign; the
  // support of one contact is lost where up lies in the plane of the other's normal and the
  // tangent: det(e_z, n_other(theta), t(theta)) = det_const + det_cos cos + det_sin sin (see
  // first_hit.hpp). Towards a pivot p the normal is (o - p) + rho (cos e1 + sin e2): a fixed part
  // and one that turns with the arc; a plate face's normal is fixed.
  auto loss = [&](const Contact& other) {
    const bool pivot = other.shape == Shape::pivot;
    const Vec3 normal_fixed_part = pivot ? Vec3(o - other.point) : other.normal;
    const double normal_turning_length = pivot ? rho : 0.0;
    const double det_const = normal_turning_length * kUp.dot(e1.cross(e2));
    const double det_cos = kUp.dot(normal_fixed_part.cross(e2)), det_sin = -kUp.dot(normal_fixed_part.cross(e1));
    return first_sign_change_trig(det_const, det_cos, det_sin, M_PI);
  };
  st.s_end = std::min({lowest, loss(a), loss(b)});
  return kMove;
}

// Roll along a wall: pivot a with a vertical cylinder b (a tube face, the outer wall or a plate's
// vertical edge). The centre keeps its distances from the pivot and from the cylinder's axis and
// is followed by the azimuth about that axis; the curve ends where descent stops, a support is
// lost, or the horizontal distance to the pivot would exceed the pivot distance. If the pivot is at
// its equator already it carries nothing: the sphere falls along the wall instead.
Plan plan_roll_along_wall(const Contact& a, const Contact& b, const Vec3& c, const Vec3& downhill, bool forced,
                          Rng& rng, MotionStage& st) {
  st.kind = MotionStage::Kind::curve;
  st.wall_axis = b.point;
  st.pivot = a.point;
  st.pivot_distance = (c - a.point).norm();
  st.axis_distance = Vec3(c.x() - st.wall_axis.x(), c.y() - st.wall_axis.y(), 0).norm();
  st.start_azimuth = std::atan2(c.y() - st.wall_axis.y(), c.x() - st.wall_axis.x());
  const Vec3 azimuthal(-std::sin(st.start_azimuth), std::cos(st.start_azimuth), 0);
  // The cylinder's normal points away from its axis (outside a tube face) or towards it (inside).
  const double wall_side =
      b.normal.dot(Vec3(c.x() - st.wall_axis.x(), c.y() - st.wall_axis.y(), 0)) >= 0 ? 1.0 : -1.0;
  if (forced) {
    const double dz_plus = [&] { st.turn = 1; return st.at(1e-4).z() - c.z(); }();
    const double dz_minus = [&] { st.turn = -1; return st.at(1e-4).z() - c.z(); }();
    if (dz_plus >= 0 && dz_minus >= 0) return rest_on(2);
    st.turn = dz_plus < dz_minus ? 1.0 : -1.0;
    if (dz_plus < 0 && dz_minus < 0 && rng.uniform() < 0.5) st.turn = -st.turn;
  } else {
    st.turn = downhill.dot(azimuthal) >= 0 ? 1.0 : -1.0;
  }
  // The curve exists while the horizontal distance h from the pivot stays below L. With
  // w = axis - pivot (horizontal), h(s)^2 - L^2 = excess_const + excess_cos cos s + excess_sin sin s.
  const double L = st.pivot_distance, rho = st.axis_distance;
  const Vec3 radial0(std::cos(st.start_azimuth), std::sin(st.start_azimuth), 0);
  const Vec3 w(st.wall_axis.x() - st.pivot.x(), st.wall_axis.y() - st.pivot.y(), 0);
  const double excess_const = w.squaredNorm() + rho * rho - L * L;
  const double excess_cos = 2 * rho * radial0.dot(w), excess_sin = 2 * rho * st.turn * azimuthal.dot(w);
  if (excess_const + excess_cos > -1e-9 * L * L) {
    st.kind = MotionStage::Kind::fall;
    return kMove;
  }
  double s_domain = first_sign_change_trig(excess_const, excess_cos, excess_sin, M_PI);
  // Horizontally the centre stays within L of the pivot: the azimuth can change by at most the
  // angle of a chord 2L (guards the root finder's rare miss at a grazing start).
  const double chord_angle = 2 * std::asin(std::min(1.0, L / std::max(rho, 1e-300)));
  s_domain = std::min({s_domain, M_PI, chord_angle}) * (1 - 1e-9);
  // End of the stage: descent stops or the multiplier of either support vanishes.
  auto ends = [&](double s) {
    Vec3 x, vel;
    st.eval(s, x, vel);
    const Vec3 t = vel.normalized();
    const Vec3 n_pivot = (x - st.pivot).normalized();
    const Vec3 n_wall = wall_side * horizontal_unit(Vec3(x.x() - st.wall_axis.x(), x.y() - st.wall_axis.y(), 0));
    const Vec3 up_perp = kUp - kUp.dot(t) * t;
    const double cc = n_pivot.dot(n_wall), det = 1 - cc * cc;
    const double b0 = n_pivot.dot(up_perp), b1 = n_wall.dot(up_perp);
    const double mu_pivot = (b0 - cc * b1) / det, mu_wall = (b1 - cc * b0) / det;
    return std::min({mu_pivot, mu_wall, -t.z()});
  };
  const double s_loss = first_sign_change(ends, s_domain, 24);
  st.s_end = std::min(s_domain, s_loss);
  return kMove;
}

// The rest test: gravity inside the cone of the contact normals (the projection vanishes), carried
// by a flat support or by three contacts. With one or two other supports the equilibrium is
// degenerate (exactly on top of a sphere, exactly above the line of two): the sphere is moved on in
// a drawn direction, unless its other contacts block every way.
struct RestTest {
  bool rests = false, on_flat = false, degenerate = false;
};
RestTest rest_test(const ConeProjection& proj, const std::vector<Contact>& contacts) {
  RestTest t;
  if (!proj.at_rest()) return t;
  for (int a : proj.active) t.on_flat = t.on_flat || contacts[a].shape == Shape::flat;
  t.rests = t.on_flat || proj.active.size() >= 3;
  t.degenerate = !t.rests;
  return t;
}

// Of three or more active supports (dependent normals), the pair whose normals are least parallel.
void least_parallel_pair(const ConeProjection& proj, const std::vector<Vec3>& normals, int& ia, int& ib) {
  ia = proj.active[0];
  ib = proj.active[1];
  const int na = static_cast<int>(proj.active.size());
  if (na <= 2) return;
  double best = -1;
  for (int x = 0; x < na; ++x)
    for (int y = x + 1; y < na; ++y) {
      const double s = normals[proj.active[x]].cross(normals[proj.active[y]]).norm();
      if (s > best) {
        best = s;
        ia = proj.active[x];
        ib = proj.active[y];
      }
    }
}

// The next stage from the active supports: none, fall; one pivot, roll on it; two, roll on both
// (or along the wall). Two vertical or flat constraints without a pivot cannot carry a sphere: fall.
Plan plan_stage(const ConeProjection& proj, const std::vector<Contact>& contacts, const std::vector<Vec3>& normals,
                const Vec3& c, bool forced, Rng& rng, MotionStage& st) {
  const Vec3& downhill = proj.direction;
  const int na = static_cast<int>(proj.active.size());
  if (na == 0) {
    st.kind = MotionStage::Kind::fall;
    return kMove;
  }
  if (na == 1) return plan_roll_on_one(contacts[proj.active[0]], c, downhill, forced, normals, rng, st);
  int ia, ib;
  least_parallel_pair(proj, normals, ia, ib);
  const Contact* a = &contacts[ia];
  const Contact* b = &contacts[ib];
  if (a->shape != Shape::pivot) std::swap(a, b);
  if (a->shape != Shape::pivot) {
    st.kind = MotionStage::Kind::fall;
    return kMove;
  }
  if (b->shape == Shape::pivot || b->shape == Shape::plane)
    return plan_roll_on_two(*a, *b, c, downhill, forced, normals, rng, st);
  if (b->shape == Shape::cylinder) return plan_roll_along_wall(*a, *b, c, downhill, forced, rng, st);
  st.kind = MotionStage::Kind::fall;
  return kMove;
}

void trace_event(int events, const MotionStage& st, int active, bool forced, const Event& e,
                 const std::vector<Contact>& contacts, const Vec3& c, const Vec3& downhill, std::size_t local,
                 bool obstacle_is_wall) {
  Vec3 bc;
  double br;
  st.bounds(bc, br);
  std::fprintf(stderr, "ev %d kind %d na %d forced %d s_end %.3e s %.3e obst %d (%s) c %.9f %.9f %.9f\n", events,
               static_cast<int>(st.kind), active, forced, st.s_end, e.s, e.obstacle,
               e.obstacle >= 0 ? (obstacle_is_wall ? "wall" : "sphere") : "-", c.x(), c.y(), c.z());
  std::fprintf(stderr, "   arc o %.6f %.6f %.6f rho %.6f e1 %.4f %.4f %.4f e2 %.4f %.4f %.4f v %.4f %.4f %.4f\n",
               st.arc.centre.x(), st.arc.centre.y(), st.arc.centre.z(), st.arc.radius, st.arc.e1.x(), st.arc.e1.y(),
               st.arc.e1.z(), st.arc.e2.x(), st.arc.e2.y(), st.arc.e2.z(), downhill.x(), downhill.y(), downhill.z());
  std::fprintf(stderr, "   local %zu br %.3e bc %.6f %.6f %.6f\n", local, br, bc.x(), bc.y(), bc.z());
  for (const Contact& ct : contacts)
    std::fprintf(stderr, "   contact shape %d n %.6f %.6f %.6f\n", static_cast<int>(ct.shape), ct.normal.x(),
                 ct.normal.y(), ct.normal.z());
}

}  // namespace

Deposition::Deposition(WallSet walls, double r_max, double z_extent, const DropParameters& params,
                       bool reference_queue)
    : walls_(std::move(walls)), r_max_(r_max), params_(params), queue_(reference_queue) {
  const double R = walls_.radius, cell = 2 * r_max_;
  grid_.reset(Vec3(-R, -R, 0), Vec3(R, R, std::max(z_extent, cell)), cell);
  column_ = cell;
  columns_ = std::max(1, static_cast<int>(std::ceil(2 * R / column_)));
  column_top_.assign(static_cast<std::size_t>(columns_) * columns_, 0.0);
}

void Deposition::add(const Vec3& centre, double r) {
  const auto id = static_cast<std::int32_t>(centres_.size());
  centres_.push_back(centre);
  radii_.push_back(r);
  grid_.insert(id, centre);
  const double R = walls_.radius;
  const int i = std::clamp(static_cast<int>(std::floor((centre.x() + R) / column_)), 0, columns_ - 1);
  const int j = std::clamp(static_cast<int>(std::floor((centre.y() + R) / column_)), 0, columns_ - 1);
  double& top = column_top_[static_cast<std::size_t>(j) * columns_ + i];
  top = std::max(top, centre.z() + r);
  gather_half_ = -1;  // the local list no longer holds every sphere
}

double Deposition::bed_level() const {
  std::vector<double> tops;
  for (double t : column_top_)
    if (t > 0) tops.push_back(t);
  if (tops.empty()) return 0.0;
  auto mid = tops.begin() + static_cast<std::ptrdiff_t>(tops.size() / 2);
  std::nth_element(tops.begin(), mid, tops.end());
  return *mid;
}

double Deposition::release_height(double x, double y, double r) const {
  const double R = walls_.radius, reach = r + r_max_;
  double top = r;  // the floor
  const int i0 = std::clamp(static_cast<int>(std::floor((x - reach + R) / column_)), 0, columns_ - 1);
  const int i1 = std::clamp(static_cast<int>(std::floor((x + reach + R) / column_)), 0, columns_ - 1);
  const int j0 = std::clamp(static_cast<int>(std::floor((y - reach + R) / column_)), 0, columns_ - 1);
  const int j1 = std::clamp(static_cast<int>(std::floor((y + reach + R) / column_)), 0, columns_ - 1);
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i)
      top = std::max(top, column_top_[static_cast<std::size_t>(j) * columns_ + i] + r);
  const double high = 2 * walls_.height + 2 * top + 1.0;
  for (const Wall& w : walls_.walls) {
    const double t = first_hit_fall_wall(w, Vec3(x, y, high), r);
    if (t != kNoHit) top = std::max(top, high - t);
  }
  return top + 1e-6 * r;
}

bool Deposition::admissible_entry(double x, double y, double r) const {
  const double z0 = release_height(x, y, r);
  const double z_check = std::min(z0, walls_.height - r);
  return admits(walls_, Vec3(x, y, std::max(z_check, r)), r, params_.tolerance * r);
}

void Deposition::gather(const Vec3& centre, double half, double r) {
  local_.clear();
  const double limit = std::sqrt(3.0) * half + r + 1e-9 * r;
  const double rho = std::sqrt(centre.x() * centre.x() + centre.y() * centre.y());
  for (int k = 0; k < static_cast<int>(walls_.walls.size()); ++k) {
    const Wall& w = walls_.walls[k];
    // Cheap lower bounds of the distance first: most tubes are far from a given point.
    if (const Tube* t = std::get_if<Tube>(&w)) {
      if (std::abs(rho - 0.5 * (t->r_inner + t->r_outer)) - 0.5 * (t->r_outer - t->r_inner) > limit) continue;
    } else if (const OuterWall* o = std::get_if<OuterWall>(&w)) {
      if (o->radius - rho > limit) continue;
    } else if (std::holds_alternative<Floor>(w)) {
      if (centre.z() > limit) continue;
    }
    if (signed_distance(w, centre) <= limit) local_.push_back({true, k, Vec3::Zero(), r});
  }
  grid_.for_each_candidate(centre, half + r_max_ + r, [&](std::int32_t id) {
    local_.push_back({false, id, centres_[id], radii_[id] + r});
  });
  gather_centre_ = centre;
  gather_half_ = half;
  gather_r_ = r;
}

bool Deposition::covers(const Vec3& lo, const Vec3& hi) const {
  if (gather_half_ < 0) return false;
  for (int k = 0; k < 3; ++k)
    if (lo[k] < gather_centre_[k] - gather_half_ || hi[k] > gather_centre_[k] + gather_half_)
      return false;
  return true;
}

double Deposition::near_gap(const Obstacle& o, const Vec3& c, double r, double tol) const {
  if (o.is_wall) return fast_wall_point(walls_.walls[o.id], c).distance - r;
  const double d2 = (c - o.q).squaredNorm(), far = o.L + tol;
  if (d2 > far * far) return 1.0;  // clearly apart: the exact value is never needed
  return std::sqrt(d2) - o.L;
}

double Deposition::gap(const Obstacle& o, const Vec3& c, double r) const {
  if (!o.is_wall) return (c - o.q).norm() - o.L;
  return signed_distance(walls_.walls[o.id], c) - r;
}

Contact Deposition::classify(int k, const Vec3& c, double r) const {
  const Obstacle& o = local_[k];
  Contact ct;
  ct.obstacle = k;
  if (!o.is_wall) {
    ct.shape = Shape::pivot;
    ct.point = o.q;
    ct.L = o.L;
    ct.normal = (c - o.q).normalized();
    return ct;
  }
  const Wall& w = walls_.walls[o.id];
  const WallPoint wp = closest_point(w, c);
  ct.normal = wp.normal;
  if (wp.normal.z() > 1 - 1e-9 && on_flat_top(w, wp.point)) {
    ct.shape = Shape::flat;
  } else if (std::abs(wp.normal.z()) < 1e-9) {
    // A vertical constraint. Plate sides are planes; tube faces, the outer wall and a plate's
    // vertical edge line keep the centre on a vertical cylinder.
    bool plane = false;
    if (const Plate* p = std::get_if<Plate>(&w)) {
      const Vec3 ev(-std::sin(p->angle), std::cos(p->angle), 0);
      plane = std::abs(wp.normal.dot(ev)) > 1 - 1e-9;
      if (!plane) {
        ct.shape = Shape::cylinder;
        ct.point = Vec3(wp.point.x(), wp.point.y(), 0);
      }
    } else {
      ct.shape = Shape::cylinder;
      ct.point = Vec3::Zero();
    }
    if (plane) {
      ct.shape = Shape::plane;
      ct.point = wp.point;
    } else {
      ct.L = Vec3(c.x() - ct.point.x(), c.y() - ct.point.y(), 0).norm();
    }
  } else {
    // A rim, a plate's top edge or a corner: the centre rolls about the touched point. Exact for a
    // roll on this support alone (the touched point stays put in the vertical plane of the roll);
    // in a groove with a second support the touched point would slide along the edge, which the
    // post-move check corrects.
    ct.shape = Shape::pivot;
    ct.point = wp.point;
    ct.L = r;
  }
  return ct;
}

void Deposition::snap(const Obstacle& o, Vec3& c, double r) const {
  if (!o.is_wall) {
    const Vec3 d = c - o.q;
    const double n = d.norm();
    if (n > 0) c = o.q + (o.L / n) * d;
    return;
  }
  const WallPoint wp = closest_point(walls_.walls[o.id], c);
  c = wp.point + r * wp.normal;
}

int Deposition::push_out(Vec3& c, double r) const {
  const double tol = params_.tolerance * r;
  int moved = 0;
  for (int pass = 0; pass < 40; ++pass) {
    bool any = false;
    for (const Obstacle& o : local_) {
      const double g = gap(o, c, r);
      if (g < -0.05 * tol) {
        snap(o, c, r);
        any = true;
        ++moved;
      }
    }
    if (!any) break;
  }
  return moved;
}

double Deposition::fall_hit(const Vec3& c0, double r, int& sphere, int& wall) const {
  const double tol = params_.tolerance * r;
  double best = kNoHit;
  sphere = wall = -1;
  for (int k = 0; k < static_cast<int>(walls_.walls.size()); ++k) {
    const Wall& w = walls_.walls[k];
    if (signed_distance(w, c0) - r <= tol) continue;  // touched: a vertical ray leaves it
    const double t = first_hit_fall_wall(w, c0, r);
    if (t < best) {
      best = t;
      wall = k;
    }
  }
  // Cubes of half-edge L_max centred on the ray, one L_max apart, cover every sphere the ray can
  // meet; after the cube at z_k, any sphere not yet seen is hit below z_k.
  const double L_max = r_max_ + r;
  for (double z_k = c0.z();; z_k -= L_max) {
    grid_.for_each_candidate(Vec3(c0.x(), c0.y(), z_k), L_max,
                             [&](std::int32_t id) {
                               const Vec3& q = centres_[id];
                               const double L = radii_[id] + r;
                               const double dx = c0.x() - q.x(), dy = c0.y() - q.y();
                               if (dx * dx + dy * dy >= L * L) return;
                               if ((c0 - q).norm() - L <= tol) return;  // touched at the start
                               const double t = first_hit_fall_sphere(c0, q, L);
                               if (t < best || (t == best && wall < 0 && id < sphere)) {
                                 best = t;
                                 sphere = id;
                                 wall = -1;
                               }
                             });
    if (best != kNoHit && c0.z() - best >= z_k) break;
    if (z_k - L_max < 0) break;
  }
  return best;
}

void Deposition::land(Vec3& c, double t, int hit_sphere, int hit_wall, double r) {
  c.z() -= t;  // the floor is always below, so t is finite
  if (hit_wall >= 0) {
    const WallPoint wp = closest_point(walls_.walls[hit_wall], c);
    c = wp.point + r * wp.normal;
  }
  if (hit_sphere >= 0) {
    const Vec3 q = centres_[hit_sphere];
    c = q + (radii_[hit_sphere] + r) * (c - q).normalized();
  }
  // The next stages roll downhill from here: gather a neighbourhood reaching lower than higher.
  // Kept small (every event scans the whole list); a stage that leaves it gathers again.
  const double reach = r_max_ + r;
  gather(c - Vec3(0, 0, 0.25 * reach), reach, r);
}

void Deposition::fall(Vec3& c, double r) {
  int hit_sphere, hit_wall;
  const double t = fall_hit(c, r, hit_sphere, hit_wall);
  land(c, t, hit_sphere, hit_wall, r);
}

int Deposition::find_contacts(Vec3& c, double r, std::vector<Contact>& contacts) {
  const double tol = params_.tolerance * r;
  contacts.clear();
  normals_.clear();
  if (!covers(c, c) || gather_r_ != r) gather(c, r_max_ + r, r);
  gaps_.resize(local_.size());
  double worst = 0;
  for (int k = 0; k < static_cast<int>(local_.size()); ++k) {
    gaps_[k] = near_gap(local_[k], c, r, tol);
    worst = std::min(worst, gaps_[k]);
  }
  int corrections = 0;
  if (worst < -0.05 * tol) {  // a missed or approximate event left an overlap: push out first
    corrections = push_out(c, r);
    for (int k = 0; k < static_cast<int>(local_.size()); ++k) gaps_[k] = near_gap(local_[k], c, r, tol);
  }
  for (int k = 0; k < static_cast<int>(local_.size()); ++k)
    if (gaps_[k] <= tol) {
      contacts.push_back(classify(k, c, r));
      normals_.push_back(contacts.back().normal);
    }
  return corrections;
}

bool Deposition::overlap_free(double tol) const {
  for (const double g : gaps_)
    if (g < -0.5 * tol) return false;
  return true;
}

Event Deposition::next_event(const MotionStage& st, const Vec3& c, double r) {
  const double tol = params_.tolerance * r;
  // Make sure every obstacle the path can meet is in the local list.
  Vec3 bc;
  double br;
  st.bounds(bc, br);
  if (!covers(bc - Vec3::Constant(br), bc + Vec3::Constant(br))) {
    gather(bc, std::max(br, 0.75 * (r_max_ + r)), r);
    gaps_.resize(local_.size());
    for (int k = 0; k < static_cast<int>(local_.size()); ++k) gaps_[k] = near_gap(local_[k], c, r, tol);
  }

  queue_.clear();
  queue_.push({st.s_end, Event::Kind::stage_end, -1});
  // Obstacles without a closed form are followed by sampling their gap along the path; the
  // sample positions are the stage's, computed once (on first need) and shared by all of them.
  const int samples = st.kind == MotionStage::Kind::arc ? 10 : 24;
  sample_x_.clear();
  auto ensure_samples = [&] {
    if (!sample_x_.empty()) return;
    sample_x_.resize(samples + 1);
    sample_v_.resize(samples + 1);
    for (int i = 0; i <= samples; ++i) st.eval(st.s_end * i / samples, sample_x_[i], sample_v_[i]);
    g_at_.resize(samples + 1);
    dg_at_.resize(samples + 1);
  };
  // First entry of a gap function g(position, velocity, dg) along the sampled path.
  auto sampled_entry = [&](auto&& gap_along) {
    ensure_samples();
    for (int i = 0; i <= samples; ++i) g_at_[i] = gap_along(sample_x_[i], sample_v_[i], dg_at_[i]);
    return first_entry_sampled(
        [&](double x, double& dg) {
          Vec3 p, vel;
          st.eval(x, p, vel);
          return gap_along(p, vel, dg);
        },
        g_at_.data(), dg_at_.data(), st.s_end, samples, tol);
  };
  for (int k = 0; k < static_cast<int>(local_.size()); ++k) {
    const Obstacle& o = local_[k];
    const bool touching = gaps_[k] <= tol;
    double s = kNoHit;
    if (!o.is_wall) {
      const double reach_o = br + o.L;
      if ((o.q - bc).squaredNorm() > reach_o * reach_o) continue;
      if (st.kind == MotionStage::Kind::arc) {
        s = first_hit_circle_sphere(st.arc, st.s_end, o.q, o.L, touching);
      } else {
        s = sampled_entry([&](const Vec3& p, const Vec3& vel, double& dg) {
          const Vec3 d = p - o.q;
          const double n = d.norm();
          dg = d.dot(vel) / n;
          return n - o.L;
        });
      }
    } else {
      const Wall& w = walls_.walls[o.id];
      if (std::holds_alternative<Floor>(w) && st.kind == MotionStage::Kind::arc) {
        s = first_hit_circle_plane(st.arc, st.s_end, kUp, r, touching);
      } else {
        if (fast_wall_point(w, bc).distance - r > br + tol) continue;
        s = sampled_entry([&](const Vec3& p, const Vec3& vel, double& dg) {
          const WallPoint wp = fast_wall_point(w, p);
          dg = wp.normal.dot(vel);
          return wp.distance - r;
        });
      }
    }
    if (s <= st.s_end) queue_.push({s, Event::Kind::contact, k});
  }
  return queue_.pop();
}

Placement Deposition::settle(const Vec3& start, double r, Rng& rng) {
  const double tol = params_.tolerance * r;
  Placement out;
  Vec3 c = start;
  gather_half_ = -1;
  std::vector<Contact> contacts;
  // The result when the sphere stops where it is: accepted only without overlap (a push-out that did
  // not converge, the approximate groove along a rim, is not; the sphere is then re-dropped).
  auto rest = [&](int supports, bool on_flat) {
    out.centre = c;
    if (!overlap_free(tol)) return out;
    out.rested = true;
    out.supports = supports;
    out.on_flat = on_flat;
    return out;
  };

  ++out.events;  // at the release point nothing is touched: fall at once
  fall(c, r);
  for (;;) {
    out.overlap_corrections += find_contacts(c, r, contacts);
    const ConeProjection proj = project_gravity(normals_);
    // Contacts count as touching within the tolerance; make the active ones exact before moving
    // on their constraint manifold (a few Gauss-Seidel passes; the normals barely change).
    if (!proj.active.empty() && !proj.at_rest()) {
      for (int pass = 0; pass < 3; ++pass)
        for (int a : proj.active) snap(local_[contacts[a].obstacle], c, r);
    }
    const RestTest at_rest = rest_test(proj, contacts);
    if (at_rest.rests) return rest(static_cast<int>(proj.active.size()), at_rest.on_flat);
    if (out.events >= params_.max_events_per_sphere) break;  // no rest within the bound

    MotionStage st;
    st.c0 = c;
    const bool forced = at_rest.degenerate;  // left in a drawn direction
    const Plan plan = plan_stage(proj, contacts, normals_, c, forced, rng, st);
    if (plan.rests) return rest(plan.supports, false);
    ++out.events;
    if (st.kind == MotionStage::Kind::fall) {
      fall(c, r);
      continue;
    }
    const Event e = next_event(st, c, r);
    if (trace_on())
      trace_event(out.events, st, static_cast<int>(proj.active.size()), forced, e, contacts, c, proj.direction, local_.size(),
                  e.obstacle >= 0 && local_[e.obstacle].is_wall);
    c = st.at(e.s);
    if (e.kind == Event::Kind::contact) snap(local_[e.obstacle], c, r);
  }
  out.rested = false;
  out.centre = c;
  return out;
}

}  // namespace packbed::drop
