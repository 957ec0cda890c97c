#include "app/calibration.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/input_error.hpp"
#include "core/number_text.hpp"

namespace packbed {
namespace {

std::string num(double v) { return number_text(v, 4); }

}  // namespace

CalibrationResult calibrate(const std::function<double(double)>& response, const CalibrationSearch& s,
                            const std::function<void(const CalibrationStep&)>& on_step) {
  if (!(s.lo < s.hi)) throw std::invalid_argument("calibrate: the bracket needs lo < hi");
  if (!(s.tolerance > 0)) throw std::invalid_argument("calibrate: the tolerance must be positive");
  if (s.max_evaluations < 2) throw std::invalid_argument("calibrate: at least the two bracket ends are evaluated");
  CalibrationResult result;
  auto evaluate = [&](double x) {
    const CalibrationStep step{x, response(x)};
    result.steps.push_back(step);
    if (on_step) on_step(step);
    if (!result.converged &&
        (result.steps.size() == 1 || std::abs(step.response - s.target) < std::abs(result.response - s.target))) {
      result.value = step.value;
      result.response = step.response;
    }
    if (std::abs(step.response - s.target) <= s.tolerance) {
      result.converged = true;
      result.value = step.value;
      result.response = step.response;
    }
    return step.response - s.target;
  };

  double a = s.lo, b = s.hi;
  double ga = evaluate(a);
  if (result.converged) return result;
  double gb = evaluate(b);
  if (result.converged) return result;
  if (ga * gb > 0) {
    const double r0 = ga + s.target, r1 = gb + s.target;
    throw InputError(s.target_key, num(s.target) + " is out of reach: " + s.parameter_name + " in [" + num(s.lo) +
                                       ", " + num(s.hi) + "] gives " + num(std::min(r0, r1)) + " to " +
                                       num(std::max(r0, r1)) + " (widen --bracket or change the target)");
  }
  // Illinois: the end kept twice in a row has its residual halved, so the estimates cannot stall on one
  // side. The new point is held at least 5 % of the bracket away from either end, and a step that
  // fails to halve the bracket twice running is replaced by bisection.
  int kept_side = 0, slow_steps = 0;
  while (static_cast<int>(result.steps.size()) < s.max_evaluations) {
    const double width = b - a;
    double x = (slow_steps >= 2 || ga == gb) ? 0.5 * (a + b) : (a * gb - b * ga) / (gb - ga);
    x = std::clamp(x, a + 0.05 * width, b - 0.05 * width);
    const double gx = evaluate(x);
    if (result.converged) return result;
    if ((gx > 0) == (ga > 0)) {
      a = x;
      ga = gx;
      if (kept_side == +1) gb *= 0.5;
      kept_side = +1;
    } else {
      b = x;
      gb = gx;
      if (kept_side == -1) ga *= 0.5;
      kept_side = -1;
    }
    slow_steps = (b - a) > 0.5 * width ? slow_steps + 1 : 0;
  }
  return result;
}

}  // namespace packbed
