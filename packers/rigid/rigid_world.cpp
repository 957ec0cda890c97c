#include "packers/rigid/rigid_world.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "geometry/wall.hpp"

namespace packbed::rigid {
namespace {

// A unit tangential impulse at lever l from the centre changes the contact point's velocity by
// w (translation) + l²/I = w l² / (0.4 r²) (rotation), with I = 0.4 m r².
double tangential_compliance(double w, double lever, double r) { return w * (1 + lever * lever / (0.4 * r * r)); }
// Contacts are kept while the gap is below the distance both spheres can close in a step plus this
// fraction of the sphere's radius (so a resting contact never flickers out of the list).
constexpr double kSlopRel = 0.02;

// Cheap necessary condition for a sphere of radius `reach` at x to come within reach of a wall, to
// skip the exact closest-point query for far walls.
bool wall_within(const Wall& wall, const Vec3& x, double reach) {
  struct Near {
    const Vec3& x;
    double reach;
    bool operator()(const Floor&) const { return x.z() < reach; }
    bool operator()(const OuterWall& w) const { return w.radius - std::hypot(x.x(), x.y()) < reach; }
    bool operator()(const Tube& t) const {
      const double rho = std::hypot(x.x(), x.y());
      return x.z() < t.z_top + reach && rho > t.r_inner - reach && rho < t.r_outer + reach;
    }
    bool operator()(const Plate& p) const {
      const double c = std::cos(p.angle), s = std::sin(p.angle);
      const double u = c * x.x() + s * x.y(), v = -s * x.x() + c * x.y();
      return x.z() < p.z_top + reach && std::abs(v) < p.half_thickness + reach && u > p.r_inner - reach;
    }
  };
  return std::visit(Near{x, reach}, wall);
}

}  // namespace

World::World(WallSet walls, const WorldSettings& settings) : walls_(std::move(walls)), settings_(settings) {
  if (settings_.bounce_threshold <= 0) settings_.bounce_threshold = 4 * settings_.gravity.norm() * settings_.dt;
}

int World::add(const Vec3& x, const Vec3& v, double radius, double density) {
  const double mass = density * 4.0 / 3.0 * M_PI * radius * radius * radius;
  x_.push_back(x);
  v_.push_back(v);
  w_.push_back(Vec3::Zero());
  r_.push_back(radius);
  inv_mass_.push_back(1.0 / mass);
  awake_.push_back(1);
  still_time_.push_back(0.0);
  anchor_.push_back(x);
  ++awake_count_;
  r_max_ = std::max(r_max_, radius);
  const double weight_impulse = mass * settings_.gravity.norm() * settings_.dt;
  min_weight_impulse_ = min_weight_impulse_ > 0 ? std::min(min_weight_impulse_, weight_impulse) : weight_impulse;
  return size() - 1;
}

void World::set_awake(int i, bool awake) {
  if ((awake_[i] != 0) == awake) return;
  awake_[i] = awake ? 1 : 0;
  still_time_[i] = 0.0;
  anchor_[i] = x_[i];
  if (awake) {
    ++awake_count_;
    ++counters_.wakes;
  } else {
    v_[i].setZero();
    w_[i].setZero();
    --awake_count_;
    ++counters_.sleeps;
  }
}

void World::build_grid() {
  const int n = size();
  double v_max = 0.0;
  Vec3 lo = Vec3::Constant(0.0), hi = Vec3::Constant(0.0);
  if (n > 0) lo = hi = x_[0];
  for (int i = 0; i < n; ++i) {
    lo = lo.cwiseMin(x_[i]);
    hi = hi.cwiseMax(x_[i]);
    if (awake_[i]) v_max = std::max(v_max, v_[i].norm());
  }
  // Wide enough that every pair that can touch within the step is in adjacent cells.
  const double dt = settings_.dt;
  const double reach = 2 * r_max_ * (1 + kSlopRel) + 2 * (v_max + settings_.gravity.norm() * dt) * dt;
  double count[3];
  for (int k = 0; k < 3; ++k) count[k] = std::max(1.0, std::floor((hi[k] - lo[k]) / reach));
  // A sphere flown far away widens the cells instead of allocating an enormous grid.
  const double max_cells = 4.0 * n + 64.0;
  while (count[0] * count[1] * count[2] > max_cells) {
    const int k = static_cast<int>(std::max_element(count, count + 3) - count);
    count[k] = std::max(1.0, std::floor(count[k] / 2));
  }
  grid_lo_ = lo;
  grid_cell_ = 0.0;
  for (int k = 0; k < 3; ++k) {
    grid_dims_[k] = static_cast<int>(count[k]);
    grid_cell_ = std::max(grid_cell_, (hi[k] - lo[k]) / grid_dims_[k]);
  }
  grid_cell_ = std::max(grid_cell_, reach);
  const int cells = grid_dims_[0] * grid_dims_[1] * grid_dims_[2];
  grid_start_.assign(cells + 1, 0);
  grid_cell_of_.resize(n);
  auto axis = [&](double v, int k) {
    return std::clamp(static_cast<int>((v - grid_lo_[k]) / grid_cell_), 0, grid_dims_[k] - 1);
  };
  for (int i = 0; i < n; ++i) {
    const int c = (axis(x_[i].z(), 2) * grid_dims_[1] + axis(x_[i].y(), 1)) * grid_dims_[0] + axis(x_[i].x(), 0);
    grid_cell_of_[i] = c;
    ++grid_start_[c + 1];
  }
  std::partial_sum(grid_start_.begin(), grid_start_.end(), grid_start_.begin());
  grid_ids_.resize(n);
  std::vector<std::int32_t> fill(grid_start_.begin(), grid_start_.end() - 1);
  for (int i = 0; i < n; ++i) grid_ids_[fill[grid_cell_of_[i]]++] = i;
}

template <class F>
void World::for_each_near(const Vec3& x, F&& f) const {
  int c[3];
  for (int k = 0; k < 3; ++k)
    c[k] = std::clamp(static_cast<int>((x[k] - grid_lo_[k]) / grid_cell_), 0, grid_dims_[k] - 1);
  for (int k2 = std::max(0, c[2] - 1); k2 <= std::min(grid_dims_[2] - 1, c[2] + 1); ++k2)
    for (int k1 = std::max(0, c[1] - 1); k1 <= std::min(grid_dims_[1] - 1, c[1] + 1); ++k1)
      for (int k0 = std::max(0, c[0] - 1); k0 <= std::min(grid_dims_[0] - 1, c[0] + 1); ++k0) {
        const int cell = (k2 * grid_dims_[1] + k1) * grid_dims_[0] + k0;
        for (std::int32_t e = grid_start_[cell]; e < grid_start_[cell + 1]; ++e) f(grid_ids_[e]);
      }
}

// A moving sphere wakes the sleeping spheres it is about to touch when it is fast (an impact), and
// those resting on it as soon as it moves at all (their support is going).
void World::wake_touched() {
  if (!settings_.sleeping || awake_count_ == size()) return;
  const double dt = settings_.dt;
  std::vector<int> to_wake;
  for (int i = 0; i < size(); ++i) {
    if (!awake_[i]) continue;
    const double speed = std::max(v_[i].norm(), w_[i].norm() * r_[i]);
    if (speed <= settings_.sleep_speed) continue;
    const bool impact = speed > settings_.wake_speed;
    for_each_near(x_[i], [&](std::int32_t j) {
      if (awake_[j]) return;
      if (!impact && x_[j].z() <= x_[i].z()) return;
      const double gap = (x_[i] - x_[j]).norm() - r_[i] - r_[j];
      if (gap < speed * dt + kSlopRel * r_[i]) to_wake.push_back(j);
    });
  }
  for (int j : to_wake) set_awake(j, true);
}

void World::find_contacts() {
  const double dt = settings_.dt;
  contacts_.clear();
  // b >= 0 a sphere (wb its inverse mass, 0 asleep), else a wall.
  auto add_contact = [&](int a, int b, const Vec3& n, double gap, double wb, double mu, double e) {
    Contact c;
    c.a = a;
    c.b = b;
    c.b_moves = wb > 0;
    c.n = n;
    c.gap = gap;
    c.lever_a = b >= 0 ? r_[a] + 0.5 * gap : r_[a];
    c.lever_b = b >= 0 ? r_[b] + 0.5 * gap : 0.0;
    c.inv_mass_a = inv_mass_[a];
    c.inv_mass_b = wb;
    c.spin_a = c.inv_mass_a * c.lever_a / (0.4 * r_[a] * r_[a]);
    c.spin_b = b >= 0 ? wb * c.lever_b / (0.4 * r_[b] * r_[b]) : 0.0;
    c.mass_n = 1.0 / (c.inv_mass_a + wb);
    c.mass_t = 1.0 / (tangential_compliance(c.inv_mass_a, c.lever_a, r_[a]) +
                      (b >= 0 ? tangential_compliance(wb, c.lever_b, r_[b]) : 0.0));
    c.mu = mu;
    c.approach = contact_velocity(c).dot(n);
    // An impact that closes the gap within the step bounces with -e u_n; anything slower may close
    // the open gap but not push in.
    c.impact = c.approach < -settings_.bounce_threshold && c.approach * dt + gap < 0;
    c.target = c.impact ? -e * c.approach : -std::max(gap, 0.0) / dt;
    contacts_.push_back(c);
  };
  for (int a = 0; a < size(); ++a) {
    if (!awake_[a]) continue;
    const double speed_a = v_[a].norm();
    for_each_near(x_[a], [&](std::int32_t b) {
      if (b == a || (awake_[b] && b < a)) return;
      const Vec3 d = x_[a] - x_[b];
      const double dist = d.norm();
      const double speed_b = awake_[b] ? v_[b].norm() : 0.0;
      const double gap = dist - r_[a] - r_[b];
      if (gap >= (speed_a + speed_b) * dt + kSlopRel * std::min(r_[a], r_[b])) return;
      // Coincident centres (never in a pour): separate along +z.
      const Vec3 n = dist > 0 ? Vec3(d / dist) : Vec3(0, 0, 1);
      add_contact(a, b, n, gap, awake_[b] ? inv_mass_[b] : 0.0, settings_.friction_pp, settings_.restitution_pp);
    });
    const double reach = r_[a] + speed_a * dt + kSlopRel * r_[a];
    for (std::size_t k = 0; k < walls_.walls.size(); ++k) {
      const Wall& wall = walls_.walls[k];
      if (!wall_within(wall, x_[a], reach)) continue;
      const WallPoint wp = closest_point(wall, x_[a]);
      const double gap = wp.distance - r_[a];
      if (gap >= speed_a * dt + kSlopRel * r_[a]) continue;
      add_contact(a, -1 - static_cast<int>(k), wp.normal, gap, 0.0, settings_.friction_pw,
                  settings_.restitution_pw);
    }
  }
}

Vec3 World::contact_velocity(const Contact& c) const {
  Vec3 u = v_[c.a] - c.lever_a * w_[c.a].cross(c.n);
  if (c.b_moves) u -= v_[c.b] + c.lever_b * w_[c.b].cross(c.n);
  return u;
}

void World::apply(const Contact& c, const Vec3& impulse) {
  const Vec3 spin = c.n.cross(impulse);
  v_[c.a] += c.inv_mass_a * impulse;
  w_[c.a] -= c.spin_a * spin;
  if (c.b_moves) {
    v_[c.b] -= c.inv_mass_b * impulse;
    w_[c.b] -= c.spin_b * spin;
  }
}

// The previous step's impulses of the same (a, b) contact, found in the CSR of last step's
// contacts by a; impacts start cold (their impulse does not repeat).
void World::warm_start() {
  for (Contact& c : contacts_) {
    if (c.impact || c.a + 1 >= static_cast<int>(prev_start_.size())) continue;
    for (std::int32_t k = prev_start_[c.a]; k < prev_start_[c.a + 1]; ++k) {
      const Contact& p = prev_[k];
      if (p.b != c.b) continue;
      c.lambda_n = p.lambda_n;
      Vec3 t = p.lambda_t - p.lambda_t.dot(c.n) * c.n;
      const double limit = c.mu * c.lambda_n, norm = t.norm();
      if (norm > limit) t *= limit / norm;
      c.lambda_t = t;
      apply(c, c.lambda_n * c.n + c.lambda_t);
      break;
    }
  }
}

// One projected Gauss–Seidel pass: per contact the normal impulse that reaches the target normal
// velocity (never pulling), then the tangential one that stops the slip, within mu times the normal
// one. A normal impulse does not change the tangential velocity of sphere surfaces, so both come
// from one evaluation of the contact velocity and are applied together.
bool World::sweep(double tolerance) {
  double largest = 0.0;
  for (Contact& c : contacts_) {
    const Vec3 u = contact_velocity(c);
    const double un = u.dot(c.n);
    const double lambda_n = std::max(0.0, c.lambda_n + c.mass_n * (c.target - un));
    Vec3 lambda_t = c.lambda_t - c.mass_t * (u - un * c.n);
    const double limit = c.mu * lambda_n, norm = lambda_t.norm();
    if (norm > limit) lambda_t *= norm > 0 ? limit / norm : 0.0;
    const double dn = lambda_n - c.lambda_n;
    const Vec3 dt_impulse = lambda_t - c.lambda_t;
    apply(c, dn * c.n + dt_impulse);
    c.lambda_n = lambda_n;
    c.lambda_t = lambda_t;
    largest = std::max({largest, std::abs(dn), dt_impulse.norm()});
  }
  return largest <= tolerance;
}

void World::project_overlaps(int sweeps, double tolerance_rel) {
  for (int s = 0; s < sweeps; ++s) {
    bool moved = false;
    for (const Contact& c : contacts_) {
      const int a = c.a;
      const double wa = inv_mass_[a];
      if (c.b >= 0) {
        const int b = c.b;
        const double wb = awake_[b] ? inv_mass_[b] : 0.0;
        const Vec3 d = x_[a] - x_[b];
        const double dist = d.norm();
        const double overlap = r_[a] + r_[b] - dist;
        const double clearance = tolerance_rel * std::min(r_[a], r_[b]);
        if (overlap <= clearance || dist == 0) continue;
        // Out to a gap of half the tolerance: a push to exactly touching is undone by round-off.
        const Vec3 n = d / dist;
        const double push = overlap + 0.5 * clearance;
        x_[a] += (wa / (wa + wb)) * push * n;
        x_[b] -= (wb / (wa + wb)) * push * n;
      } else {
        const WallPoint wp = closest_point(walls_.walls[-1 - c.b], x_[a]);
        const double overlap = r_[a] - wp.distance;
        if (overlap <= tolerance_rel * r_[a]) continue;
        x_[a] += (overlap + 0.5 * tolerance_rel * r_[a]) * wp.normal;
      }
      moved = true;
      ++counters_.projections;
    }
    if (!moved) break;
  }
}

// Still means the centre has stayed within sleep_speed x sleep_time of where it was when the
// window began: a sphere jittering in place in a tight wedge (where the sweeps converge slowly) is
// at rest, a sphere rolling away is not.
void World::update_sleep() {
  if (!settings_.sleeping) return;
  std::vector<char> supported(size(), 0);
  for (const Contact& c : contacts_)
    if (c.lambda_n > 0) {
      supported[c.a] = 1;
      if (c.b >= 0) supported[c.b] = 1;
    }
  const double reach = settings_.sleep_speed * settings_.sleep_time;
  for (int i = 0; i < size(); ++i) {
    if (!awake_[i]) continue;
    if ((x_[i] - anchor_[i]).squaredNorm() > reach * reach) {
      anchor_[i] = x_[i];
      still_time_[i] = 0.0;
      continue;
    }
    still_time_[i] += settings_.dt;
    if (supported[i] && still_time_[i] >= settings_.sleep_time) set_awake(i, false);
  }
}

void World::step() {
  const double dt = settings_.dt;
  build_grid();
  wake_touched();
  for (int i = 0; i < size(); ++i)
    if (awake_[i]) v_[i] += settings_.gravity * dt;
  find_contacts();
  warm_start();
  const double tolerance = settings_.sweep_tolerance * min_weight_impulse_;
  int sweeps = 0;
  bool converged = contacts_.empty();
  while (!converged && sweeps < settings_.max_sweeps) {
    converged = sweep(tolerance);
    ++sweeps;
  }
  counters_.sweeps += sweeps;
  if (!converged) ++counters_.unconverged_steps;
  for (int i = 0; i < size(); ++i)
    if (awake_[i]) x_[i] += v_[i] * dt;
  project_overlaps(4, 1e-9);
  update_sleep();

  // Keep this step's impulses for warm starting the next, grouped by a.
  prev_start_.assign(size() + 1, 0);
  for (const Contact& c : contacts_) ++prev_start_[c.a + 1];
  std::partial_sum(prev_start_.begin(), prev_start_.end(), prev_start_.begin());
  prev_.resize(contacts_.size());
  std::vector<std::int32_t> fill(prev_start_.begin(), prev_start_.end() - 1);
  for (const Contact& c : contacts_) prev_[fill[c.a]++] = c;

  counters_.contact_steps += static_cast<std::int64_t>(contacts_.size());
  counters_.awake_sphere_steps += awake_count_;
  ++counters_.steps;
  time_ += dt;
}

double World::remove_overlaps(double tolerance_rel, int max_sweeps) {
  // Every sphere movable: wake all, list every touching pair and wall once, project.
  for (int i = 0; i < size(); ++i) awake_[i] = 1;
  awake_count_ = size();
  std::vector<Vec3> saved_v = v_;
  for (Vec3& v : v_) v.setZero();
  build_grid();
  find_contacts();
  v_ = std::move(saved_v);
  project_overlaps(max_sweeps, tolerance_rel);
  return max_overlap_rel();
}

double World::kinetic_energy() const {
  double e = 0.0;
  for (int i = 0; i < size(); ++i) {
    const double m = 1.0 / inv_mass_[i];
    e += 0.5 * m * v_[i].squaredNorm() + 0.5 * 0.4 * m * r_[i] * r_[i] * w_[i].squaredNorm();
  }
  return e;
}

double World::max_speed() const {
  double s = 0.0;
  for (int i = 0; i < size(); ++i)
    if (awake_[i]) s = std::max(s, v_[i].norm());
  return s;
}

double World::max_overlap_rel() {
  build_grid();
  double worst = 0.0;
  for (int a = 0; a < size(); ++a) {
    for_each_near(x_[a], [&](std::int32_t b) {
      if (b <= a) return;
      const double overlap = r_[a] + r_[b] - (x_[a] - x_[b]).norm();
      worst = std::max(worst, overlap / std::min(r_[a], r_[b]));
    });
    for (const Wall& wall : walls_.walls)
      if (wall_within(wall, x_[a], r_[a])) worst = std::max(worst, (r_[a] - closest_point(wall, x_[a]).distance) / r_[a]);
  }
  return worst;
}

int World::loaded_contacts() const {
  return static_cast<int>(std::count_if(contacts_.begin(), contacts_.end(), [](const Contact& c) { return c.lambda_n > 0; }));
}

}  // namespace packbed::rigid
