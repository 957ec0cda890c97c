#pragma once
// Where each sphere enters the container. Positions are drawn uniformly over the whole
// cross-section, as a rain falls, and a sphere whose centre would come down within its radius of a
// wall top is deflected off that wall into the free space on its own side. The flux into each cell
// between walls is then proportional to the cell's geometric area, as in a real pour; drawing only
// among admissible centres instead would starve narrow cells (their admissible area is a smaller
// share of the whole), so they would fill more slowly than the rest of the bed.
#include <map>
#include <utility>
#include <vector>

#include "core/rng.hpp"
#include "packers/drop/deposition.hpp"

namespace packbed::drop {

class EntrySampler {
 public:
  EntrySampler(const Deposition& bed, double container_radius) : bed_(bed), R_(container_radius) {}

  // An admissible entry (x, y) for a sphere of radius r; false when the scene has none anywhere.
  bool draw(double r, Rng& rng, double& x, double& y);

 private:
  bool deflect_off_walls(double r, double& x, double& y) const;

  struct Scan {
    bool done = false;
    std::vector<std::pair<double, double>> points;
  };
  const Deposition& bed_;
  double R_;
  std::map<double, Scan> scanned_;
};

}  // namespace packbed::drop
