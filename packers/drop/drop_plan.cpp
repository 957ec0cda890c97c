#include "packers/drop/drop_plan.hpp"

#include "core/input_error.hpp"
#include "core/value_checks.hpp"

namespace packbed {

void resolve_drop(Scene& s) {
  const DropParameters& drop = s.drop;
  require_positive("drop.tolerance", drop.tolerance, "");
  if (drop.max_events_per_sphere < 1) throw InputError("drop.max_events_per_sphere", "must be at least 1");
  if (drop.max_redrops < 0) throw InputError("drop.max_redrops", "must not be negative");
  if (drop.release_height_given)
    s.warnings.push_back({"drop.release_height has no effect: a drop sphere starts just above whatever it can meet "
                          "(without inertia the starting height does not change the packing)",
                          {"drop"}});
}

}  // namespace packbed
