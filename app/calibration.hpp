#pragma once
// One-parameter calibration: find the parameter value at which a monotone, possibly noisy response
// (DEM bulk porosity against friction) hits a target. A safeguarded regula falsi (Illinois variant)
// inside a bracket: the bracket always holds a sign change, so noise can slow it but not lose the root.
#include <functional>
#include <string>
#include <vector>

namespace packbed {

struct CalibrationStep {
  double value = 0.0;     // parameter value tried
  double response = 0.0;  // what it gave
};

struct CalibrationSearch {
  double target = 0.0;
  double lo = 0.0, hi = 0.0;     // bracket of the parameter, lo < hi
  double tolerance = 0.002;      // accept |response - target| <= tolerance
  int max_evaluations = 8;       // including the two bracket ends
  std::string target_key = "--target-porosity";  // names in error messages
  std::string parameter_name = "friction";
};

struct CalibrationResult {
  double value = 0.0, response = 0.0;  // the accepted step, or the closest one when not converged
  bool converged = false;
  std::vector<CalibrationStep> steps;  // in the order evaluated
};

// Evaluates both bracket ends first. A target outside the range they span (by more than the
// tolerance) is an InputError on target_key naming the reachable range; nothing more is evaluated.
// Invalid search settings are std::invalid_argument. on_step sees every evaluation as it finishes.
CalibrationResult calibrate(const std::function<double(double)>& response, const CalibrationSearch& search,
                            const std::function<void(const CalibrationStep&)>& on_step = {});

}  // namespace packbed
