#pragma once
// Contact treatments for particle-resolved CFD meshes. Where two spheres (or a sphere and a wall)
// touch, the fluid gap closes to a point that no volume mesh can resolve; the usual remedies
// (Dixon, Nijemeisland & Stitt 2013; Eppinger, Seidler & Kraume 2011) change the solid a little:
//
// - shrink F: every radius times (1 - F), contacts open into gaps of F (r_i + r_j);
// - caps H: at every contact closer than G = H x the smaller diameter (pairs) or H x the diameter
//   (walls), each sphere is cut by a plane so the flat faces are G apart (pairs: G/2 either side of
//   the radical plane; walls: G from the wall's closest point, parallel to its tangent plane);
// - bridges D: a cylinder of diameter D x the smaller diameter along the line of centres of every
//   contact (gap <= StructureSummary::contact_tolerance x (r_i + r_j), the structure layer's rule) of
//   the bed as packed; between particles only.
//
// Each changes the solid volume by a closed-form amount (shrink: (1 - F)^3 per sphere; caps: the
// spherical caps, pi h^2 (3r - h) / 3; bridges: the cylinder minus the parts inside the spheres).
// The porosity change is taken over the analysis' bed span: the changes there (a sphere's at its
// centre, a contact's at its contact point) relative to the volume of the spheres centred there,
// scaled by the bed's solid fraction: d(eps) = -(1 - eps) dV / V. Caps on one sphere are taken as
// disjoint (they are for small H; overlapping caps would remove their shared part twice).
#include <cstdint>
#include <string>
#include <vector>

#include "core/packing.hpp"
#include "geometry/convex_mesh.hpp"
#include "geometry/wall_set.hpp"
#include "porosity/analysis.hpp"

namespace packbed::porosity {

// Preconditions (the command line checks them): 0 <= shrink < 1, 0 <= caps < 0.5,
// 0 <= bridges < 1 - shrink, caps not combined with shrink or bridges. 0 = off.
struct ContactTreatment {
  double shrink = 0.0;
  double caps = 0.0;
  double bridges = 0.0;
};

struct Bridge {
  std::int32_t i = 0, j = 0;
  Vec3 a, b;            // the two centres: the cylinder runs between them, through both spheres
  double radius = 0.0;  // [m]
};

struct TreatmentEffect {
  std::string name;               // "shrink", "caps", "bridges"
  double parameter = 0.0;         // F, H or D
  std::int64_t applied = 0;       // spheres shrunk, caps cut, bridges placed (whole packing)
  std::int64_t skipped = 0;       // caps: contacts too deep to cut (sphere centre beyond the plane)
  double volume_change = 0.0;     // solid volume change in the bed span [m^3], signed
  double porosity_change = 0.0;   // over the bed span, signed
};

struct TreatedBed {
  Packing spheres;                          // radii after shrink
  std::vector<std::vector<CutPlane>> cuts;  // per sphere, the half-spaces it keeps (caps)
  std::vector<Bridge> bridges;
  std::vector<TreatmentEffect> effects;     // one per treatment switched on, in the order applied
  double porosity = 0.0;                    // the bed's bulk porosity (analysis)
  double treated_porosity = 0.0;            // porosity + the changes
  double span_sphere_volume = 0.0;          // spheres centred in the bed span, as packed [m^3]
};

TreatedBed treat_contacts(const Packing& packing, const WallSet& walls, const AnalysisReport& analysis,
                          const ContactTreatment& treatment);

// Volume of a cylinder of radius b along the line of centres of spheres r_i, r_j at distance d that
// lies outside both (b below both radii): the solid a bridge adds.
double bridge_added_volume(double r_i, double r_j, double d, double b);

// Volume of a spherical cap of height h on a sphere of radius r.
double cap_volume(double r, double h);

}  // namespace packbed::porosity
