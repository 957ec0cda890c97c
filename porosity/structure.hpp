#pragma once
// Structure of a packing: radial distribution function, Steinhardt bond-orientational order and
// coordination numbers. Reference particles are a subset (the analysed part of the bed); neighbours
// are all particles given.
#include <complex>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/packing.hpp"
#include "core/vec.hpp"

namespace packbed::porosity {

struct RdfBin {
  double r = 0.0;  // bin centre [m]
  double g = 0.0;
};

// g(r) = pairs at distance r / (N_ref * n * shell volume * fraction of the shell inside the domain).
// The fraction corrects shells that cross walls, floor or the top: it is measured on a fixed set of
// directions (Fibonacci sphere) for a deterministic subset of the reference particles and averaged.
// `inside(x)` says whether a centre may lie at x; n is the number density of the neighbours.
std::vector<RdfBin> radial_distribution(const Packing& packing, const std::vector<std::int32_t>& references,
                                        const std::vector<std::int32_t>& neighbours, double number_density,
                                        double r_max, double bin, const std::function<bool(const Vec3&)>& inside);

// Steinhardt q_l from the bonds to all neighbours whose centre is within `cutoff_factor` times the
// sum of the two radii (bond directions unweighted). With the vectors q6m a bond is "solid" when the
// normalised overlap Re(q6(i) . q6(j)*) exceeds 0.7, and a particle is crystal-like with at least 7
// solid bonds (ten Wolde, Ruiz-Montero & Frenkel 1996): this needs no threshold tuned on q6 itself
// and leaves random packings at a few per cent.
struct BondOrder {
  std::vector<double> q4, q6;       // per reference particle (0 with no neighbours)
  std::vector<int> neighbours;      // bond count per reference particle
  std::vector<int> solid_bonds;
  std::vector<char> crystal_like;
};
BondOrder bond_order(const Packing& packing, const std::vector<std::int32_t>& references,
                     const std::vector<std::int32_t>& neighbours, double cutoff_factor = 1.2);

// Number of particle contacts per reference particle: centre distance <= (r_i + r_j)(1 + tolerance).
std::vector<int> coordination_numbers(const Packing& packing, const std::vector<std::int32_t>& references,
                                      const std::vector<std::int32_t>& neighbours, double tolerance);

}  // namespace packbed::porosity
