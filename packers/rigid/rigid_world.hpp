#pragma once
// Rigid spheres under gravity by non-smooth contact dynamics (Moreau–Jean time stepping with
// projected Gauss–Seidel on the contact impulses, the solver family of Bullet and Chrono NSC).
//
// A step of dt: gravity changes the velocities of the awake spheres; every pair and sphere–wall
// contact that can close within the step becomes a unilateral constraint; Gauss–Seidel sweeps find
// impulses with P_n >= 0, |P_t| <= mu P_n (Coulomb, sticking or sliding against the slip), and a
// normal velocity after the step that does not close the gap further than it is open ("speculative"
// contacts: no sphere tunnels, whatever dt); impacts faster than the bounce threshold then get the
// Newton restitution u_n+ = -e u_n-. Contacts are swept in slabs that share no movable sphere,
// several at once, then those across slabs.
// An overlap left by sweeps that did not converge is pushed out through the same velocities: its
// contact aims at a separating speed that closes a fraction of it per step (Baumgarte), so
// positions move only with the velocities. Nothing is a spring, so dt is limited by how far a
// sphere moves per step, not by a stiffness.
//
// Spheres that stay in place for sleep_time are put to sleep: they become immovable obstacles and cost
// nothing until an awake sphere moving faster than wake_speed touches them, or a sphere they rest
// on starts to move. The deep bed of a pour is asleep, only the surface layer and the rain work.
//
// Conventions: a contact's normal points from its second body (sphere b or a wall) to sphere a;
// u_n < 0 approaches. Sphere inertia 0.4 m r². Deterministic: every loop runs in index order.
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/vec.hpp"
#include "geometry/wall_set.hpp"
#include "packers/rigid/contact_solver.hpp"
#include "packers/rigid/grouped_projection.hpp"
#include "packers/rigid/neighbour_lists.hpp"
#include "packers/rigid/sphere_bins.hpp"

namespace packbed::rigid {

struct WorldSettings {
  double dt = 1e-4;                   // [s] the step; with adaptive steps the shortest one
  // Adaptive steps: each step is as long as lets all but a thousandth of the awake centres move
  // step_distance (rigid_world.cpp, step_length), within
  // [dt, dt_max] (dt_max <= dt: every step dt). The bounce threshold's default, 4 g dt, is at least
  // twice the approach speed a resting contact gains in a step, g dt_max, as long as dt_max <= 2 dt.
  double dt_max = 0.0;                // [s]
  double step_distance = 0.0;         // [m]
  Vec3 gravity = Vec3(0, 0, -9.81);   // [m/s²]; tilt it to model an incline
  int max_sweeps = 20;                // Gauss–Seidel sweeps per step, at most (in a shallow awake bed)
  // A step whose deepest cluster of awake load-bearing spheres spans L layers of layer_height gets
  // up to sweeps_per_layer x L sweeps when that is more than max_sweeps (0: max_sweeps always).
  double sweeps_per_layer = 0.0;
  double layer_height = 0.0;          // [m] a layer of the bed: the mean diameter
  // Sweeps stop once no impulse changed by more than this fraction of the lightest sphere's weight
  // impulse m g dt in a whole sweep.
  double sweep_tolerance = 1e-2;
  double friction_pp = 0.19, friction_pw = 0.19;        // Coulomb mu
  double restitution_pp = 0.93, restitution_pw = 0.93;  // Newton e
  // Impacts approaching slower than this are perfectly inelastic [m/s]: a resting contact gains
  // g·dt of approach speed every step, which must not bounce.
  double bounce_threshold = 0.0;
  // A contact overlapping by more than overlap_slop_rel x the smaller radius aims at a separating
  // normal velocity of overlap_recovery x (overlap - slop) / dt. Moving positions without their
  // velocities instead left deep awake beds creeping and unsettled (bench/README.md).
  double overlap_recovery = 0.2;
  double overlap_slop_rel = 1e-3;
  bool sleeping = true;
  // A sphere whose centre stays within sleep_speed x sleep_time of one place for sleep_time, while
  // it carries a load-bearing contact, falls asleep.
  double sleep_speed = 1e-3;  // [m/s]
  double sleep_time = 0.02;   // [s]
  double wake_speed = 0.01;   // [m/s] an awake sphere this fast wakes the sleeping spheres it touches
  // Threads for contact finding and the sweeps; the result does not depend on the count.
  int threads = 1;
  // Verlet neighbour lists for contact finding (neighbour_lists.hpp); the contacts, and so the
  // packing, are the same without them.
  bool neighbour_lists = true;
  double list_skin = 0.0;  // [m] 0: half the largest radius
};

// Counters a caller reports.
struct WorldCounters {
  std::int64_t steps = 0;
  std::int64_t sweeps = 0;           // Gauss–Seidel sweeps over all steps
  std::int64_t unconverged_steps = 0;  // steps that used their sweep limit without meeting the tolerance
  int largest_sweep_limit = 0;       // the largest sweep limit a step got
  std::int64_t contact_steps = 0;    // contacts summed over steps
  std::int64_t contact_solves = 0;   // contact updates in the sweeps, summed over steps
  std::int64_t awake_sphere_steps = 0;
  std::int64_t wakes = 0, sleeps = 0;
  std::int64_t projections = 0;      // pushes of the final overlap removal
  std::int64_t list_builds = 0;      // neighbour list builds
  std::int64_t final_sweeps = 0;     // sweeps of the final overlap removal, over its rounds
  std::int64_t list_walks = 0;       // awake spheres that walked their list, summed over steps
  double longest_dt = 0.0;           // [s]
};

class World {
 public:
  World(WallSet walls, const WorldSettings& settings);

  // Adds an awake sphere (no spin); returns its index.
  int add(const Vec3& x, const Vec3& v, double radius, double density);

  // One step, of step_length().
  void step();

  // Removes overlaps left at the end (every sphere movable again): Gauss–Seidel projections until
  // the largest overlap is below tolerance_rel × own radius or max_sweeps. Returns the largest
  // overlap / radius left.
  double remove_overlaps(double tolerance_rel, int max_sweeps);

  int size() const { return static_cast<int>(x_.size()); }
  int awake_count() const { return awake_count_; }
  bool awake(int i) const { return awake_[i] != 0; }
  const Vec3& position(int i) const { return x_[i]; }
  const Vec3& velocity(int i) const { return v_[i]; }
  const Vec3& angular_velocity(int i) const { return w_[i]; }
  double radius(int i) const { return r_[i]; }
  void set_angular_velocity(int i, const Vec3& w) { w_[i] = w; }
  double time() const { return time_; }
  double last_dt() const { return dt_; }  // the last step's length [s]
  const WorldSettings& settings() const { return settings_; }
  const WorldCounters& counters() const { return counters_; }
  const WallSet& walls() const { return walls_; }

  double kinetic_energy() const;  // translational + rotational, all spheres [J]
  double max_speed() const;       // largest centre speed of an awake sphere [m/s]
  // Awake spheres faster than `speed` that have been awake for less than `long_awake` [s], and
  // spheres awake for longer (rattlers and rollers, whatever their speed).
  struct Motion {
    int fast = 0, long_awake = 0;
  };
  Motion motion(double speed, double long_awake) const;
  // Largest overlap / own radius over every sphere pair and wall (brute force over the cell grid).
  double max_overlap_rel() const;

 private:
  // A contact as the world sees it; the solver's row (effective masses, spins) is made from it in
  // load_solver.
  struct Contact {
    Vec3 n = Vec3::Zero();    // from b to a
    // Lever arms from the centres to the contact point, l_a + l_b = |x_a - x_b| (the point halfway
    // across the gap), so a pair's impulses conserve angular momentum exactly.
    double lever_a = 0.0, lever_b = 0.0;
    double mu = 0.0;
    double target = 0.0;    // normal velocity the solve aims at (at least)
    double lambda_n = 0.0;  // accumulated impulses this step
    Vec3 lambda_t = Vec3::Zero();
    std::int32_t a = 0;
    std::int32_t b = 0;     // sphere index, or -1 - wall index
    bool impact = false;    // bounces this step (target from the restitution)
    double gap = 0.0;       // at the start of the step
  };
  // The inverse mass b brings to a contact: 0 for a wall or a sleeping sphere (an obstacle).
  double contact_inverse_mass(std::int32_t b) const { return b >= 0 && awake_[b] ? inv_mass_[b] : 0.0; }

  void refresh_bins();
  void rebuild_moving();
  // Which awake spheres are within the neighbour lists' skin this step, the lists built again when
  // too many slow spheres are outside it, and the grid of the spheres outside.
  void prepare_lists();
  void build_lists();
  // The largest speed an awake sphere's surface reaches this step: the wake test's speed before
  // gravity, the contacts' after.
  double speed_bound(std::int32_t i) const;
  // The wake test; it fills the grid of the spheres asleep since the resting list was built, which
  // only it reads.
  void wake_touched();
  // This step's length: settings.dt, or with adaptive steps what lets all but a thousandth of the
  // awake spheres move no more than step_distance.
  double step_length();
  // This step's contacts; `alongside` runs on one thread while the others start on them (work
  // that reads what the search reads and writes nothing it reads).
  void find_contacts(const std::function<void()>& alongside = {});
  void warm_start();
  static constexpr int kGroups = 4;  // slabs of contacts swept at once
  // The contacts' sweep groups and order (order_, groups_) and the awake spheres' solver slots.
  void group_contacts();
  void load_solver();
  // Threads for a loop of `count` independent iterations: one for a short loop.
  int loop_threads(std::int64_t count) const;
  // The sweep limit of this step: max_sweeps, or sweeps_per_layer per layer of the deepest cluster
  // of awake load-bearing spheres.
  int sweep_limit();
  void store_solver();
  // u = relative velocity of a's surface point.
  Vec3 sphere_contact_velocity(const Contact& c) const;
  // One sweep of mass-weighted pushes (overlap_push.hpp) over the contacts; returns whether it
  // moved a sphere.
  bool project_sweep(double tolerance);
  // Sweeps of the same pushes at the end of the pour, every sphere movable, on threads
  // (grouped_projection.hpp), until one moves nothing or `sweeps`; returns the sweeps run.
  int project_overlaps_in_groups(int sweeps, double tolerance);
  // The final projection's sweeps for a bed project_overlaps_in_groups leaves above the tolerance:
  // the contacts bottom-up, each moving only its upper sphere, then one project_sweep; returns the
  // sweeps run.
  int project_upward(int sweeps, double tolerance);
  void update_sleep();
  void set_awake(int i, bool awake);
  // f(id, squared distance) for the spheres (awake or asleep) within reach of x.
  template <class F>
  void for_each_near(const Vec3& x, double reach, F&& f) const;
  // visit(entry) for the resting list's entries near x whose spheres still sleep.
  template <class V>
  void for_each_still_resting(const Vec3& x, double reach, V&& visit) const;
  // The same for awake sphere a at its position, from its neighbour list when it walks one: every
  // sphere within reach whose pair with a can touch within the step (see neighbour_lists.hpp), and
  // perhaps others.
  template <class F>
  void for_each_candidate(std::int32_t a, double reach, F&& f) const;
  // The same, for the wake test, which wants only the sleeping spheres: a sphere that scans the
  // grid skips the awake ones (the rain's neighbours in flight).
  template <class F>
  void for_each_sleeping_candidate(std::int32_t a, double reach, F&& f) const;
  template <class T, class F>
  void for_awake_in_parallel(F&& f, std::vector<T>& out, const std::function<void()>& alongside = {});
  // Largest centre distance at which an awake sphere of radius r and speed v can touch anything
  // within the step (v_max: fastest awake sphere).
  double reach(double r, double v, double v_max) const;

  WallSet walls_;
  WorldSettings settings_;
  std::vector<Vec3> x_;
  std::vector<Vec3> v_, w_;
  std::vector<double> r_, inv_mass_;  // inv_mass_ of the sphere itself, asleep or not
  std::vector<char> awake_;
  std::vector<std::int32_t> awake_ids_;  // ascending
  std::vector<double> still_time_;
  std::vector<double> awake_since_;  // time each awake sphere was added or last woken
  std::vector<Vec3> anchor_;  // where each awake sphere's current still window began
  int awake_count_ = 0;
  double r_max_ = 0.0, min_weight_ = 0.0;  // the largest radius, the lightest sphere's weight [N]
  double dt_ = 0.0;  // this step's length
  double v_max_ = 0.0;  // fastest awake sphere after gravity, this step
  double time_ = 0.0;
  // A pair (or sphere and wall) whose gap is below the distance both can close in the step plus
  // this fraction of the smaller radius is a contact: kSlopRel in the pour, more in remove_overlaps.
  double contact_margin_rel_;

  // Contact finding: spheres asleep at the last rebuild are in the resting list (in_resting_), the
  // others in the moving list. Spheres fallen asleep since wait in pending_ until the next rebuild.
  SphereBins bins_;
  double bins_r_max_ = 0.0;
  std::vector<char> in_resting_, pending_flag_;
  std::vector<std::int32_t> pending_, moving_ids_, new_sleeper_ids_;  // new_sleeper_ids_: pending_ still asleep
  int resting_count_ = 0, resting_stale_ = 0;  // resting spheres at the rebuild, and woken since
  NeighbourLists lists_;
  bool lists_on_ = false;  // this step's contacts come from the lists
  std::vector<std::int32_t> outside_ids_;

  std::vector<Contact> contacts_;  // grouped by a, ascending
  std::vector<Contact> prev_;  // last step's contacts, for warm starting
  // The sweeps run in the solver on a copy: the awake spheres slab by slab, in cell order within a
  // slab (neighbours near in memory), and the contacts by sweep group (see load_solver).
  ContactSolver solver_;
  std::vector<std::int32_t> order_;  // solver row p is contacts_[order_[p]]
  SweepGroups groups_;
  std::vector<std::int32_t> solver_slot_;  // per sphere, while awake
  std::vector<std::int32_t> contact_begin_, contact_end_;  // per awake sphere: its run in contacts_
  // load_solver's working space, kept between steps so that a step allocates nothing.
  struct SolverOrderScratch {
    std::vector<double> contact_x;            // x of each contact's sphere a, for the slab cuts
    std::vector<double> speed2;               // step_length's squared speeds of the awake spheres
    std::vector<std::int32_t> sphere_of_slot;
    std::vector<int> key;                     // per contact: group and rank in its sphere's run
    std::vector<std::int32_t> key_next;       // blocked_counting_sort's shares, per block and key
    std::vector<std::int32_t> key_start;      // each key's first position in the last sort
    // sweep_limit's load-bearing contacts and clusters (per sphere; only the awake load-bearing
    // ones are set in a step).
    std::vector<std::array<std::int32_t, 2>> bearing;
    std::vector<std::int32_t> cluster_parent, cluster_rank;
    std::vector<double> cluster_z_low, cluster_z_high;  // per cluster root
  } scratch_;
  // for_awake_in_parallel's per-block outputs, one set per output type, kept between steps.
  std::vector<std::vector<Contact>> contact_blocks_;
  std::vector<std::vector<std::int32_t>> id_blocks_;
  std::vector<std::vector<Contact>>& block_outputs(Contact*) { return contact_blocks_; }
  std::vector<std::vector<std::int32_t>>& block_outputs(std::int32_t*) { return id_blocks_; }
  GroupedProjection final_projection_;  // its working copy, kept between rounds
  std::vector<char> supported_;
  WorldCounters counters_;
};

}  // namespace packbed::rigid
