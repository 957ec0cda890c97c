#include "packers/rigid/contact_solver.hpp"

#include <algorithm>
#include <cmath>

namespace packbed::rigid {

void ContactSolver::set_bodies(int count) {
  bodies_.assign(count + 1, Body{Vec3::Zero(), Vec3::Zero()});
  start_.resize(count + 1);
  changed_in_.assign(count + 1, -1);
}

void ContactSolver::set_body(int slot, const Vec3& v, const Vec3& w) {
  bodies_[slot] = Body{v, w};
}

// The static slot is shared by sweeps running at once: it is read, never written.
inline void ContactSolver::apply(const SolverContact& c, const Vec3& impulse, int sweep) {
  const Vec3 spin = c.n.cross(impulse);
  Body& a = bodies_[c.a];
  a.v += c.inv_mass_a * impulse;
  a.w -= c.spin_a * spin;
  changed_in_[c.a] = sweep;
  if (c.inv_mass_b > 0) {
    Body& b = bodies_[c.b];
    b.v -= c.inv_mass_b * impulse;
    b.w -= c.spin_b * spin;
    changed_in_[c.b] = sweep;
  }
}

// One pass: per contact the normal impulse that reaches the target normal velocity (never
// pulling), then the tangential one that stops the slip, within mu times the normal one. A normal
// impulse does not change the tangential velocity of sphere surfaces, so both come from one
// evaluation of the contact velocity and are applied together.
// A row that was open at its last visit, neither of whose spheres has changed since, would stay
// open again: it is passed over (the rain in flight, whose speculative rows rarely close). A change
// in the sweep of the visit may have come after it, so only changes in earlier sweeps count as seen.
bool ContactSolver::sweep(std::size_t begin, std::size_t end, double tolerance2, int sweep_index) {
  bool converged = true;
  for (std::size_t k = begin; k < end; ++k) {
    SolverContact& c = contacts_[k];
    const bool open = c.lambda_n == 0 && c.lambda_t.isZero(0);
    if (open && changed_in_[c.a] < c.evaluated_in && changed_in_[c.b] < c.evaluated_in) continue;
    c.evaluated_in = sweep_index;
    const Body& a = bodies_[c.a];
    const Body& b = bodies_[c.b];
    const Vec3 u = a.v - c.lever_a * a.w.cross(c.n) - b.v - c.lever_b * b.w.cross(c.n);
    const double un = u.dot(c.n);
    const double lambda_n = std::max(0.0, c.lambda_n + c.mass_n * (c.target - un));
    // An open row that stays open (about half the rows of a pour: speculative contacts that never
    // close) has no friction to carry either: nothing to apply.
    if (lambda_n == 0 && open) continue;
    Vec3 lambda_t = c.lambda_t - c.mass_t * (u - un * c.n);
    const double limit = c.mu * lambda_n, norm2 = lambda_t.squaredNorm();
    if (norm2 > limit * limit) lambda_t *= limit / std::sqrt(norm2);
    const double dn = lambda_n - c.lambda_n;
    const Vec3 dt_impulse = lambda_t - c.lambda_t;
    apply(c, dn * c.n + dt_impulse, sweep_index);
    c.lambda_n = lambda_n;
    c.lambda_t = lambda_t;
    if (dn * dn > tolerance2 || dt_impulse.squaredNorm() > tolerance2) converged = false;
  }
  return converged;
}

void ContactSolver::warm_start(std::size_t begin, std::size_t end) {
  for (std::size_t k = begin; k < end; ++k) {
    SolverContact& c = contacts_[k];
    c.evaluated_in = -1;
    if (c.lambda_n > 0) apply(c, c.lambda_n * c.n + c.lambda_t, 0);
  }
}

int ContactSolver::solve(const SweepGroups& groups, int max_sweeps, double tolerance, int threads,
                         bool& all_converged) {
  start_ = bodies_;
  all_converged = true;
  if (contacts_.empty()) return 0;
  const double tolerance2 = tolerance * tolerance;
  threads = contacts_.size() >= 1024 ? std::max(1, threads) : 1;
  int sweeps = 0;
  bool done = false;
  std::vector<char> converged(groups.groups());
  const std::vector<std::int32_t>& row_start = groups.row_start;
  // The threads stay in one parallel region for the warm start and all sweeps. (Each body gets its
  // starting impulses in row order, as on one thread: its rows lie in one group of each phase.)
#pragma omp parallel num_threads(threads)
  {
    groups.for_each_in_phases([&](int g) { warm_start(row_start[g], row_start[g + 1]); });
    while (!done) {
      groups.for_each_in_phases(
          [&](int g) { converged[g] = sweep(row_start[g], row_start[g + 1], tolerance2, sweeps + 1); });
#pragma omp single
      {
        ++sweeps;
        all_converged = std::all_of(converged.begin(), converged.end(), [](char c) { return c != 0; });
        done = all_converged || sweeps >= max_sweeps;
      }
    }
  }
  return sweeps;
}

}  // namespace packbed::rigid
