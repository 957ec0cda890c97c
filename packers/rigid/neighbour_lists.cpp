#include "packers/rigid/neighbour_lists.hpp"

#include <algorithm>

namespace packbed::rigid {

void NeighbourLists::add_sphere() {
  listed_.push_back(0);
  within_.push_back(0);
  sleeper_outside_.push_back(0);
  list_begin_.push_back(0);
  list_end_.push_back(0);
}

void NeighbourLists::begin_build(const std::vector<Vec3>& x, double skin) {
  built_ = true;
  skin_ = skin;
  origin_ = x;
  std::fill(listed_.begin(), listed_.end(), 0);
  std::fill(within_.begin(), within_.end(), 1);
  std::fill(list_begin_.begin(), list_begin_.end(), 0);
  std::fill(list_end_.begin(), list_end_.end(), 0);
  ids_.clear();
  for (std::int32_t i : sleepers_outside_) sleeper_outside_[i] = 0;
  sleepers_outside_.clear();
}

void NeighbourLists::add_list(std::int32_t a, const std::int32_t* begin, const std::int32_t* end) {
  listed_[a] = 1;
  list_begin_[a] = static_cast<std::int32_t>(ids_.size());
  ids_.insert(ids_.end(), begin, end);
  list_end_[a] = static_cast<std::int32_t>(ids_.size());
}

const std::vector<std::int32_t>& NeighbourLists::sleepers_outside(const std::vector<char>& awake) {
  const auto woken = [&](std::int32_t i) {
    if (!awake[i]) return false;
    sleeper_outside_[i] = 0;
    return true;
  };
  sleepers_outside_.erase(std::remove_if(sleepers_outside_.begin(), sleepers_outside_.end(), woken),
                          sleepers_outside_.end());
  return sleepers_outside_;
}

}  // namespace packbed::rigid
