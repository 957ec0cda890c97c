#pragma once
// A contact model is a composition of a normal and a tangential sub-model (LAMMPS GRANULAR style),
// used as a template parameter of the Stepper so nothing is virtual per contact (HOOMD style).
// The compositions packbed instantiates are listed in `contact_model_names()` (dem_packer.cpp).
#include "packers/dem/contact/contact_geometry.hpp"
#include "packers/dem/contact/normal_hertz.hpp"
#include "packers/dem/contact/tangential_history.hpp"

namespace packbed::dem {

template <class Normal, class Tangential>
struct ContactModel {
  struct Params {
    typename Normal::Params normal;
    typename Tangential::Params tangential;
  };
  using History = typename Tangential::History;

  struct Result {
    Vec3 force;       // total contact force on i (normal + tangential)
    Vec3 tangential;  // tangential part, for the torques -c (n x F_t)
    double normal_force = 0.0;
  };

  // v_rel = v_i - v_j (centre velocities); w_arm = c_i w_i + c_j w_j with c = R - delta/2 (the lever
  // arm LIGGGHTS uses for pairs and walls alike). Surface slip velocity: v_t + n x w_arm.
  PACKBED_DEM_INLINE static Result evaluate(const Params& p, const ContactGeometry& g, const Vec3& v_rel, const Vec3& w_arm,
                         History& history, double dt) {
    const double v_n = v_rel.dot(g.normal);
    const typename Normal::Result nr = Normal::evaluate(p.normal, g, v_n);
    const Vec3 v_t = v_rel - v_n * g.normal + g.normal.cross(w_arm);
    Result r;
    r.tangential = Tangential::evaluate(p.tangential, g, nr, v_t, history, dt);
    r.normal_force = nr.force;
    r.force = nr.force * g.normal + r.tangential;
    return r;
  }
};

// LIGGGHTS 3.8 `model hertz tangential history`.
using HertzHistory = ContactModel<NormalHertz, TangentialHistory>;

}  // namespace packbed::dem
