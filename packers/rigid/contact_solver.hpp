#pragma once
// The projected Gauss–Seidel sweeps of one rigid step.
//
// The sweeps are where a pour spends its time (up to max_sweeps passes over every contact of the
// awake bed per step). The solver keeps its own compact copy: a row per contact with only what a
// sweep reads and writes, and the awake spheres' velocities in an order the caller chooses (so that
// neighbours lie near each other in memory). The world adds the solver's velocity change back.
// (Single precision was tried: 4 % faster per update, and momentum no longer conserved to 1e-12.)
//
// Rows are swept group by group, the groups of a phase at once on threads (sweep_groups.hpp).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "core/vec.hpp"
#include "packers/rigid/sweep_groups.hpp"

namespace packbed::rigid {

// One contact as the sweeps see it. The normal n points from b to a; u_n < 0 approaches.
struct SolverContact {
  std::int32_t a = 0, b = 0;  // body slots; an obstacle (wall, sleeping sphere) is the static slot
  std::int32_t evaluated_in = -1;  // the sweep that last visited it (-1: none yet)
  Vec3 n = Vec3::Zero();
  double lever_a = 0, lever_b = 0;        // centre to contact point
  double spin_a = 0, spin_b = 0;          // spin change per unit of n × impulse: w l / (0.4 r²)
  double inv_mass_a = 0, inv_mass_b = 0;  // 0 for the static slot
  double mass_n = 0, mass_t = 0;          // normal and tangential effective masses
  double mu = 0;
  double target = 0;  // normal velocity after the step, at least
  double lambda_n = 0;  // accumulated impulses; on entry the warm start
  Vec3 lambda_t = Vec3::Zero();
};

class ContactSolver {
 public:
  // Bodies 0..count-1 are movable, slot `count` is the static one (zero velocity, never written).
  void set_bodies(int count);
  void set_body(int slot, const Vec3& v, const Vec3& w);
  int static_slot() const { return static_cast<int>(bodies_.size()) - 1; }
  // The change the sweeps made to a body's velocity and spin.
  Vec3 velocity_change(int slot) const { return (bodies_[slot].v - start_[slot].v); }
  Vec3 spin_change(int slot) const { return (bodies_[slot].w - start_[slot].w); }

  std::vector<SolverContact>& contacts() { return contacts_; }

  // Applies the rows' starting impulses, then sweeps until no impulse changed by more than
  // `tolerance` in a whole sweep, or max_sweeps, in the order of `groups`. Returns the sweeps run.
  int solve(const SweepGroups& groups, int max_sweeps, double tolerance, int threads, bool& converged);

 private:
  void apply(const SolverContact& c, const Vec3& impulse, int sweep);
  // Rows begin..end: their starting impulses applied, none visited yet.
  void warm_start(std::size_t begin, std::size_t end);
  bool sweep(std::size_t begin, std::size_t end, double tolerance2, int sweep_index);

  struct Body {
    Vec3 v, w;  // velocity and spin, side by side: one read per body
  };
  std::vector<Body> bodies_, start_;  // now, and before the sweeps
  std::vector<SolverContact> contacts_;
  std::vector<std::int32_t> changed_in_;  // per body: the sweep that last changed it (0: the warm start)
};

}  // namespace packbed::rigid
