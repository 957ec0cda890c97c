#include "packers/rigid/rigid_plan.hpp"

#include "core/input_error.hpp"
#include "core/value_checks.hpp"

namespace packbed {

void check_rigid_parameters(const Scene& s) {
  const RigidParameters& rigid = s.rigid;
  require_non_negative("rigid.dt", rigid.dt, " s");
  require_positive("rigid.step_fraction", rigid.step_fraction, "");
  if (rigid.step_fraction > 0.5)
    throw InputError("rigid.step_fraction", "must be at most 0.5 (a sphere may move half its radius per step)");
  if (rigid.max_sweeps < 1) throw InputError("rigid.max_sweeps", "must be at least 1");
  require_non_negative("rigid.sweeps_per_layer", rigid.sweeps_per_layer, "");
  require_positive("rigid.sweep_tolerance", rigid.sweep_tolerance, "");
  require_non_negative("rigid.sleep_speed", rigid.sleep_speed, " m/s");
  require_non_negative("rigid.sleep_time", rigid.sleep_time, " s");
  require_non_negative("rigid.wake_speed", rigid.wake_speed, " m/s");
  require_positive("rigid.max_time", rigid.max_time, " s");
  if (!(rigid.settle_awake_fraction >= 0 && rigid.settle_awake_fraction < 1))
    throw InputError("rigid.settle_awake_fraction", "must be in [0, 1)");
}

}  // namespace packbed
