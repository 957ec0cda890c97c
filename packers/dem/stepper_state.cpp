// Checkpoint state of the DEM stepper (stepper.hpp, write_state / read_state). Block bounds and
// reactions are not saved: the first is rebuilt from the lists and the second is rewritten by every
// force evaluation before it is read, and neither changes the results.
#include <type_traits>

#include "packers/dem/stepper.hpp"

namespace packbed::dem {
namespace {

constexpr const char* kTag = "packbed dem stepper state v2";

void write_rows(StateWriter& out, const CompressedRows& rows) {
  out.values(rows.offsets);
  out.values(rows.partners);
}

CompressedRows read_rows(StateReader& in) {
  CompressedRows rows;
  rows.offsets = in.values<std::int32_t>();
  rows.partners = in.values<std::int32_t>();
  if (rows.offsets.empty() || rows.offsets.back() != static_cast<std::int32_t>(rows.partners.size()))
    throw StateFileError("the state file's contact lists are inconsistent");
  return rows;
}

// Contact histories are 3-vectors (the tangential spring): stored as the columns of a 3 x n array.
void write_history(StateWriter& out, const std::vector<Vec3>& history) {
  out.columns(Eigen::Map<const Eigen::Matrix3Xd>(history.empty() ? nullptr : history.data()->data(), 3,
                                                 static_cast<Eigen::Index>(history.size())),
              static_cast<Eigen::Index>(history.size()));
}

std::vector<Vec3> read_history(StateReader& in, std::size_t expected) {
  Eigen::Matrix3Xd columns(3, static_cast<Eigen::Index>(expected));
  if (static_cast<std::size_t>(in.columns(columns)) != expected)
    throw StateFileError("the state file's contact history does not match its lists");
  std::vector<Vec3> history(expected);
  for (std::size_t k = 0; k < expected; ++k) history[k] = columns.col(static_cast<Eigen::Index>(k));
  return history;
}

}  // namespace

template <class Model>
void Stepper<Model>::write_state(StateWriter& out) const {
  static_assert(std::is_same<History, Vec3>::value, "checkpoints store 3-vector contact histories");
  out.text(kTag);
  const int n = p_.count;
  out.value(n);
  out.value(p_.capacity());
  for (const Eigen::Matrix3Xd* a : {&p_.position, &p_.velocity, &p_.angular_velocity, &p_.force, &p_.torque,
                                    &reference_position_})
    out.columns(*a, n);
  for (const Eigen::VectorXd* a : {&p_.radius, &p_.mass, &p_.inv_mass, &p_.inv_inertia}) out.columns(a->transpose(), n);
  out.values(id_);
  out.values(asleep_);
  out.values(still_steps_);
  for (const CompressedRows* rows : {&pairs_, &wall_rows_, &incoming_}) write_rows(out, *rows);
  write_history(out, pair_history_);
  write_history(out, wall_history_);
  out.value(needs_rebuild_);
  out.value(forces_valid_);
  out.value(max_displacement2_);
  out.value(time_);
  out.value(steps_);
  out.value(particle_steps_);
  out.value(rebuilds_);
  out.value(current_max_overlap_rel_);
  out.value(max_overlap_rel_);
  out.value(capped_contacts_);
  out.value(speed_limited_);
  out.value(touching_pairs_);
  out.value(touching_walls_);
  out.value(largest_team_);
  out.value(sleeping_);
  out.value(awake_particle_steps_);
  out.value(sleeps_);
  out.value(wakes_);
}

template <class Model>
void Stepper<Model>::read_state(StateReader& in) {
  in.expect(kTag);
  const int n = in.value<int>();
  if (in.value<int>() != p_.capacity() || n < 0 || n > p_.capacity())
    throw StateFileError("the state file is of a pool of another size");
  for (Eigen::Matrix3Xd* a : {&p_.position, &p_.velocity, &p_.angular_velocity, &p_.force, &p_.torque,
                              &reference_position_})
    if (in.columns(*a) != n) throw StateFileError("the state file's sphere arrays differ in length");
  for (Eigen::VectorXd* a : {&p_.radius, &p_.mass, &p_.inv_mass, &p_.inv_inertia}) {
    Eigen::Matrix<double, 1, Eigen::Dynamic> row(1, p_.capacity());
    if (in.columns(row) != n) throw StateFileError("the state file's sphere arrays differ in length");
    a->head(n) = row.head(n).transpose();
  }
  p_.count = n;
  id_ = in.values<std::int32_t>();
  asleep_ = in.values<std::uint8_t>();
  still_steps_ = in.values<std::int32_t>();
  wake_.assign(id_.size(), 0);  // flags live within one step only
  pairs_ = read_rows(in);
  wall_rows_ = read_rows(in);
  incoming_ = read_rows(in);
  if (static_cast<int>(id_.size()) != n || asleep_.size() != id_.size() || still_steps_.size() != id_.size() || pairs_.rows() > n || wall_rows_.rows() > n)
    throw StateFileError("the state file's lists do not match its spheres");
  pair_history_ = read_history(in, pairs_.partners.size());
  wall_history_ = read_history(in, wall_rows_.partners.size());
  needs_rebuild_ = in.value<bool>();
  forces_valid_ = in.value<bool>();
  max_displacement2_ = in.value<double>();
  time_ = in.value<double>();
  steps_ = in.value<std::int64_t>();
  particle_steps_ = in.value<std::int64_t>();
  rebuilds_ = in.value<std::int64_t>();
  current_max_overlap_rel_ = in.value<double>();
  max_overlap_rel_ = in.value<double>();
  capped_contacts_ = in.value<std::int64_t>();
  speed_limited_ = in.value<std::int64_t>();
  touching_pairs_ = in.value<int>();
  touching_walls_ = in.value<int>();
  largest_team_ = in.value<int>();
  sleeping_ = in.value<int>();
  awake_particle_steps_ = in.value<std::int64_t>();
  sleeps_ = in.value<std::int64_t>();
  wakes_ = in.value<std::int64_t>();
  reaction_.assign(pairs_.partners.size(), Reaction{Vec3::Zero(), Vec3::Zero()});
  balance_blocks();
}

template void Stepper<HertzHistory>::write_state(StateWriter&) const;
template void Stepper<HertzHistory>::read_state(StateReader&);

}  // namespace packbed::dem
