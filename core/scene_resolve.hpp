#pragma once
// Resolution and validation of a scene, done once at the edge: every default filled in, derived values
// (insert radii, plate angles, particle count, time step, ...) computed, every value checked.
// Throws InputError(key, reason) with the scene file's dotted key.
#include <string>
#include <vector>

#include "core/scene.hpp"

namespace packbed {

// Centre-line radii of n equidistant volume-less tubes in a cylinder of diameter D: with
// D' = D/(2n+1), tube k (1..n, inside out) sits at (2k-1)D'/2.
std::vector<double> equidistant_radii(double container_diameter, int n);

// Gap between adjacent walls (and the innermost cylinder's diameter) for n tubes of thickness t.
double insert_gap(double container_diameter, int n, double thickness);

// Rayleigh time of a sphere of radius R: pi R sqrt(rho/G) / (0.1631 nu + 0.8766), G = Y / (2(1+nu)).
double rayleigh_time(const Material& material, double radius);

Scene resolve(Scene raw);

}  // namespace packbed
