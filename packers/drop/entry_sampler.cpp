#include "packers/drop/entry_sampler.hpp"

#include <variant>

#include "geometry/wall.hpp"

namespace packbed::drop {

bool EntrySampler::deflect_off_walls(double r, double& x, double& y) const {
  const WallSet& walls = bed_.walls();
  // Walls are met just below the container top: walls lower than the bed were buried long ago and
  // the sphere lands on the bed above them.
  const double z = walls.height - r;
  for (int pass = 0; pass < 8; ++pass) {
    bool moved = false;
    for (const Wall& w : walls.walls) {
      if (std::holds_alternative<Floor>(w)) continue;
      const WallPoint p = closest_point(w, Vec3(x, y, z));
      if (p.distance >= r) continue;
      const double push = r - p.distance + 1e-3 * r;  // a hair clear: no grazing wall contact on the way down
      x += push * p.normal.x();
      y += push * p.normal.y();
      moved = true;
    }
    if (!moved) return true;
  }
  return false;  // squeezed between walls that leave it no room (a narrow wedge): draw again
}

bool EntrySampler::draw(double r, Rng& rng, double& x, double& y) {
  const double reach = R_ - r;
  if (reach <= 0) return false;
  auto& scan = scanned_[r];
  if (!scan.done) {
    for (int attempt = 0; attempt < 2000; ++attempt) {
      rng.in_disk(R_, x, y);
      if (deflect_off_walls(r, x, y) && x * x + y * y <= reach * reach && bed_.admissible_entry(x, y, r))
        return true;
    }
    // Rare: list the admissible points of a fine lattice once (walls only: the bed is not yet
    // known to block them), then draw from them with a random offset.
    const double h = r / 4;
    for (double py = -reach; py <= reach; py += h)
      for (double px = -reach; px <= reach; px += h)
        if (px * px + py * py <= reach * reach && bed_.admissible_entry(px, py, r))
          scan.points.emplace_back(px, py);
    scan.done = true;
  }
  if (scan.points.empty()) return false;
  for (int attempt = 0; attempt < 200; ++attempt) {
    const auto& p = scan.points[rng.below(scan.points.size())];
    x = p.first + (rng.uniform() - 0.5) * r / 4;
    y = p.second + (rng.uniform() - 0.5) * r / 4;
    if (x * x + y * y <= reach * reach && bed_.admissible_entry(x, y, r)) return true;
  }
  const auto& p = scan.points[rng.below(scan.points.size())];
  x = p.first;
  y = p.second;
  return bed_.admissible_entry(x, y, r);
}

}  // namespace packbed::drop
