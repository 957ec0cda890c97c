#pragma once
// Verlet neighbour lists of the rigid world: a slow sphere finds its contacts among the dozen
// spheres of its list instead of scanning the eighty or so of the cell grid round it, every step.
//
// A build keeps every sphere's position as its origin and gives every awake sphere a the spheres b
// whose origins lie within r_a + r_b + skin. A sphere is within the skin while
//   |x - origin| + speed bound x dt + slop <= skin / 2,
// so two spheres within the skin that are not listed together are still more than
// r_a + r_b + (v_a + v_b) dt + slop apart: they cannot touch, nor wake each other, in this step.
// A sphere added since the build has no origin and is never within the skin.
//
// An awake sphere that has a list and is within the skin walks its list for its partners within the
// skin and scans a small grid of the spheres outside it (awake or asleep); any other awake sphere
// scans the whole cell grid. Both see the same partners, so with each sphere's contacts in order of
// partner the contacts do not depend on when the lists were built, nor on whether there are lists.
#include <cstdint>
#include <vector>

#include "core/vec.hpp"

namespace packbed::rigid {

class NeighbourLists {
 public:
  double skin() const { return skin_; }
  bool built() const { return built_; }

  // A new sphere: no origin, no list.
  void add_sphere();

  // Starts a build with this skin [m]: every sphere's origin is its position now, no sphere has a
  // list, none is a sleeper outside the skin; then add_list for each awake sphere.
  void begin_build(const std::vector<Vec3>& x, double skin);
  // Sphere a's list: the ids [begin, end).
  void add_list(std::int32_t a, const std::int32_t* begin, const std::int32_t* end);

  // Whether sphere i at x, moving no faster than `speed`, is within the skin for a step of dt;
  // recorded for within() until the next call for i.
  bool update_within(std::int32_t i, const Vec3& x, double speed, double dt, double slop) {
    // Spheres are only ever appended, so those added since the build have no origin.
    const bool in = static_cast<std::size_t>(i) < origin_.size() &&
                    (x - origin_[i]).norm() + speed * dt + slop <= 0.5 * skin_;
    within_[i] = in ? 1 : 0;
    return in;
  }
  bool within(std::int32_t i) const { return within_[i] != 0; }
  // An awake sphere that walks its list (else it scans the cell grid).
  bool walks_list(std::int32_t i) const { return listed_[i] && within_[i]; }

  template <class F>
  void for_each_listed(std::int32_t a, F&& f) const {
    for (std::int32_t k = list_begin_[a]; k < list_end_[a]; ++k) f(ids_[k]);
  }

  // A sphere that fell asleep outside the skin (it stays outside until the next build).
  void add_sleeper_outside(std::int32_t i) {
    if (sleeper_outside_[i]) return;
    sleeper_outside_[i] = 1;
    sleepers_outside_.push_back(i);
  }
  // The sleepers outside the skin, less those that have woken since.
  const std::vector<std::int32_t>& sleepers_outside(const std::vector<char>& awake);

 private:
  double skin_ = 0.0;
  bool built_ = false;
  std::vector<Vec3> origin_;  // of the spheres present at the build
  std::vector<char> listed_, within_, sleeper_outside_;
  std::vector<std::int32_t> list_begin_, list_end_, ids_;
  std::vector<std::int32_t> sleepers_outside_;
};

}  // namespace packbed::rigid
