#include "packers/dem/stepper.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "geometry/wall.hpp"

namespace packbed::dem {

template <class Model>
Stepper<Model>::Stepper(WallSet walls, const Params& particle_particle, const Params& particle_wall,
                        const StepperSettings& settings, int capacity)
    : walls_(std::move(walls)), pp_(particle_particle), pw_(particle_wall), settings_(settings) {
  threads_ = std::max(1, settings.threads);
  processors_ = std::max(1, omp_get_num_procs());
  tally_.reserve(threads_);
  p_.reserve(capacity);
  id_.reserve(capacity);
  asleep_.reserve(capacity);
  wake_.reserve(capacity);
  still_steps_.reserve(capacity);
  reference_position_.setZero(3, capacity);
}

template <class Model>
int Stepper<Model>::add(const Vec3& x, const Vec3& v, double radius, double density) {
  if (p_.count >= p_.capacity()) throw std::runtime_error("DEM stepper: more spheres than its capacity");
  const int i = p_.count++;
  const double mass = density * (4.0 / 3.0) * M_PI * radius * radius * radius;
  p_.position.col(i) = x;
  p_.velocity.col(i) = v;
  p_.angular_velocity.col(i).setZero();
  p_.radius[i] = radius;
  p_.mass[i] = mass;
  p_.inv_mass[i] = 1.0 / mass;
  p_.inv_inertia[i] = 1.0 / (0.4 * mass * radius * radius);
  // Until the next force evaluation the newcomer feels gravity only; the others keep their forces.
  p_.force.col(i) = mass * settings_.gravity;
  p_.torque.col(i).setZero();
  id_.push_back(i);
  asleep_.push_back(0);
  wake_.push_back(0);
  still_steps_.push_back(0);
  needs_rebuild_ = true;
  return i;
}

template <class Model>
void Stepper<Model>::reorder(const std::vector<std::int32_t>& old_slot) {
  const int n = p_.count;
  auto columns = [&](Eigen::Matrix3Xd& a) {
    Eigen::Matrix3Xd moved(3, n);
    for (int s = 0; s < n; ++s) moved.col(s) = a.col(old_slot[s]);
    a.leftCols(n) = moved;
  };
  auto entries = [&](auto& a) {
    std::decay_t<decltype(a)> moved(a);
    for (int s = 0; s < n; ++s) moved[s] = a[old_slot[s]];
    a = std::move(moved);
  };
  columns(p_.position);
  columns(p_.velocity);
  columns(p_.angular_velocity);
  columns(p_.force);
  columns(p_.torque);
  entries(p_.radius);
  entries(p_.mass);
  entries(p_.inv_mass);
  entries(p_.inv_inertia);
  entries(id_);
  entries(asleep_);
  entries(wake_);
  entries(still_steps_);
}

template <class Model>
void Stepper<Model>::rebuild() {
  const int n = p_.count;
  std::vector<std::int32_t> old_slot;
  if (settings_.sort_spatially) {
    old_slot = spatial_order(p_.position, p_.radius, n, settings_.skin);
    bool moved = false;
    for (int s = 0; s < n && !moved; ++s) moved = old_slot[s] != s;
    if (moved)
      reorder(old_slot);
    else
      old_slot.clear();  // already in cell order (a settled bed): nothing to move
  }
  CompressedRows pairs, wall_rows;
  build_pair_list(p_.position, p_.radius, n, settings_.skin, team_size(), pairs);
  build_wall_list(walls_, p_.position, p_.radius, n, settings_.skin, team_size(), wall_rows);
  std::vector<History> pair_history, wall_history;
  carry_history(pairs_, pair_history_, pairs, pair_history, old_slot, true);
  carry_history(wall_rows_, wall_history_, wall_rows, wall_history, old_slot, false);
  pairs_ = std::move(pairs);
  wall_rows_ = std::move(wall_rows);
  pair_history_ = std::move(pair_history);
  wall_history_ = std::move(wall_history);
  incoming_pairs(pairs_, incoming_);
  reaction_.resize(pairs_.partners.size());
  balance_blocks();
  reference_position_.leftCols(n) = p_.position.leftCols(n);
  max_displacement2_ = 0.0;
  needs_rebuild_ = false;
  ++rebuilds_;
}

template <class Model>
void Stepper<Model>::balance_blocks() {
  const int n = p_.count, nt = team_size();
  // In quarters of a contact test: a list entry costs about one test, the integration of a sphere
  // about two; a sleeping sphere only reads its partners' flags (a quarter of a test each).
  constexpr std::int64_t kSphereCost = 8, kEntryCost = 4, kSleeperCost = 1;
  auto row = [](const CompressedRows& rows, int i) -> std::int64_t {
    return i < rows.rows() ? rows.offsets[i + 1] - rows.offsets[i] : 0;
  };
  auto cost = [&](int i) -> std::int64_t {
    if (asleep_[i]) return kSleeperCost * (1 + row(pairs_, i));
    return kSphereCost + kEntryCost * (row(pairs_, i) + row(wall_rows_, i));
  };
  std::int64_t total = 0;
  for (int i = 0; i < n; ++i) total += cost(i);
  block_start_.assign(nt + 1, n);
  block_start_[0] = 0;
  std::int64_t done = 0;
  int b = 1;
  for (int i = 0; i < n && b < nt; ++i) {
    done += cost(i);
    while (b < nt && done * nt >= total * b) block_start_[b++] = i + 1;
  }
  sleep_changes_since_balance_ = 0;
}

template <class Model>
void Stepper<Model>::compute_forces() {
  evaluate_forces(0.0, false);
}

template <class Model>
void Stepper<Model>::evaluate_forces(double history_dt, bool then_kick) {
  if (needs_rebuild_) rebuild();
  const int nt = team_size();
  std::vector<ThreadTally>& tally = tally_;
  tally.assign(nt, ThreadTally{});
  const double cap = settings_.overlap_cap;
  const Vec3 g = settings_.gravity;
  // Local copies: the compiler may then hoist the laws' constant factors out of the loop (no aliasing
  // with the force arrays).
  const Params pp = pp_, pw = pw_;
  const Eigen::Matrix3Xd& x = p_.position;
  const Eigen::Matrix3Xd& v = p_.velocity;
  const Eigen::Matrix3Xd& w = p_.angular_velocity;
  const Eigen::VectorXd& r = p_.radius;
  const Eigen::VectorXd& m = p_.mass;
  Eigen::Matrix3Xd& force = p_.force;
  Eigen::Matrix3Xd& torque = p_.torque;
  const std::int32_t* pair_offsets = pairs_.offsets.data();
  const std::int32_t* partners = pairs_.partners.data();
  const std::int32_t* wall_offsets = wall_rows_.offsets.data();
  const std::int32_t* wall_ids = wall_rows_.partners.data();
  const std::int32_t* incoming_offsets = incoming_.offsets.data();
  const std::int32_t* incoming = incoming_.partners.data();
  History* pair_history = pair_history_.data();
  History* wall_history = wall_history_.data();
  Reaction* reaction = reaction_.data();
  // Sleeping: a step skips pairs of two sleepers and flags sleepers to wake; an evaluation of forces
  // only (the first, the last, tests) evaluates every pair and wakes no one.
  const bool freeze = settings_.sleep_speed > 0 && then_kick;
  const std::uint8_t* asleep = asleep_.data();
  std::uint8_t* wake = wake_.data();
  const double wake_speed2 = settings_.wake_speed * settings_.wake_speed;

#pragma omp parallel num_threads(nt) if (nt > 1)
  {
    ThreadTally s;
    // Thread t takes blocks t, t + team, ... (one block each unless the team is smaller, as in a
    // nested region). Plain loops rather than a callback: GCC would not inline a lambda this big, and
    // the tallies and constants would then live in memory.
    const int blocks = static_cast<int>(block_start_.size()) - 1;
    const int first_block = omp_get_thread_num(), team = omp_get_num_threads();
    if (first_block == 0) largest_team_ = std::max(largest_team_, team);  // the team OpenMP gave
    // Own row and walls: the force on i from every contact i takes part in as the lower slot.
    for (int b = first_block; b < blocks; b += team)
    for (int i = block_start_[b]; i < block_start_[b + 1]; ++i) {
      const bool i_asleep = asleep[i] != 0;
      if (freeze && i_asleep) {  // most sleepers have only sleeping partners in their row: nothing to do
        bool awake_partner = false;
        for (std::int32_t k = pair_offsets[i]; k < pair_offsets[i + 1] && !awake_partner; ++k)
          awake_partner = asleep[partners[k]] == 0;
        if (!awake_partner) continue;
      }
      const Vec3 xi = x.col(i), vi = v.col(i), wi = w.col(i);
      const double ri = r[i], mi = m[i];
      Vec3 fi = mi * g;
      Vec3 ti = Vec3::Zero();
      for (std::int32_t k = pair_offsets[i]; k < pair_offsets[i + 1]; ++k) {
        const std::int32_t j = partners[k];
        const bool j_asleep = asleep[j] != 0;
        if (freeze && i_asleep && j_asleep) continue;  // frozen pair: spring and reaction keep their values
        const Vec3 d = xi - x.col(j);
        const double rj = r[j], rsum = ri + rj;
        const double dist2 = d.squaredNorm();
        // One end asleep: the sleeper wakes when the contact opens (a spring that is not zero was
        // touching) or when the awake end, touching it, moves faster than wake_speed.
        const bool one_asleep = freeze && i_asleep != j_asleep;
        const int sleeper = i_asleep ? i : j, mover = i_asleep ? j : i;
        if (dist2 >= rsum * rsum) {
          if (one_asleep && !pair_history[k].isZero(0.0)) {
#pragma omp atomic write
            wake[sleeper] = 1;
          }
          pair_history[k].setZero();  // contact open: history dropped
          reaction[k].force.setZero();
          reaction[k].torque.setZero();
          continue;
        }
        if (one_asleep && v.col(mover).squaredNorm() > wake_speed2) {
#pragma omp atomic write
          wake[sleeper] = 1;
        }
        const double dist = std::sqrt(dist2);
        ContactGeometry geo;
        // Coincident centres (only in a forced huge-overlap case): push apart along +z, by slot order.
        geo.normal = dist > 0 ? Vec3(d / dist) : Vec3(0, 0, 1);
        const double overlap = rsum - dist;
        geo.r_eff = ri * rj / rsum;
        const double mj = m[j];
        geo.m_eff = mi * mj / (mi + mj);
        const double limit = cap * geo.r_eff;
        if (overlap > limit) {
          geo.overlap = limit;
          ++s.capped;
        } else {
          geo.overlap = overlap;
        }
        s.max_overlap_rel = std::max(s.max_overlap_rel, overlap / (2 * std::min(ri, rj)));
        // Lever arms from the true overlap so that c_i + c_j = |x_i - x_j|: with the torques below
        // the pair then conserves angular momentum exactly, capped or not.
        const double ci = ri - 0.5 * overlap, cj = rj - 0.5 * overlap;
        const auto res = Model::evaluate(pp, geo, vi - v.col(j), ci * wi + cj * w.col(j),
                                         pair_history[k], history_dt);
        fi += res.force;
        const Vec3 arm_free = geo.normal.cross(res.tangential);
        ti -= ci * arm_free;
        reaction[k].force = -res.force;
        reaction[k].torque = -cj * arm_free;
        ++s.pairs;
      }
      if (freeze && i_asleep) continue;  // force stays zero; walls do not move, nor do its wall contacts
      for (std::int32_t k = wall_offsets[i]; k < wall_offsets[i + 1]; ++k) {
        const WallPoint wp = closest_point(walls_.walls[wall_ids[k]], xi);
        const double overlap = ri - wp.distance;
        if (overlap <= 0) {
          wall_history[k].setZero();
          continue;
        }
        ContactGeometry geo;
        geo.normal = wp.normal;
        geo.r_eff = ri;
        geo.m_eff = mi;
        const double limit = cap * ri;
        if (overlap > limit) {
          geo.overlap = limit;
          ++s.capped;
        } else {
          geo.overlap = overlap;
        }
        s.max_overlap_rel = std::max(s.max_overlap_rel, overlap / (2 * ri));
        const double ci = std::max(0.0, ri - 0.5 * overlap);
        const auto res = Model::evaluate(pw, geo, vi, ci * wi, wall_history[k], history_dt);
        fi += res.force;
        ti -= ci * geo.normal.cross(res.tangential);
        ++s.walls;
      }
      if (i_asleep) continue;  // a sleeper's force stays zero
      force.col(i) = fi;
      torque.col(i) = ti;
    }
#pragma omp barrier
    // Every reaction is stored: the reactions on j from the rows of lower slots, in list order, then
    // the second half kick while the sphere's data are still in cache.
    for (int b = first_block; b < blocks; b += team)
    for (int j = block_start_[b]; j < block_start_[b + 1]; ++j) {
      if (asleep[j]) {
        if (freeze && wake[j]) update_sleep(j, s);  // wakes at rest: its full force comes next step
        continue;
      }
      Vec3 f = force.col(j), tq = torque.col(j);
      for (std::int32_t e = incoming_offsets[j]; e < incoming_offsets[j + 1]; ++e) {
        f += reaction[incoming[e]].force;
        tq += reaction[incoming[e]].torque;
      }
      force.col(j) = f;
      torque.col(j) = tq;
      if (then_kick) half_kick(j, s);
      if (freeze) update_sleep(j, s);
    }
    tally[omp_get_thread_num()] = s;
  }
  current_max_overlap_rel_ = 0.0;
  touching_pairs_ = touching_walls_ = 0;
  int first_bad = -1;
  for (const ThreadTally& s : tally) {
    current_max_overlap_rel_ = std::max(current_max_overlap_rel_, s.max_overlap_rel);
    capped_contacts_ += s.capped;
    speed_limited_ += s.limited;
    touching_pairs_ += s.pairs;
    touching_walls_ += s.walls;
    sleeping_ += s.fell_asleep - s.woke;
    sleeps_ += s.fell_asleep;
    wakes_ += s.woke;
    sleep_changes_since_balance_ += s.fell_asleep + s.woke;
    if (first_bad < 0) first_bad = s.first_bad;  // thread order = slot order: the lowest bad slot
  }
  max_overlap_rel_ = std::max(max_overlap_rel_, current_max_overlap_rel_);
  forces_valid_ = true;
  if (first_bad >= 0) report_non_finite(first_bad);
}

template <class Model>
void Stepper<Model>::kick_drift() {
  const int n = p_.count, nt = team_size();
  const double dt = settings_.dt, half = 0.5 * dt;
  std::vector<ThreadTally>& tally = tally_;
  tally.assign(nt, ThreadTally{});
  // Spheres added since the last rebuild: blocks must cover them before the rebuild that follows.
  // Sleepers cost little: blocks are balanced again once 5 % of the spheres changed state.
  if (block_start_.size() != static_cast<std::size_t>(nt) + 1 || block_start_.back() != n ||
      sleep_changes_since_balance_ * 20 > n)
    balance_blocks();
#pragma omp parallel num_threads(nt) if (nt > 1)
  {
    double worst = 0.0;
    const int blocks = static_cast<int>(block_start_.size()) - 1;
    for (int b = omp_get_thread_num(); b < blocks; b += omp_get_num_threads())
    for (int i = block_start_[b]; i < block_start_[b + 1]; ++i) {
      // A sleeper has no velocity or force, and its displacement is already in the maximum.
      if (asleep_[i]) continue;
      p_.velocity.col(i) += (half * p_.inv_mass[i]) * p_.force.col(i);
      p_.angular_velocity.col(i) += (half * p_.inv_inertia[i]) * p_.torque.col(i);
      p_.position.col(i) += dt * p_.velocity.col(i);
      worst = std::max(worst, (p_.position.col(i) - reference_position_.col(i)).squaredNorm());
    }
    tally[omp_get_thread_num()].max_displacement2 = worst;
  }
  for (const ThreadTally& s : tally) max_displacement2_ = std::max(max_displacement2_, s.max_displacement2);
  const double half_skin = 0.5 * settings_.skin;
  if (max_displacement2_ > half_skin * half_skin) needs_rebuild_ = true;
}

template <class Model>
PACKBED_DEM_INLINE void Stepper<Model>::half_kick(int i, ThreadTally& s) {  // inlined: once per sphere-step
  const double half = 0.5 * settings_.dt, vmax = settings_.speed_limit;
  p_.velocity.col(i) += (half * p_.inv_mass[i]) * p_.force.col(i);
  p_.angular_velocity.col(i) += (half * p_.inv_inertia[i]) * p_.torque.col(i);
  const double probe = p_.position.col(i).sum() + p_.velocity.col(i).sum() + p_.angular_velocity.col(i).sum();
  if (!std::isfinite(probe) && s.first_bad < 0) s.first_bad = i;
  const double speed2 = p_.velocity.col(i).squaredNorm();
  if (speed2 > vmax * vmax) {  // never true for an infinite limit
    p_.velocity.col(i) *= vmax / std::sqrt(speed2);
    ++s.limited;
  }
}

template <class Model>
PACKBED_DEM_INLINE void Stepper<Model>::update_sleep(int i, ThreadTally& s) {
  if (asleep_[i]) {  // flagged to wake this step
    asleep_[i] = wake_[i] = 0;
    still_steps_[i] = 0;
    ++s.woke;
    return;
  }
  const double slow2 = settings_.sleep_speed * settings_.sleep_speed;
  const double spin_speed2 = p_.angular_velocity.col(i).squaredNorm() * p_.radius[i] * p_.radius[i];
  if (p_.velocity.col(i).squaredNorm() >= slow2 || spin_speed2 >= slow2) {
    still_steps_[i] = 0;
    return;
  }
  if (++still_steps_[i] < settings_.sleep_steps) return;
  asleep_[i] = 1;
  p_.velocity.col(i).setZero();
  p_.angular_velocity.col(i).setZero();
  p_.force.col(i).setZero();  // the first half kick after it wakes adds nothing
  p_.torque.col(i).setZero();
  ++s.fell_asleep;
}

template <class Model>
void Stepper<Model>::report_non_finite(int i) const {
  std::ostringstream msg;
  msg << "DEM: non-finite state of particle " << id_[i] << " at step " << steps_ + 1 << " (t = " << time_
      << " s): x = (" << p_.position.col(i).transpose() << "), v = (" << p_.velocity.col(i).transpose()
      << "), radius = " << p_.radius[i] << "; the time step may be too large for the material";
  throw std::runtime_error(msg.str());
}

template <class Model>
void Stepper<Model>::step() {
  // Setup evaluation, as LIGGGHTS does before the first step: forces without advancing history.
  if (!forces_valid_) evaluate_forces(0.0, false);
  kick_drift();
  evaluate_forces(settings_.dt, true);
  time_ += settings_.dt;
  ++steps_;
  particle_steps_ += p_.count;
  awake_particle_steps_ += p_.count - sleeping_;
}

template <class Model>
double Stepper<Model>::kinetic_energy() const {
  double e = 0.0;
  for (int i = 0; i < p_.count; ++i)
    e += 0.5 * p_.mass[i] * p_.velocity.col(i).squaredNorm() +
         0.5 / p_.inv_inertia[i] * p_.angular_velocity.col(i).squaredNorm();
  return e;
}

template <class Model>
double Stepper<Model>::max_speed() const {
  double v2 = 0.0;
  for (int i = 0; i < p_.count; ++i) v2 = std::max(v2, p_.velocity.col(i).squaredNorm());
  return std::sqrt(v2);
}

template class Stepper<HertzHistory>;

}  // namespace packbed::dem
