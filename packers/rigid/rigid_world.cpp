#include "packers/rigid/rigid_world.hpp"

#include <Eigen/Geometry>
#include <boost/pending/disjoint_sets.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "geometry/wall.hpp"
#include "packers/rigid/blocked_counting_sort.hpp"
#include "packers/rigid/overlap_push.hpp"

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
    bool operator()(const OuterWall& w) const {
      const double inner = std::max(0.0, w.radius - reach);
      return x.x() * x.x() + x.y() * x.y() > inner * inner;
    }
    bool operator()(const Tube& t) const {
      if (x.z() >= t.z_top + reach) return false;
      const double rho2 = x.x() * x.x() + x.y() * x.y();
      const double inner = std::max(0.0, t.r_inner - reach), outer = t.r_outer + reach;
      return rho2 > inner * inner && rho2 < outer * outer;
    }
    bool operator()(const Plate& p) const {
      const double c = std::cos(p.angle), s = std::sin(p.angle);
      const double u = c * x.x() + s * x.y(), v = -s * x.x() + c * x.y();
      return x.z() < p.z_top + reach && std::abs(v) < p.half_thickness + reach && u > p.r_inner - reach;
    }
  };
  return std::visit(Near{x, reach}, wall);
}

// A visitor of grid entries that calls f(id, squared centre distance) for those within reach of x.
template <class F>
auto within_reach(const Vec3& x, double reach, F& f) {
  return [&x, &f, reach2 = reach * reach](const SphereBins::Entry& e) {
    const double dx = x.x() - e.x, dy = x.y() - e.y, dz = x.z() - e.z;
    const double d2 = dx * dx + dy * dy + dz * dz;
    if (d2 < reach2) f(e.id, d2);
  };
}

}  // namespace

World::World(WallSet walls, const WorldSettings& settings)
    : walls_(std::move(walls)), settings_(settings), contact_margin_rel_(kSlopRel) {
  if (settings_.bounce_threshold <= 0) settings_.bounce_threshold = 4 * settings_.gravity.norm() * settings_.dt;
  dt_ = settings_.dt;
}

int World::add(const Vec3& x, const Vec3& v, double radius, double density) {
  const double mass = density * 4.0 / 3.0 * M_PI * radius * radius * radius;
  const int i = size();
  x_.push_back(x);
  v_.push_back(v);
  w_.push_back(Vec3::Zero());
  supported_.push_back(0);
  solver_slot_.push_back(0);
  contact_begin_.push_back(0);
  contact_end_.push_back(0);
  r_.push_back(radius);
  inv_mass_.push_back(1.0 / mass);
  awake_.push_back(1);
  awake_ids_.push_back(i);
  in_resting_.push_back(0);
  pending_flag_.push_back(0);
  still_time_.push_back(0.0);
  awake_since_.push_back(time_);
  anchor_.push_back(x);
  lists_.add_sphere();
  ++awake_count_;
  r_max_ = std::max(r_max_, radius);
  const double weight = mass * settings_.gravity.norm();
  min_weight_ = min_weight_ > 0 ? std::min(min_weight_, weight) : weight;
  return i;
}

// Flags and counters only; the awake list is updated by the callers, in bulk.
void World::set_awake(int i, bool awake) {
  if ((awake_[i] != 0) == awake) return;
  awake_[i] = awake ? 1 : 0;
  still_time_[i] = 0.0;
  anchor_[i] = x_[i];
  if (awake) {
    ++awake_count_;
    ++counters_.wakes;
    awake_since_[i] = time_;
    if (in_resting_[i]) {
      in_resting_[i] = 0;
      ++resting_stale_;
    }
  } else {
    v_[i].setZero();
    w_[i].setZero();
    // Asleep, it still starts the next step with gravity's speed: within the skin at that speed or
    // a sleeper outside it.
    if (lists_.built() && !lists_.update_within(i, x_[i], speed_bound(i), dt_, kSlopRel * r_[i]))
      lists_.add_sleeper_outside(i);
    --awake_count_;
    ++counters_.sleeps;
    if (!pending_flag_[i]) {
      pending_flag_[i] = 1;
      pending_.push_back(i);
    }
  }
}

double World::reach(double r, double v, double v_max) const {
  return r + r_max_ + (v + v_max) * dt_ + contact_margin_rel_ * r;
}

// The resting list is rebuilt when a tenth of it has changed (or the largest sphere has grown,
// which changes the cell size); the moving list every step.
void World::refresh_bins() {
  const int changed = static_cast<int>(pending_.size()) + resting_stale_;
  if (r_max_ != bins_r_max_ || changed > resting_count_ / 10 + 256) {
    std::vector<std::int32_t> resting;
    Vec3 lo = x_.empty() ? Vec3::Zero() : x_[0], hi = lo;
    for (int i = 0; i < size(); ++i) {
      lo = lo.cwiseMin(x_[i]);
      hi = hi.cwiseMax(x_[i]);
      in_resting_[i] = awake_[i] ? 0 : 1;
      pending_flag_[i] = 0;
      if (!awake_[i]) resting.push_back(i);
    }
    pending_.clear();
    resting_count_ = static_cast<int>(resting.size());
    resting_stale_ = 0;
    bins_r_max_ = r_max_;
    bins_.rebuild(lo, hi, 2 * r_max_ * (1 + kSlopRel), static_cast<std::size_t>(size()), resting, x_, r_);
  }
  rebuild_moving();
}

void World::rebuild_moving() {
  moving_ids_.assign(awake_ids_.begin(), awake_ids_.end());
  new_sleeper_ids_.clear();
  for (std::int32_t i : pending_)
    if (!awake_[i]) new_sleeper_ids_.push_back(i);
  moving_ids_.insert(moving_ids_.end(), new_sleeper_ids_.begin(), new_sleeper_ids_.end());
  bins_.set_moving(moving_ids_, x_, r_);
}

// f(id, squared centre distance) for every sphere but the query's own whose centre lies within
// `reach` of x.
template <class F>
void World::for_each_near(const Vec3& x, double reach, F&& f) const {
  const auto visit = within_reach(x, reach, f);
  for_each_still_resting(x, reach, visit);
  bins_.for_each_moving(x, reach, visit);
}

// The resting list keeps the entries of spheres woken since it was built: those are skipped (the
// moving list has them).
template <class V>
void World::for_each_still_resting(const Vec3& x, double reach, V&& visit) const {
  bins_.for_each_resting(x, reach, [&](const SphereBins::Entry& e) {
    if (in_resting_[e.id]) visit(e);
  });
}

template <class F>
void World::for_each_candidate(std::int32_t a, double reach, F&& f) const {
  if (!lists_on_ || !lists_.walks_list(a)) {
    for_each_near(x_[a], reach, f);
    return;
  }
  const Vec3& x = x_[a];
  const double reach2 = reach * reach;
  lists_.for_each_listed(a, [&](std::int32_t b) {
    if (!lists_.within(b)) return;  // it is on the grid of those outside
    const double d2 = (x - x_[b]).squaredNorm();
    if (d2 < reach2) f(b, d2);
  });
  bins_.for_each_outside(x, reach, within_reach(x, reach, f));
}

template <class F>
void World::for_each_sleeping_candidate(std::int32_t a, double reach, F&& f) const {
  if (lists_on_ && lists_.walks_list(a)) {
    for_each_candidate(a, reach, f);
    return;
  }
  const Vec3& x = x_[a];
  const auto visit = within_reach(x, reach, f);
  for_each_still_resting(x, reach, visit);
  bins_.for_each_new_sleeper(x, reach, visit);
}

double World::speed_bound(std::int32_t i) const {
  return std::max(v_[i].norm(), w_[i].norm() * r_[i]) + settings_.gravity.norm() * dt_;
}

// The lists are built again when the slow spheres that cannot walk a list (outside the skin, woken
// or added since the build) and the sleepers outside the skin are more than an eighth of the awake
// bed: each of them costs a scan of the cell grid (or of the grid of those outside) every step. A
// sphere moving more than kSlowStepRel of the skin per step (the rain) would leave the skin within
// a few steps of a build, so it does not count.
void World::prepare_lists() {
  constexpr double kSlowStepRel = 0.05;
  lists_on_ = settings_.neighbour_lists;
  if (!lists_on_) return;
  const double dt = dt_;
  // The same vector before and after a build (which empties it).
  const std::vector<std::int32_t>& sleepers_outside = lists_.sleepers_outside(awake_);
  bool build = !lists_.built();
  if (!build) {
    std::int64_t slow_scanning = 0;
    const std::int64_t awake = static_cast<std::int64_t>(awake_ids_.size());
#pragma omp parallel for num_threads(loop_threads(awake)) schedule(static) reduction(+ : slow_scanning)
    for (std::int64_t k = 0; k < awake; ++k) {
      const std::int32_t i = awake_ids_[k];
      const double speed = speed_bound(i);
      const bool in = lists_.update_within(i, x_[i], speed, dt, kSlopRel * r_[i]);
      if (!(in && lists_.walks_list(i)) && speed * dt < kSlowStepRel * lists_.skin()) ++slow_scanning;
    }
    build = static_cast<std::size_t>(slow_scanning) + sleepers_outside.size() > awake_ids_.size() / 8 + 32;
  }
  if (build) build_lists();
  outside_ids_.clear();
  for (std::int32_t i : awake_ids_) {
    if (!lists_.within(i)) outside_ids_.push_back(i);
    counters_.list_walks += lists_.walks_list(i);
  }
  for (std::int32_t i : sleepers_outside)
    if (!lists_.within(i)) outside_ids_.push_back(i);
  bins_.set_outside(outside_ids_, x_, r_);
}

// Every awake sphere's list: the spheres within r_a + r_b + skin, in ascending order.
void World::build_lists() {
  ++counters_.list_builds;
  const double skin = settings_.list_skin > 0 ? settings_.list_skin : 0.5 * r_max_;
  lists_.begin_build(x_, skin);
  std::vector<std::int32_t> flat;
  auto list_of = [&](std::int32_t a, std::vector<std::int32_t>& out) {
    const std::size_t begin = out.size();
    out.push_back(a);
    out.push_back(0);  // the count, filled below
    for_each_near(x_[a], r_[a] + r_max_ + skin, [&](std::int32_t b, double d2) {
      const double range = r_[a] + r_[b] + skin;
      if (b != a && d2 < range * range) out.push_back(b);
    });
    std::sort(out.begin() + static_cast<std::ptrdiff_t>(begin + 2), out.end());
    out[begin + 1] = static_cast<std::int32_t>(out.size() - begin - 2);
  };
  for_awake_in_parallel(list_of, flat);
  for (std::size_t k = 0; k < flat.size(); k += 2 + static_cast<std::size_t>(flat[k + 1]))
    lists_.add_list(flat[k], flat.data() + k + 2, flat.data() + k + 2 + flat[k + 1]);
  for (std::int32_t i : awake_ids_) lists_.update_within(i, x_[i], speed_bound(i), dt_, kSlopRel * r_[i]);
}

// A moving sphere wakes the sleeping spheres it is about to touch when it is fast (an impact), and
// those resting on it as soon as it moves at all (their support is going).
void World::wake_touched() {
  if (!settings_.sleeping || awake_count_ == size()) return;
  bins_.set_new_sleepers(new_sleeper_ids_, x_, r_);
  const double dt = dt_;
  auto wake_near = [&](std::int32_t i, std::vector<std::int32_t>& to_wake) {
    const double speed = std::max(v_[i].norm(), w_[i].norm() * r_[i]);
    if (speed <= settings_.sleep_speed) return;
    const bool impact = speed > settings_.wake_speed;
    const double slop = kSlopRel * r_[i];
    for_each_sleeping_candidate(i, reach(r_[i], speed, 0.0), [&](std::int32_t j, double d2) {
      if (awake_[j]) return;
      if (!impact && x_[j].z() <= x_[i].z()) return;
      const double touch = r_[i] + r_[j] + speed * dt + slop;
      if (d2 < touch * touch) to_wake.push_back(j);
    });
  };
  std::vector<std::int32_t> to_wake;
  for_awake_in_parallel(wake_near, to_wake);
  if (to_wake.empty()) return;
  const std::ptrdiff_t awake_before = static_cast<std::ptrdiff_t>(awake_ids_.size());
  for (std::int32_t j : to_wake)
    if (!awake_[j]) {
      set_awake(j, true);
      awake_ids_.push_back(j);
    }
  // Sorting the whole list would be slow: a sorted run followed by a short one is the introsort's
  // bad case (it fell back to heap sort, 2 % of a full bed's pour).
  std::sort(awake_ids_.begin() + awake_before, awake_ids_.end());
  std::inplace_merge(awake_ids_.begin(), awake_ids_.begin() + awake_before, awake_ids_.end());
  rebuild_moving();
}

// f(i, out) for every awake sphere i, in blocks of consecutive awake spheres; out becomes the
// blocks' outputs joined in order, so the result does not depend on the thread count. The cost per
// sphere varies (the rain scans the grid, a listed sphere walks its list), so there are several
// blocks per thread, handed out as threads come free; a thread that runs `alongside` first takes
// fewer.
template <class T, class F>
void World::for_awake_in_parallel(F&& f, std::vector<T>& out, const std::function<void()>& alongside) {
  const int n = static_cast<int>(awake_ids_.size());
  const int threads = n >= 256 ? std::max(1, settings_.threads) : 1;
  if (threads == 1) {
    if (alongside) alongside();
    out.clear();
    for (std::int32_t i : awake_ids_) f(i, out);
    return;
  }
  const int blocks = 8 * threads;
  // The blocks' vectors are kept between steps, so that a step does not grow them again from
  // nothing (5 % of a 10^6-sphere pour). A block fills a local vector that has taken over the
  // kept one's storage: the kept vectors' headers share cache lines.
  std::vector<std::vector<T>>& parts = block_outputs(static_cast<T*>(nullptr));
  parts.resize(blocks);
  std::vector<std::size_t> offset(blocks + 1);
#pragma omp parallel num_threads(threads)
  {
#pragma omp single nowait
    if (alongside) alongside();
#pragma omp for schedule(dynamic, 1)
    for (int k = 0; k < blocks; ++k) {
      std::vector<T> part;
      part.swap(parts[k]);
      part.clear();
      for (int j = n * k / blocks; j < n * (k + 1) / blocks; ++j) f(awake_ids_[j], part);
      parts[k].swap(part);
    }
#pragma omp single
    {
      offset[0] = 0;
      for (int k = 0; k < blocks; ++k) offset[k + 1] = offset[k] + parts[k].size();
      out.resize(offset[blocks]);
    }
    // The join is a copy of the whole output (the contacts: 3 MB a step on a full bed): on threads.
#pragma omp for schedule(static, 1)
    for (int k = 0; k < blocks; ++k)
      std::copy(parts[k].begin(), parts[k].end(), out.begin() + static_cast<std::ptrdiff_t>(offset[k]));
  }
}

void World::find_contacts(const std::function<void()>& alongside) {
  const double dt = dt_;
  // b >= 0 a sphere, else a wall.
  auto make_contact = [&](int a, int b, const Vec3& n, double gap, double mu, double e) {
    Contact c;
    c.a = a;
    c.b = b;
    c.n = n;
    c.gap = gap;
    c.lever_a = b >= 0 ? r_[a] + 0.5 * gap : r_[a];
    c.lever_b = b >= 0 ? r_[b] + 0.5 * gap : 0.0;
    c.mu = mu;
    const double approach = sphere_contact_velocity(c).dot(n);
    // The approach before this step's gravity: the speed the impact happens at. Bouncing with
    // -e times the approach after it would hand every bounce g dt of extra speed, and a rattler
    // slower than e g dt / (1 - e) (0.06 m/s for glass at the default step) would gain energy with
    // each bounce and never settle.
    const bool b_falls = b >= 0 && awake_[b];
    const double approach_before = approach - (b_falls ? 0.0 : dt * settings_.gravity.dot(n));
    // An impact that closes the gap within the step bounces with -e u_n; anything slower may close
    // the open gap but not push in, and an overlap beyond the slop is pushed out by a fraction per
    // step (never all at once: that speed would stay in the spheres as a bounce).
    c.impact = approach_before < -settings_.bounce_threshold && approach * dt + gap < 0;
    // (Not kSlopRel, which keeps a contact in the list: this is the overlap left alone.)
    const double tolerated_overlap = settings_.overlap_slop_rel * (b >= 0 ? std::min(r_[a], r_[b]) : r_[a]);
    const double recovery = settings_.overlap_recovery * std::max(0.0, -gap - tolerated_overlap) / dt;
    c.target = c.impact ? -e * approach_before : gap >= 0 ? -gap / dt : recovery;
    return c;
  };
  auto contacts_of = [&](std::int32_t a, std::vector<Contact>& out) {
    const double speed_a = v_[a].norm();
    const std::size_t first = out.size();
    for_each_candidate(a, reach(r_[a], speed_a, v_max_), [&](std::int32_t b, double dist2) {
      if (b == a || (awake_[b] && b < a)) return;
      const double speed_b = awake_[b] ? v_[b].norm() : 0.0;
      const double dist = std::sqrt(dist2);
      const double gap = dist - r_[a] - r_[b];
      if (gap >= (speed_a + speed_b) * dt + contact_margin_rel_ * std::min(r_[a], r_[b])) return;
      // Coincident centres (never in a pour): separate along +z.
      const Vec3 n = dist > 0 ? Vec3((x_[a] - x_[b]) / dist) : Vec3(0, 0, 1);
      out.push_back(make_contact(a, b, n, gap, settings_.friction_pp, settings_.restitution_pp));
    });
    // Sleeping partners (the support) first, then awake ones, each in order of index: the same
    // whether they came from a list or the grid.
    std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end(), [&](const Contact& p, const Contact& q) {
      return awake_[p.b] != awake_[q.b] ? awake_[p.b] < awake_[q.b] : p.b < q.b;
    });
    const double wall_reach = r_[a] + speed_a * dt + contact_margin_rel_ * r_[a];
    for (std::size_t k = 0; k < walls_.walls.size(); ++k) {
      const Wall& wall = walls_.walls[k];
      if (!wall_within(wall, x_[a], wall_reach)) continue;
      const WallPoint wp = closest_point(wall, x_[a]);
      const double gap = wp.distance - r_[a];
      if (gap >= speed_a * dt + contact_margin_rel_ * r_[a]) continue;
      out.push_back(make_contact(a, -1 - static_cast<int>(k), wp.normal, gap, settings_.friction_pw,
                                 settings_.restitution_pw));
    }
  };
  for_awake_in_parallel(contacts_of, contacts_, alongside);
}

Vec3 World::sphere_contact_velocity(const Contact& c) const {
  Vec3 u = v_[c.a] - c.lever_a * w_[c.a].cross(c.n);
  if (c.b >= 0) u -= v_[c.b] + c.lever_b * w_[c.b].cross(c.n);
  return u;
}

// The previous step's impulses of the same (a, b) contact; both lists are grouped by a in
// ascending order, so one merge walk finds them. Impacts start cold (their impulse does not repeat).
// The solver applies these starting impulses.
void World::warm_start() {
  const std::int64_t count = static_cast<std::int64_t>(contacts_.size());
  // One block per thread, each starting its merge walk where its first sphere's run begins.
  const int blocks = loop_threads(count);
#pragma omp parallel for num_threads(blocks) schedule(static, 1)
  for (int block = 0; block < blocks; ++block) {
    const std::int64_t begin = count * block / blocks, end = count * (block + 1) / blocks;
    if (begin == end) continue;
    const auto first = std::lower_bound(prev_.begin(), prev_.end(), contacts_[begin].a,
                                        [](const Contact& p, std::int32_t a) { return p.a < a; });
    std::size_t k = static_cast<std::size_t>(first - prev_.begin());
    for (std::int64_t q = begin; q < end; ++q) {
      Contact& c = contacts_[q];
      while (k < prev_.size() && prev_[k].a < c.a) ++k;
      if (c.impact) continue;
      for (std::size_t j = k; j < prev_.size() && prev_[j].a == c.a; ++j) {
        const Contact& p = prev_[j];
        if (p.b != c.b) continue;
        c.lambda_n = p.lambda_n;
        Vec3 t = p.lambda_t - p.lambda_t.dot(c.n) * c.n;
        const double limit = c.mu * c.lambda_n, norm = t.norm();
        if (norm > limit) t *= limit / norm;
        c.lambda_t = t;
        break;
      }
    }
  }
}

// The contacts fall into kGroups slabs across x (cut at quantiles of the contacts, so the slabs
// hold alike shares), swept at once (the solver's sweeps, and the end-of-pour projection's). A
// contact whose two movable spheres lie in different slabs is swept after them: those across the
// boundaries of slabs 0 | 1 and 2 | 3 at once (they share no sphere), then the rest (across 1 | 2,
// or a slab narrower than a contact) on one thread, a third of the boundary contacts where all of
// them were. The awake spheres get solver slots slab by slab, in cell order within a slab, so a
// contact's two spheres lie near each other in memory.
// Within a group the first contact of every sphere comes first, then every second one, and so on,
// spheres in slot order: a sphere's contacts back to back would make each update wait for the one
// before. The order depends on the contacts alone, so the packing is the same for any thread count.
void World::group_contacts() {
  const std::int64_t count = static_cast<std::int64_t>(contacts_.size());
  const int blocks = loop_threads(count);
  std::vector<double>& xs = scratch_.contact_x;
  xs.resize(contacts_.size());
#pragma omp parallel for num_threads(blocks) schedule(static)
  for (std::int64_t k = 0; k < count; ++k) xs[k] = x_[contacts_[k].a].x();
  // The quartiles: the median, then the median of each half (each its exact order statistic, so the
  // same as three selections over the whole, in two thirds of the work).
  // (Fewer contacts than groups are sorted: the halves would be empty.)
  static_assert(kGroups == 4, "the splits are the quartiles");
  double splits[kGroups - 1] = {0.0, 0.0, 0.0};
  const auto at = [&](int g) { return xs.begin() + static_cast<std::ptrdiff_t>(xs.size() * g / kGroups); };
  if (xs.size() < kGroups) {
    std::sort(xs.begin(), xs.end());
  } else {
    std::nth_element(xs.begin(), at(2), xs.end());
#pragma omp parallel sections num_threads(blocks)
    {
#pragma omp section
      std::nth_element(xs.begin(), at(1), at(2));
#pragma omp section
      std::nth_element(at(2) + 1, at(3), xs.end());
    }
  }
  if (!xs.empty())
    for (int g = 1; g < kGroups; ++g) splits[g - 1] = *at(g);
  auto slab = [&](std::int32_t i) {
    return static_cast<int>(std::upper_bound(splits, splits + kGroups - 1, x_[i].x()) - splits);
  };
  // The groups: the slabs, the boundaries of slab pairs (0, 1), (2, 3), ..., then the rest.
  constexpr int kPairBoundaries = kGroups / 2, kGroupCount = kGroups + kPairBoundaries + 1;
  auto group_of = [&](const Contact& c) {
    const int ga = slab(c.a);
    if (contact_inverse_mass(c.b) == 0) return ga;
    const int gb = slab(c.b);
    if (ga == gb) return ga;
    const int low = std::min(ga, gb);
    return std::max(ga, gb) == low + 1 && low % 2 == 0 ? kGroups + low / 2 : kGroupCount - 1;
  };
  // The solver slots: the awake spheres by slab, in the moving list's (cell) order within a slab.
  // (The slabs' first slots, this sort's key_start, are not needed: the rows' sort reuses it.)
  std::vector<std::int32_t>& by_slot = scratch_.sphere_of_slot;
  by_slot.resize(awake_ids_.size());
  const std::vector<SphereBins::Entry>& moving = bins_.moving();
  const std::int64_t entries = static_cast<std::int64_t>(moving.size());
  const int slot_blocks = loop_threads(entries);
  blocked_counting_sort(
      slot_blocks, kGroups, scratch_.key_next, scratch_.key_start,
      [&](int block, auto&& f) {
        for (std::int64_t e = entries * block / slot_blocks; e < entries * (block + 1) / slot_blocks; ++e)
          if (awake_[moving[e].id]) f(slab(moving[e].id), moving[e].id);
      },
      [&](std::int32_t i, std::int32_t slot) {
        solver_slot_[i] = slot;
        by_slot[slot] = i;
      });
  // Each awake sphere's run of contacts (the list is grouped by a), and each contact's group and
  // rank in its run: in blocks, each counting its first rank back from its first contact.
  const std::int64_t awake = static_cast<std::int64_t>(awake_ids_.size());
#pragma omp parallel for num_threads(loop_threads(awake)) schedule(static)
  for (std::int64_t k = 0; k < awake; ++k) contact_begin_[awake_ids_[k]] = contact_end_[awake_ids_[k]] = 0;
  std::vector<int>& key = scratch_.key;
  key.resize(contacts_.size());
  int max_rank = 0;
#pragma omp parallel for num_threads(blocks) schedule(static, 1) reduction(max : max_rank)
  for (int block = 0; block < blocks; ++block) {
    const std::int64_t begin = count * block / blocks, end = count * (block + 1) / blocks;
    std::int64_t run = 0;
    while (begin < end && run < begin && contacts_[begin - run - 1].a == contacts_[begin].a) ++run;
    for (std::int64_t k = begin; k < end; ++k) {
      const Contact& c = contacts_[k];
      if (k > begin) run = contacts_[k - 1].a == c.a ? run + 1 : 0;
      if (run == 0) contact_begin_[c.a] = static_cast<std::int32_t>(k);
      if (k + 1 == count || contacts_[k + 1].a != c.a) contact_end_[c.a] = static_cast<std::int32_t>(k + 1);
      max_rank = std::max(max_rank, static_cast<int>(run));
      key[k] = group_of(c) * 1024 + static_cast<int>(std::min<std::int64_t>(run, 1023));
    }
  }
  // The rows by key, spheres in slot order within a key.
  const int ranks = std::min(max_rank + 1, 1024);
  const int keys = kGroupCount * ranks;
  const auto compact = [ranks](int k) { return (k / 1024) * ranks + k % 1024; };
  const std::int64_t slots = static_cast<std::int64_t>(by_slot.size());
  order_.resize(contacts_.size());
  std::vector<std::int32_t>& key_start = scratch_.key_start;
  blocked_counting_sort(
      blocks, keys, scratch_.key_next, key_start,
      [&](int block, auto&& f) {
        for (std::int64_t slot = slots * block / blocks; slot < slots * (block + 1) / blocks; ++slot)
          for (std::int32_t k = contact_begin_[by_slot[slot]]; k < contact_end_[by_slot[slot]]; ++k)
            f(compact(key[k]), k);
      },
      [&](std::int32_t k, std::int32_t row) { order_[row] = k; });
  groups_.row_start.resize(kGroupCount + 1);
  for (int g = 0; g <= kGroupCount; ++g) groups_.row_start[g] = key_start[g * ranks];
  groups_.phase_start = {0, kGroups, kGroups + kPairBoundaries, kGroupCount};
}

// The solver's copy of the step, in the order of group_contacts.
int World::loop_threads(std::int64_t count) const {
  return count >= 4096 ? std::max(1, settings_.threads) : 1;
}

void World::load_solver() {
  const std::int32_t static_slot = static_cast<std::int32_t>(awake_ids_.size());
  solver_.set_bodies(static_slot);
  for (std::int32_t slot = 0; slot < static_slot; ++slot) {
    const std::int32_t i = scratch_.sphere_of_slot[slot];
    solver_.set_body(slot, v_[i], w_[i]);
  }
  std::vector<SolverContact>& rows = solver_.contacts();
  rows.resize(contacts_.size());
  const std::int64_t count = static_cast<std::int64_t>(contacts_.size());
#pragma omp parallel for num_threads(loop_threads(count)) schedule(static)
  for (std::int64_t p = 0; p < count; ++p) {
    const Contact& c = contacts_[order_[p]];
    const double wa = inv_mass_[c.a], wb = contact_inverse_mass(c.b);
    SolverContact& row = rows[p];
    row.a = solver_slot_[c.a];
    row.b = wb > 0 ? solver_slot_[c.b] : static_slot;
    row.n = c.n;
    row.lever_a = c.lever_a;
    row.lever_b = c.lever_b;
    row.spin_a = wa * c.lever_a / (0.4 * r_[c.a] * r_[c.a]);
    row.spin_b = c.b >= 0 ? wb * c.lever_b / (0.4 * r_[c.b] * r_[c.b]) : 0.0;
    row.inv_mass_a = wa;
    row.inv_mass_b = wb;
    row.mass_n = 1.0 / (wa + wb);
    row.mass_t = 1.0 / (tangential_compliance(wa, c.lever_a, r_[c.a]) +
                        (c.b >= 0 ? tangential_compliance(wb, c.lever_b, r_[c.b]) : 0.0));
    row.mu = c.mu;
    row.target = c.target;
    row.lambda_n = c.lambda_n;
    row.lambda_t = c.lambda_t;
  }
}

// The solver's impulses back into the contacts (for the warm start and the support test) and its
// velocity changes into the spheres.
void World::store_solver() {
  const std::vector<SolverContact>& rows = solver_.contacts();
  const std::int64_t count = static_cast<std::int64_t>(rows.size());
#pragma omp parallel num_threads(loop_threads(count))
  {
#pragma omp for schedule(static) nowait
    for (std::int64_t p = 0; p < count; ++p) {
      Contact& c = contacts_[order_[p]];
      c.lambda_n = rows[p].lambda_n;
      c.lambda_t = rows[p].lambda_t;
    }
    const std::int64_t awake = static_cast<std::int64_t>(awake_ids_.size());
#pragma omp for schedule(static)
    for (std::int64_t k = 0; k < awake; ++k) {
      const std::int32_t i = awake_ids_[k];
      v_[i] += solver_.velocity_change(solver_slot_[i]);
      w_[i] += solver_.spin_change(solver_slot_[i]);
    }
  }
}

// A push moves sphere a, and b unless it is an obstacle (a wall, or a sleeper: its share is 0).
bool World::project_sweep(double tolerance_rel) {
  bool moved = false;
  for (const Contact& c : contacts_) {
    const int a = c.a;
    if (c.b >= 0) {
      const int b = c.b;
      Vec3 n;
      const double push = pair_push(x_[a], r_[a], x_[b], r_[b], tolerance_rel, n);
      if (push == 0) continue;
      part_pair(x_[a], inv_mass_[a], x_[b], contact_inverse_mass(b), push, n);
    } else if (!push_off_wall(walls_.walls[-1 - c.b], x_[a], r_[a], tolerance_rel)) {
      continue;
    }
    moved = true;
    ++counters_.projections;
  }
  return moved;
}

// The same sweeps at the end of the pour, every sphere movable, on threads: on a copy in the solver
// slots and the sweep groups of group_contacts (grouped_projection.hpp).
int World::project_overlaps_in_groups(int sweeps, double tolerance_rel) {
  group_contacts();
  std::vector<GroupedProjection::Body>& bodies = final_projection_.bodies();
  bodies.resize(awake_ids_.size());
  for (std::size_t slot = 0; slot < bodies.size(); ++slot) {
    const std::int32_t i = scratch_.sphere_of_slot[slot];
    bodies[slot] = GroupedProjection::Body{x_[i], r_[i], inv_mass_[i]};
  }
  std::vector<GroupedProjection::Pair>& pairs = final_projection_.pairs();
  pairs.resize(contacts_.size());
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const Contact& c = contacts_[order_[p]];
    pairs[p] = GroupedProjection::Pair{solver_slot_[c.a], c.b >= 0 ? solver_slot_[c.b] : c.b};
  }
  const int run = final_projection_.run(groups_, walls_, sweeps, tolerance_rel, settings_.threads, counters_.projections);
  for (std::size_t slot = 0; slot < bodies.size(); ++slot) x_[scratch_.sphere_of_slot[slot]] = bodies[slot].x;
  return run;
}

// At the end of a pour the bed is compressed a little everywhere (what the unconverged sweeps left).
// Pushing both spheres of a pair apart moves that excess up one layer per sweep, with every contact
// of a deep bed overlapping again in every sweep; the full-size g 6 x 16 bed was left at 1.3e-5 r
// after 25,000 such sweeps, and at 1e-9 r by 2,914 of these after them. Swept bottom-up (by the
// lower sphere's height) with only the upper sphere moved, and walls pushing their sphere off, the
// excess rises to the free top of the bed within a sweep. That alone cannot part two spheres side
// by side between walls (the lower one never moves), so each upward sweep is followed by a plain
// one (project_sweep). Returns the sweeps run.
int World::project_upward(int sweeps, double tolerance_rel) {
  std::vector<std::int32_t> order(contacts_.size());
  std::iota(order.begin(), order.end(), 0);
  auto low = [&](const Contact& c) { return c.b >= 0 ? std::min(x_[c.a].z(), x_[c.b].z()) : x_[c.a].z(); };
  std::stable_sort(order.begin(), order.end(),
                   [&](std::int32_t p, std::int32_t q) { return low(contacts_[p]) < low(contacts_[q]); });
  int s = 0;
  while (s < sweeps) {
    ++s;
    bool moved = false;
    for (const std::int32_t k : order) {
      const Contact& c = contacts_[k];
      const int a = c.a;
      if (c.b >= 0) {
        const int b = c.b;
        Vec3 n;
        const double push = pair_push(x_[a], r_[a], x_[b], r_[b], tolerance_rel, n);
        if (push == 0) continue;
        if (x_[a].z() >= x_[b].z())
          x_[a] += push * n;
        else
          x_[b] -= push * n;
      } else if (!push_off_wall(walls_.walls[-1 - c.b], x_[a], r_[a], tolerance_rel)) {
        continue;
      }
      moved = true;
    }
    moved = project_sweep(tolerance_rel) || moved;
    if (!moved) break;
  }
  return s;
}

// Still means the centre has stayed within sleep_speed x sleep_time of where it was when the
// window began: a sphere jittering in place in a tight wedge (where the sweeps converge slowly) is
// at rest, a sphere rolling away is not.
void World::update_sleep() {
  if (!settings_.sleeping) return;
  // The marks on threads: two contacts may mark the same sphere, each writing the same 1.
  const std::int64_t count = static_cast<std::int64_t>(contacts_.size());
  const auto mark = [&](char value, bool loaded_only) {
#pragma omp parallel for num_threads(loop_threads(count)) schedule(static)
    for (std::int64_t k = 0; k < count; ++k) {
      const Contact& c = contacts_[k];
      if (loaded_only && !(c.lambda_n > 0)) continue;
#pragma omp atomic write
      supported_[c.a] = value;
      if (c.b >= 0) {
#pragma omp atomic write
        supported_[c.b] = value;
      }
    }
  };
  mark(1, true);
  const double reach2 = std::pow(settings_.sleep_speed * settings_.sleep_time, 2);
  std::size_t kept = 0;
  for (std::int32_t i : awake_ids_) {
    bool stays_awake = true;
    if ((x_[i] - anchor_[i]).squaredNorm() > reach2) {
      anchor_[i] = x_[i];
      still_time_[i] = 0.0;
    } else {
      still_time_[i] += dt_;
      if (supported_[i] && still_time_[i] >= settings_.sleep_time) {
        set_awake(i, false);
        stays_awake = false;
      }
    }
    if (stays_awake) awake_ids_[kept++] = i;
  }
  awake_ids_.resize(kept);
  mark(0, false);
}

// Gauss–Seidel carries an impulse about one layer of contacts per sweep, so an awake column that
// holds its own weight needs sweeps in proportion to its depth; with too few it sinks a little each
// step, the motion wakes the spheres round it, and in a deep bed the whole bed ends up awake.
// The depth is that of the deepest cluster of awake spheres joined by contacts that carried load in
// the last step (the rain in flight has contacts too, but carries nothing). A sleeping sphere or a
// wall under a cluster is a fixed support, so a sphere awake deep in a sleeping bed (a rattler) is a
// cluster of its own one layer deep: the span of all awake load-bearing spheres would have given the
// surface layer of a settling full bed half as many sweeps again as its own depth needs.
int World::sweep_limit() {
  if (!(settings_.sweeps_per_layer > 0) || !(settings_.layer_height > 0)) return settings_.max_sweeps;
  // The load-bearing contacts of awake spheres, as (a, b) with b = -1 for a fixed support: one pass
  // over the last step's contacts, then the clusters on this short list.
  std::vector<std::array<std::int32_t, 2>>& bearing = scratch_.bearing;
  bearing.clear();
  for (const Contact& c : prev_)
    if (c.lambda_n > 0 && awake_[c.a]) bearing.push_back({c.a, c.b >= 0 && awake_[c.b] ? c.b : -1});
  if (bearing.empty()) return settings_.max_sweeps;  // no awake sphere carried load
  std::vector<std::int32_t>& parent = scratch_.cluster_parent;
  std::vector<std::int32_t>& rank = scratch_.cluster_rank;
  std::vector<double>& z_low = scratch_.cluster_z_low;
  std::vector<double>& z_high = scratch_.cluster_z_high;
  parent.resize(x_.size());
  rank.resize(x_.size());
  z_low.resize(x_.size());
  z_high.resize(x_.size());
  boost::disjoint_sets<std::int32_t*, std::int32_t*> clusters(rank.data(), parent.data());
  for (const auto& [a, b] : bearing)
    for (const std::int32_t i : {a, b})
      if (i >= 0) {
        clusters.make_set(i);
        z_low[i] = INFINITY;
        z_high[i] = -INFINITY;
      }
  for (const auto& [a, b] : bearing)
    if (b >= 0) clusters.union_set(a, b);
  double deepest = 0.0;
  for (const auto& [a, b] : bearing)
    for (const std::int32_t i : {a, b})
      if (i >= 0) {
        const std::int32_t root = clusters.find_set(i);
        z_low[root] = std::min(z_low[root], x_[i].z());
        z_high[root] = std::max(z_high[root], x_[i].z());
        deepest = std::max(deepest, z_high[root] - z_low[root]);
      }
  const double layers = deepest / settings_.layer_height + 1;
  return std::max(settings_.max_sweeps, static_cast<int>(std::ceil(settings_.sweeps_per_layer * layers)));
}

// The speed exceeded by no more than kFastShare of the awake spheres sets the step, not the
// fastest one: the fastest of a bed grows with the bed (0.79 / 0.93 / 1.03 m/s on average in the
// rain of 10^4 / 1.6 10^5 / 10^6 spheres), and with it the steps per sphere. The few faster
// spheres move further than step_distance; in a pour, whose shortest step is the one at the fastest
// fall and whose longest is twice that, at most twice as far. Below 1 / kFastShare awake spheres
// this is the fastest one.
double World::step_length() {
  double dt = settings_.dt;
  if (settings_.dt_max > settings_.dt) {
    constexpr double kFastShare = 1e-3;
    std::vector<double>& speed2 = scratch_.speed2;
    speed2.resize(awake_ids_.size());
    for (std::size_t k = 0; k < awake_ids_.size(); ++k) speed2[k] = v_[awake_ids_[k]].squaredNorm();
    double v2 = 0.0;
    if (!speed2.empty()) {
      const auto rank = speed2.end() - 1 - static_cast<std::ptrdiff_t>(kFastShare * static_cast<double>(speed2.size()));
      std::nth_element(speed2.begin(), rank, speed2.end());
      v2 = *rank;
    }
    // That centre's speed after this step's gravity, at the longest step.
    const double v = std::sqrt(v2) + settings_.gravity.norm() * settings_.dt_max;
    dt = std::clamp(settings_.step_distance / v, settings_.dt, settings_.dt_max);
  }
  return dt;
}

void World::step() {
  dt_ = step_length();
  counters_.longest_dt = std::max(counters_.longest_dt, dt_);
  const double dt = dt_;
  refresh_bins();
  prepare_lists();
  wake_touched();
  const std::int64_t awake = static_cast<std::int64_t>(awake_ids_.size());
  double v_max = 0.0;
#pragma omp parallel for num_threads(loop_threads(awake)) schedule(static) reduction(max : v_max)
  for (std::int64_t k = 0; k < awake; ++k) {
    Vec3& v = v_[awake_ids_[k]];
    v += settings_.gravity * dt;
    v_max = std::max(v_max, v.norm());
  }
  v_max_ = v_max;
  // The sweep limit reads the last step's contacts and the awake flags and positions, which the
  // contact search reads too: it runs beside it.
  int limit = settings_.max_sweeps;
  find_contacts([&] { limit = sweep_limit(); });
  warm_start();
  group_contacts();
  load_solver();
  const double tolerance = settings_.sweep_tolerance * (min_weight_ * dt);
  bool converged = true;
  counters_.largest_sweep_limit = std::max(counters_.largest_sweep_limit, limit);
  const int sweeps = solver_.solve(groups_, limit, tolerance, settings_.threads, converged);
  store_solver();
  counters_.sweeps += sweeps;
  counters_.contact_solves += static_cast<std::int64_t>(sweeps) * static_cast<std::int64_t>(contacts_.size());
  if (!converged) ++counters_.unconverged_steps;
#pragma omp parallel for num_threads(loop_threads(awake)) schedule(static)
  for (std::int64_t k = 0; k < awake; ++k) x_[awake_ids_[k]] += v_[awake_ids_[k]] * dt;
  update_sleep();
  counters_.contact_steps += static_cast<std::int64_t>(contacts_.size());
  counters_.awake_sphere_steps += awake_count_;
  std::swap(prev_, contacts_);
  ++counters_.steps;
  time_ += dt;
}

double World::remove_overlaps(double tolerance_rel, int max_sweeps) {
  // Every sphere movable: wake all, list every touching pair and wall once, project. Pushes can
  // press a sphere into one that was not listed (a bed still moving at the end), so the list is
  // found again while overlaps remain, a few rounds at most. A round that runs out of sweeps hands
  // over to the other kind: the plain sweeps stall in a deep walled bed, where the upward ones
  // (project_upward, a fifth of the budget) carry the excess to the top in a few hundred; those in
  // turn stall on pairs side by side between walls (g 6 x 16 at 2.4e-9 r), which the plain ones
  // part.
  constexpr int kRounds = 5;
  // The pairs listed are those within 0.1 r, not kSlopRel: the projection moves spheres by up to
  // 0.1 r (the b3 half bed: median 0.013 r, the bed rising as its contacts part), and with 0.02 r
  // the first round pressed spheres into pairs it had not listed, by up to 0.085 r on the full
  // preset b bed, so two more rounds each redid most of the work (3,202 sweeps against 1,532).
  constexpr double kFinalMarginRel = 0.1;
  contact_margin_rel_ = kFinalMarginRel;
  for (int i = 0; i < size(); ++i) set_awake(i, true);
  lists_on_ = false;
  awake_ids_.resize(size());
  std::iota(awake_ids_.begin(), awake_ids_.end(), 0);
  double worst = 0.0;
  const int upward_budget = std::max(1, max_sweeps / 5);
  bool upward = false;
  for (int round = 0; round < 2 * kRounds; ++round) {
    std::vector<Vec3> saved_v = v_;
    for (Vec3& v : v_) v.setZero();
    refresh_bins();
    v_max_ = 0.0;
    find_contacts();
    v_ = std::move(saved_v);
    const int budget = upward ? upward_budget : max_sweeps;
    const int run = upward ? project_upward(budget, tolerance_rel) : project_overlaps_in_groups(budget, tolerance_rel);
    counters_.final_sweeps += run;
    worst = max_overlap_rel();
    if (worst <= tolerance_rel) break;
    if (run >= budget) upward = !upward;
  }
  contact_margin_rel_ = kSlopRel;
  return worst;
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
  for (std::int32_t i : awake_ids_) s = std::max(s, v_[i].norm());
  return s;
}

World::Motion World::motion(double speed, double long_awake) const {
  Motion m;
  for (std::int32_t i : awake_ids_) {
    if (time_ - awake_since_[i] > long_awake)
      ++m.long_awake;
    else if (v_[i].squaredNorm() > speed * speed)
      ++m.fast;
  }
  return m;
}

double World::max_overlap_rel() const {
  std::vector<std::int32_t> all(size());
  std::iota(all.begin(), all.end(), 0);
  Vec3 lo = x_.empty() ? Vec3::Zero() : x_[0], hi = lo;
  for (const Vec3& x : x_) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  SphereBins bins;
  bins.rebuild(lo, hi, 2 * r_max_, static_cast<std::size_t>(size()), all, x_, r_);
  double worst = 0.0;
  for (int a = 0; a < size(); ++a) {
    bins.for_each_resting(x_[a], r_[a] + r_max_, [&](const SphereBins::Entry& e) {
      if (e.id <= a) return;
      const double overlap = r_[a] + e.r - (x_[a] - Vec3(e.x, e.y, e.z)).norm();
      worst = std::max(worst, overlap / std::min(r_[a], e.r));
    });
    for (const Wall& wall : walls_.walls)
      if (wall_within(wall, x_[a], r_[a])) worst = std::max(worst, (r_[a] - closest_point(wall, x_[a]).distance) / r_[a]);
  }
  return worst;
}

}  // namespace packbed::rigid
