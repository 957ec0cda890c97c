#pragma once
// Particle size distributions: summary figures and the reproducible list of radii for a run.
#include <cstddef>
#include <vector>

#include "core/scene.hpp"

namespace packbed {

// Fraction of the particle NUMBER in each class (mass fractions converted with n_i ∝ w_i / d_i³),
// normalised to sum to 1.
std::vector<double> number_fractions(const SizeDistribution& sizes);

double mean_diameter(const SizeDistribution& sizes);  // number-weighted [m]
double min_diameter(const SizeDistribution& sizes);
double max_diameter(const SizeDistribution& sizes);
double mean_particle_volume(const SizeDistribution& sizes);  // number-weighted [m^3]

// The class whose diameter is nearest `diameter` (ties to the lower index; 0 with no classes): which
// class a sphere read from a file belongs to, whose radius need not match a class exactly.
std::size_t nearest_class(const SizeDistribution& sizes, double diameter);

// Exact number of particles per class for `count` particles: largest-remainder rounding of
// count * number fraction (ties to the lower class index), so the totals always add up.
std::vector<std::int64_t> class_counts(const SizeDistribution& sizes, std::int64_t count);

// The radii of a resolved scene's `amount.count` particles in insertion order: exact class counts,
// shuffled (Fisher–Yates) deterministically from scene.seed.
std::vector<double> draw_radii(const Scene& resolved);

}  // namespace packbed
