#include "packers/pour/rain_slab.hpp"

#include <algorithm>

#include "core/input_error.hpp"
#include "core/number_text.hpp"
#include "core/size_distribution.hpp"

namespace packbed {

void place_rain_slab(Scene& s, const ScenePlan& plan) {
  DemParameters& d = s.dem;
  const double d_max = max_diameter(s.sizes), H = s.container.height;
  const bool auto_slab = d.insertion_z_min == 0 && d.insertion_z_max == 0;
  if (auto_slab && d.pouring == DemParameters::Pouring::cloud) {
    s.assumptions.push_back(
        {"dem cloud: every particle is inserted at once into a dilute slab from the floor up, "
         "sized by the packer for the pool (the run reports the slab)",
         {"dem", "rigid"}});
    return;
  }
  if (auto_slab) {
    const double bed = plan.expected_bed_height;
    d.insertion_z_min = bed + 5 * d_max;
    d.insertion_z_max = std::min(d.insertion_z_min + 10 * d_max, H - d_max / 2);
    if (d.insertion_z_max - d.insertion_z_min < 2 * d_max) {
      d.insertion_z_max = H - d_max / 2;
      d.insertion_z_min = std::max(d_max, d.insertion_z_max - 2 * d_max);
      s.warnings.push_back({"container.height " + number_text(H) + " m leaves little room above the expected bed (" +
                                number_text(bed) + " m) for pouring",
                            {"dem", "rigid"}});
    }
    s.assumptions.push_back({"dem insertion region z in [" + number_text(d.insertion_z_min) + ", " +
                                 number_text(d.insertion_z_max) + "] m, above the expected bed height " +
                                 number_text(bed) + " m",
                             {"dem", "rigid"}});
  }
  check_insertion_slab(s);
}

void check_insertion_slab(const Scene& s) {
  const DemParameters& d = s.dem;
  if (!(d.insertion_z_min < d.insertion_z_max))
    throw InputError("dem.insertion_z_max",
                     "must exceed dem.insertion_z_min (" + number_text(d.insertion_z_min) + " m)");
  if (d.insertion_z_max > s.container.height)
    throw InputError("dem.insertion_z_max", number_text(d.insertion_z_max) + " m is above the container top " +
                                                number_text(s.container.height) + " m");
}

}  // namespace packbed
