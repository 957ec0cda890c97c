#include "core/size_distribution.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/rng.hpp"

namespace packbed {

std::vector<double> number_fractions(const SizeDistribution& sizes) {
  std::vector<double> n;
  for (const SizeClass& c : sizes.classes) {
    const double d3 = c.diameter * c.diameter * c.diameter;
    n.push_back(sizes.basis == SizeDistribution::Basis::mass ? c.fraction / d3 : c.fraction);
  }
  const double sum = std::accumulate(n.begin(), n.end(), 0.0);
  if (sum > 0)
    for (double& v : n) v /= sum;
  return n;
}

double mean_diameter(const SizeDistribution& sizes) {
  const std::vector<double> n = number_fractions(sizes);
  double mean = 0;
  for (std::size_t i = 0; i < n.size(); ++i) mean += n[i] * sizes.classes[i].diameter;
  return mean;
}

double min_diameter(const SizeDistribution& sizes) {
  double d = HUGE_VAL;
  for (const SizeClass& c : sizes.classes) d = std::min(d, c.diameter);
  return sizes.classes.empty() ? 0.0 : d;
}

std::size_t nearest_class(const SizeDistribution& sizes, double diameter) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < sizes.classes.size(); ++k)
    if (std::fabs(sizes.classes[k].diameter - diameter) < std::fabs(sizes.classes[best].diameter - diameter)) best = k;
  return best;
}

double max_diameter(const SizeDistribution& sizes) {
  double d = 0;
  for (const SizeClass& c : sizes.classes) d = std::max(d, c.diameter);
  return d;
}

double mean_particle_volume(const SizeDistribution& sizes) {
  const std::vector<double> n = number_fractions(sizes);
  double v = 0;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const double d = sizes.classes[i].diameter;
    v += n[i] * M_PI * d * d * d / 6;
  }
  return v;
}

std::vector<std::int64_t> class_counts(const SizeDistribution& sizes, std::int64_t count) {
  const std::vector<double> n = number_fractions(sizes);
  std::vector<std::int64_t> counts(n.size(), 0);
  std::vector<double> remainder(n.size(), 0.0);
  std::int64_t assigned = 0;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const double exact = n[i] * static_cast<double>(count);
    counts[i] = static_cast<std::int64_t>(std::floor(exact));
    remainder[i] = exact - static_cast<double>(counts[i]);
    assigned += counts[i];
  }
  std::vector<std::size_t> order(n.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return remainder[a] > remainder[b]; });
  for (std::size_t k = 0; assigned < count && !order.empty(); ++k, ++assigned)
    ++counts[order[k % order.size()]];
  return counts;
}

std::vector<double> draw_radii(const Scene& resolved) {
  const std::int64_t count = resolved.amount.count.value_or(0);
  const std::vector<std::int64_t> counts = class_counts(resolved.sizes, count);
  std::vector<double> radii;
  radii.reserve(static_cast<std::size_t>(count));
  for (std::size_t i = 0; i < counts.size(); ++i)
    radii.insert(radii.end(), static_cast<std::size_t>(counts[i]), resolved.sizes.classes[i].diameter / 2);
  // A stream of its own (seed offset), so packers seeding Rng(scene.seed) are not correlated with it.
  Rng rng(resolved.seed ^ 0x5a17e5d15ULL);
  for (std::size_t i = radii.size(); i > 1; --i) std::swap(radii[i - 1], radii[rng.below(i)]);
  return radii;
}

}  // namespace packbed
