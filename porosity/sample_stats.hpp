#pragma once
// Mean, sample standard deviation (n - 1) and standard error of the mean of a few values: the
// control windows of one bed, and the seeds of an ensemble.
#include <cmath>
#include <vector>

namespace packbed {

struct SampleStats {
  int n = 0;
  double mean = 0.0;
  double std = 0.0;             // sample standard deviation, 0 for fewer than two values
  double standard_error = 0.0;  // of the mean: std / sqrt(n)
};

inline double sample_mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

inline double sample_std(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double m = sample_mean(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

inline SampleStats sample_stats(const std::vector<double>& v) {
  SampleStats s;
  s.n = static_cast<int>(v.size());
  s.mean = sample_mean(v);
  s.std = sample_std(v);
  s.standard_error = v.empty() ? 0.0 : s.std / std::sqrt(static_cast<double>(v.size()));
  return s;
}

// Two means differ "within noise" when the difference is below twice its standard error (the two
// standard errors combined); no standard error (single pours) is never within noise.
inline double difference_stderr(double stderr_a, double stderr_b) {
  return std::sqrt(stderr_a * stderr_a + stderr_b * stderr_b);
}
inline bool within_noise(double difference, double difference_stderr) {
  return difference_stderr > 0 && std::abs(difference) < 2 * difference_stderr;
}

}  // namespace packbed
