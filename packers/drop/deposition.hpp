#pragma once
// The bed of the drop-and-roll packer and the settling of one sphere in it: the event loop that
// moves a sphere from its release point through falls and rolls to rest. Internal to packers/drop
// (drop_pack is the public entry); the tests drive it directly to build the hard cases by hand.
#include <cstdint>
#include <vector>

#include "core/rng.hpp"
#include "core/scene.hpp"
#include "core/vec.hpp"
#include "geometry/cell_grid.hpp"
#include "geometry/wall_set.hpp"
#include "packers/drop/drop_packer.hpp"
#include "packers/drop/event_queue.hpp"

namespace packbed::drop {

// How a settle ended.
struct Placement {
  bool rested = false;   // false: the event bound was hit (the caller re-drops)
  Vec3 centre = Vec3::Zero();
  int events = 0;        // motion stages taken
  int supports = 0;      // active contacts at rest (1 for the floor or a flat top)
  bool on_flat = false;  // rests on the floor or a flat wall top
  int overlap_corrections = 0;  // post-move push-outs (a missed event; expected 0)
};

// A contact of the settling sphere and one motion stage of its centre (defined in deposition.cpp).
struct Contact;
struct MotionStage;

// drop_pack with the choice of event queue: the sorted-vector reference must give the same packing.
DropResult pack(const Scene& scene, const std::vector<double>& radii, const Progress& progress,
                bool reference_queue);

class Deposition {
 public:
  // r_max: largest radius that will be deposited; z_extent: expected bed height (sizes the grid).
  Deposition(WallSet walls, double r_max, double z_extent, const DropParameters& params,
             bool reference_queue = false);

  // Height at which a sphere of radius r released above (x, y) starts its fall: just above every
  // sphere and wall top that it could meet on the way down.
  double release_height(double x, double y, double r) const;

  // Whether (x, y) is an admissible entry for radius r: the sphere can go down there without
  // overlapping a wall (checked below the tops of full-height walls).
  bool admissible_entry(double x, double y, double r) const;

  // Follows a sphere of radius r released with its centre at `start` (free of overlaps) to rest.
  // Degenerate equilibria (exactly on top of a sphere, exactly above the line of two) are left in a
  // direction drawn from rng.
  Placement settle(const Vec3& start, double r, Rng& rng);

  // Adds a sphere at rest to the bed.
  void add(const Vec3& centre, double r);

  const std::vector<Vec3>& centres() const { return centres_; }
  const std::vector<double>& radii() const { return radii_; }
  const WallSet& walls() const { return walls_; }
  // Median over non-empty columns of the highest sphere top: the bed level for fill heights.
  double bed_level() const;

 private:
  struct Obstacle {
    bool is_wall = false;
    int id = -1;   // sphere index or wall index
    Vec3 q = Vec3::Zero();  // sphere centre
    double L = 0;  // offset radius R + r for spheres, r for walls
  };
  void gather(const Vec3& centre, double half, double r);
  bool covers(const Vec3& lo, const Vec3& hi) const;
  double gap(const Obstacle& o, const Vec3& c, double r) const;
  double near_gap(const Obstacle& o, const Vec3& c, double r, double tol) const;
  Contact classify(int obstacle, const Vec3& c, double r) const;
  void snap(const Obstacle& o, Vec3& c, double r) const;
  int push_out(Vec3& c, double r) const;
  void land(Vec3& c, double t, int hit_sphere, int hit_wall, double r);
  double fall_hit(const Vec3& c0, double r, int& obstacle_sphere, int& obstacle_wall) const;

  // The stages of settle(). fall: down the vertical ray to the first obstacle, landed on it.
  void fall(Vec3& c, double r);
  // The obstacles touching a sphere of radius r at c (into contacts and normals_; gaps_ of every
  // gathered obstacle), after pushing c out of any overlap; returns the push-outs made.
  int find_contacts(Vec3& c, double r, std::vector<Contact>& contacts);
  // A rest is accepted only without an overlap deeper than half the tolerance (gaps_ at the rest).
  bool overlap_free(double tol) const;
  // The earliest event along a rolling stage: a new contact or the stage's end.
  Event next_event(const MotionStage& stage, const Vec3& c, double r);

  WallSet walls_;
  double r_max_;
  DropParameters params_;
  CellGrid grid_;
  std::vector<Vec3> centres_;
  std::vector<double> radii_;
  // column tops: highest z + R of the spheres centred in each column of edge column_
  std::vector<double> column_top_;
  int columns_ = 1;
  double column_ = 1.0;

  // scratch of the current settle
  std::vector<Obstacle> local_;
  Vec3 gather_centre_ = Vec3::Zero();
  double gather_half_ = -1.0;
  double gather_r_ = 0.0;
  EventQueue queue_;
  // contact normals and gaps of the current position (members: no allocation per sphere)
  std::vector<Vec3> normals_;
  std::vector<double> gaps_;
  // the current stage's sample positions and velocities, and one obstacle's gap samples
  std::vector<Vec3> sample_x_, sample_v_;
  std::vector<double> g_at_, dg_at_;
};

}  // namespace packbed::drop
