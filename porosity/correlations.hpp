#pragma once
// Published correlations for the bulk porosity of spheres (diameter d) in a cylinder (diameter D),
// and the Kozeny–Carman permeability with the Mehta–Hawley wall correction.
namespace packbed::porosity {

// Jeschar: eps = 0.375 + 0.34 d/D.
double jeschar_porosity(double D_over_d);
// Sonntag: eps = eps_inf + 0.526 (1 - eps_inf) d/D.
double sonntag_porosity(double D_over_d, double eps_inf = 0.375);
// De Klerk: eps = eps_inf + 0.35 exp(-0.39 D/d).
double de_klerk_porosity(double D_over_d, double eps_inf = 0.391);

// Kozeny–Carman: k = d^2 eps^3 / (180 (1 - eps)^2) [m^2].
double kozeny_carman_permeability(double d, double porosity);
// Mehta–Hawley wall factor M = 1 + 2 d / (3 D (1 - eps)); the wall-corrected permeability is
// k_KC / M^2 (the specific surface gains the wall's, M enters the KC law squared).
double mehta_hawley_factor(double d, double D, double porosity);
double wall_corrected_permeability(double d, double D, double porosity);

}  // namespace packbed::porosity
