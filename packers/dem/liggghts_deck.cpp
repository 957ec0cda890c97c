#include "packers/dem/liggghts_deck.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <variant>

#include "core/input_error.hpp"
#include "core/number_text.hpp"
#include "packers/dem/dem_plan.hpp"
#include "core/vec.hpp"
#include "geometry/wall_set.hpp"
#include "packers/dem/contact_material.hpp"
#include "packers/pour/insertion.hpp"

namespace packbed {
namespace {

// The smallest prime >= n (n > 2), by trial division: a handful of 8-digit numbers per deck.
long next_prime(long n) {
  for (;; ++n) {
    bool prime = n % 2 != 0;
    for (long f = 3; prime && f * f <= n; f += 2) prime = n % f != 0;
    if (prime) return n;
  }
}

// The deck's random seeds, drawn in order: LIGGGHTS wants distinct primes above 10000 (it aborts on
// any other). They follow from the scene's seed, so that seeds s, s+1, ... give different pours (an
// ensemble) and one seed always gives the same deck; seeds that agree modulo 10000 give the same deck.
class DeckSeeds {
 public:
  explicit DeckSeeds(std::uint64_t scene_seed) : last_(15485863 + 100003 * static_cast<long>(scene_seed % 10000)) {}
  long next() { return last_ = next_prime(last_ + 1000); }

 private:
  long last_;
};
// Plate meshes meeting in one vertex on the axis made LIGGGHTS abort silently (docs/design.md,
// "LIGGGHTS deck").
constexpr double kPlateAxisGap = 0.5e-3;

struct Triangle {
  Vec3 a, b, c;
};

class StlWriter {
 public:
  void quad(const Vec3& p00, const Vec3& p10, const Vec3& p11, const Vec3& p01) {
    tris_.push_back({p00, p10, p11});
    tris_.push_back({p00, p11, p01});
  }
  // A flat rectangle spanned by origin + s*e1 + t*e2, s in [0, l1], t in [0, l2], split into tiles no
  // larger than `tile` (huge triangles are awkward for LIGGGHTS' mesh neighbour lists under MPI).
  void rectangle(const Vec3& origin, const Vec3& e1, double l1, const Vec3& e2, double l2, double tile) {
    const int n1 = std::max(1, static_cast<int>(std::ceil(l1 / tile)));
    const int n2 = std::max(1, static_cast<int>(std::ceil(l2 / tile)));
    for (int i = 0; i < n1; ++i)
      for (int j = 0; j < n2; ++j) {
        auto at = [&](int a, int b) { return Vec3(origin + (l1 * a / n1) * e1 + (l2 * b / n2) * e2); };
        quad(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
      }
  }
  void write(const std::string& path, const std::string& name) const {
    std::ofstream out(path);
    if (!out) throw std::runtime_error("cannot write " + path);
    out.precision(10);
    out << "solid " << name << "\n";
    for (const Triangle& t : tris_) {
      Vec3 n = (t.b - t.a).cross(t.c - t.a);
      if (n.norm() > 0) n.normalize();
      out << "  facet normal " << n.x() << " " << n.y() << " " << n.z() << "\n    outer loop\n";
      for (const Vec3* v : {&t.a, &t.b, &t.c}) out << "      vertex " << v->x() << " " << v->y() << " " << v->z() << "\n";
      out << "    endloop\n  endfacet\n";
    }
    out << "endsolid " << name << "\n";
    if (!out) throw std::runtime_error("cannot write " + path);
  }
  std::size_t size() const { return tris_.size(); }

 private:
  std::vector<Triangle> tris_;
};

// Segments so that a polygon inscribed in a circle of radius a deviates by < 0.5 % of d.
int segments_for(double a, double d) {
  const double half_angle = std::acos(std::max(-1.0, 1.0 - 0.005 * d / a));
  return std::max(48, static_cast<int>(std::ceil(M_PI / half_angle)));
}

void cylinder_surface(StlWriter& stl, double a, double height, int segments) {
  for (int k = 0; k < segments; ++k) {
    const double p0 = 2 * M_PI * k / segments, p1 = 2 * M_PI * (k + 1) / segments;
    const Vec3 b0(a * std::cos(p0), a * std::sin(p0), 0), b1(a * std::cos(p1), a * std::sin(p1), 0);
    stl.quad(b0, b1, b1 + Vec3(0, 0, height), b0 + Vec3(0, 0, height));
  }
}

std::string num(double v) { return number_text(v, 10); }

// LIGGGHTS regions named r1, r2, ... in the order they are written.
class RegionWriter {
 public:
  explicit RegionWriter(std::ostringstream& deck) : deck_(deck) {}
  std::string add(const std::string& body) {
    const std::string name = "r" + std::to_string(++count_);
    deck_ << "region " << name << " " << body << " units box\n";
    return name;
  }
  // The intersection (or union) of named regions; one region is itself.
  std::string combine(const std::string& how, const std::vector<std::string>& list) {
    if (list.size() == 1) return list[0];
    std::string body = how + " " + std::to_string(list.size());
    for (const std::string& name : list) body += " " + name;
    return add(body);
  }

 private:
  std::ostringstream& deck_;
  int count_ = 0;
};

// The insertion region for spheres of radius r: every cell of the slab (each annulus between tube
// faces, split into sectors by the plates that reach the slab) with its faces moved in by r, so a
// centre in the region puts the whole sphere in its cell, as the packer's own insertion demands.
// Built from cylinders and planes because LIGGGHTS' all_in did not keep spheres clear of `side out`
// cylinders or plane half-spaces. Cells narrower than 2 r are left out; "" when none is left.
std::string insertion_region(RegionWriter& regions, const std::vector<Tube>& tubes, const std::vector<Plate>& plates,
                             double R, const pour::InsertionSlab& slab, double r) {
  const double z_lo = slab.z_min + r, z_hi = slab.z_max - r;
  std::vector<double> faces;  // tube faces that reach into the slab, inside out
  for (const Tube& tube : tubes)
    if (tube.z_top > slab.z_min) {
      faces.push_back(tube.r_inner);
      faces.push_back(tube.r_outer);
    }
  const bool plates_reach = !plates.empty() && plates.front().z_top > slab.z_min;
  const int m = plates_reach ? static_cast<int>(plates.size()) : 0;
  const double off = plates_reach ? plates.front().half_thickness + r : 0.0;
  auto across = [](double phi) { return Vec3(-std::sin(phi), std::cos(phi), 0); };
  auto half_space = [&](const Vec3& p, const Vec3& normal) {
    return regions.add("plane " + num(p.x()) + " " + num(p.y()) + " 0 " + num(normal.x()) + " " + num(normal.y()) + " 0");
  };
  std::vector<std::string> cells;
  const int annuli = static_cast<int>(faces.size()) / 2 + 1;
  for (int a = 0; a < annuli; ++a) {
    const double inner = a == 0 ? 0.0 : faces[2 * a - 1] + r;
    const double outer = (a == annuli - 1 ? R : faces[2 * a]) - r;
    if (outer <= inner) continue;
    std::vector<std::string> annulus{
        regions.add("cylinder z 0 0 " + num(outer) + " " + num(z_lo) + " " + num(z_hi) + " side in")};
    if (inner > 0) annulus.push_back(regions.add("cylinder z 0 0 " + num(inner) + " " + num(z_lo) + " " + num(z_hi) + " side out"));
    if (m == 0) {
      cells.push_back(regions.combine("intersect", annulus));
    } else if (m == 1) {
      for (double side : {1.0, -1.0}) {
        auto cell = annulus;
        const Vec3 ev = across(plates[0].angle);
        cell.push_back(half_space(side * off * ev, side * ev));
        cells.push_back(regions.combine("intersect", cell));
      }
    } else {
      for (int k = 0; k < m; ++k) {
        const Vec3 ev0 = across(plates[k].angle), ev1 = across(plates[(k + 1) % m].angle);
        auto cell = annulus;
        cell.push_back(half_space(off * ev0, ev0));
        cell.push_back(half_space(-off * ev1, -ev1));
        cells.push_back(regions.combine("intersect", cell));
      }
    }
  }
  return cells.empty() ? std::string() : regions.combine("union", cells);
}

// One insertion of the deck: spheres of the given diameters (mass fractions), `count` of them, kept
// `clearance` clear of every wall at insertion.
struct InsertionGroup {
  std::vector<double> diameters, mass_fractions;
  std::size_t count = 0;
  double clearance = 0.0;
};

// per_size: one group per size class, each with its own radius as clearance (packbed's insertion);
// largest: one group of the whole pool, kept clear by the largest radius.
std::vector<InsertionGroup> insertion_groups(const Scene& scene, const std::vector<double>& radii,
                                             LiggghtsInsertion insertion) {
  const double r_max = *std::max_element(radii.begin(), radii.end());
  InsertionGroup pool{{}, {}, radii.size(), r_max};
  for (const SizeClass& c : scene.sizes.classes) {  // LIGGGHTS' discrete distribution takes mass fractions
    pool.diameters.push_back(c.diameter);
    pool.mass_fractions.push_back(scene.sizes.basis == SizeDistribution::Basis::mass
                                      ? c.fraction
                                      : c.fraction * c.diameter * c.diameter * c.diameter);
  }
  if (pool.diameters.empty()) {  // no classes given: the pool itself is monodisperse
    pool.diameters.push_back(2 * r_max);
    pool.mass_fractions.push_back(1.0);
  }
  if (insertion == LiggghtsInsertion::largest || pool.diameters.size() == 1) return {pool};
  // Largest first: each class's region then holds every sphere already inserted in the same step,
  // and LIGGGHTS finds those for its overlap check. Its test for spheres just outside a region
  // (match_expandby_cut) misses spheres by the `side out` cylinders, so smallest first let a few
  // spheres start overlapping (12 of 6,000 were lost on b_screen with 6 inserts).
  std::vector<double> by_size = pool.diameters;
  std::sort(by_size.rbegin(), by_size.rend());
  std::vector<InsertionGroup> groups;
  for (double d : by_size) {
    const auto count = static_cast<std::size_t>(std::count_if(
        radii.begin(), radii.end(), [d](double r) { return std::abs(2 * r - d) <= 1e-9 * d; }));
    if (count > 0) groups.push_back({{d}, {1.0}, count, d / 2});
  }
  std::size_t grouped = 0;
  for (const InsertionGroup& g : groups) grouped += g.count;
  if (grouped != radii.size())
    throw std::runtime_error("write_liggghts_deck: " + std::to_string(radii.size() - grouped) +
                             " radii of the pool are in none of the scene's size classes");
  return groups;
}

// Templates, distributions and `fix insert` lines of every group; returns the steps the insertion
// takes (all of the rain, or one step for a cloud).
long write_particles_and_insertion(std::ostringstream& deck, const Scene& scene, const std::vector<double>& radii,
                                   const std::vector<Tube>& tubes, const std::vector<Plate>& plates, double R,
                                   double dt, LiggghtsInsertion insertion) {
  const DemParameters& prm = scene.dem;
  const bool rain = prm.pouring == DemParameters::Pouring::rain;
  if (!rain && insertion == LiggghtsInsertion::per_size)
    throw InputError("--insertion", "per-size insertion needs a rain pour (dem.pouring = \"rain\"): a cloud's "
                                    "insert/pack counts every sphere in its region");
  const pour::InsertionSlab slab = pour::insertion_slab(scene, radii);
  const std::vector<InsertionGroup> groups = insertion_groups(scene, radii, insertion);
  DeckSeeds seeds(scene.seed);
  const std::size_t n = radii.size();
  const double v0 = prm.initial_velocity;
  const long batch_steps = std::max(1L, std::lround(pour::rain_batch_time(prm, slab) / dt));
  RegionWriter regions(deck);

  deck << "\n# Particles: " << n << " spheres, inserted "
       << (groups.size() > 1 ? "one size class at a time, each kept clear of the walls by its own radius"
                             : "kept clear of the walls by the largest radius")
       << ".\n";
  int template_id = 0;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const InsertionGroup& group = groups[g];
    const std::string tag = std::to_string(g + 1);
    std::vector<std::string> templates;
    for (double d : group.diameters) {
      templates.push_back("pts" + std::to_string(++template_id));
      deck << "fix " << templates.back() << " all particletemplate/sphere " << seeds.next()
           << " atom_type 1 density constant " << num(scene.particle_material.density) << " radius constant "
           << num(d / 2) << "\n";
    }
    double total = 0;
    for (double w : group.mass_fractions) total += w;
    deck << "fix pdd" << tag << " all particledistribution/discrete " << seeds.next() << " " << templates.size();
    for (std::size_t k = 0; k < templates.size(); ++k) deck << " " << templates[k] << " " << num(group.mass_fractions[k] / total);
    deck << "\n";
    const std::string region = insertion_region(regions, tubes, plates, R, slab, group.clearance);
    if (region.empty())
      throw std::runtime_error("write_liggghts_deck: no insertion cell wider than a sphere of diameter " +
                               num(2 * group.clearance));
    if (rain) {
      const double share = double(group.count) / double(n);
      deck << "fix ins" << tag << " all insert/rate/region seed " << seeds.next() << " distributiontemplate pdd" << tag
           << " nparticles " << group.count << " particlerate " << num(prm.insertion_rate * share) << " insert_every "
           << batch_steps << " overlapcheck yes all_in no vel constant 0. 0. " << num(-v0) << " region " << region << "\n";
    } else {
      deck << "fix ins" << tag << " all insert/pack seed " << seeds.next() << " distributiontemplate pdd" << tag
           << " vel constant 0. 0. " << num(-v0) << " insert_every once overlapcheck yes all_in no particles_in_region "
           << group.count << " region " << region << "\n";
    }
  }
  return rain ? static_cast<long>(std::ceil(n / prm.insertion_rate / dt)) + batch_steps : 1;
}

}  // namespace

LiggghtsInsertion default_liggghts_insertion(const Scene& scene) {
  return scene.dem.pouring == DemParameters::Pouring::rain ? LiggghtsInsertion::per_size : LiggghtsInsertion::largest;
}

void write_liggghts_deck(const Scene& scene, const std::vector<double>& radii, const std::string& dir) {
  write_liggghts_deck(scene, radii, dir, default_liggghts_insertion(scene));
}

void write_liggghts_deck(const Scene& scene, const std::vector<double>& radii, const std::string& dir,
                         LiggghtsInsertion insertion) {
  if (radii.empty()) throw std::runtime_error("write_liggghts_deck: empty pool of radii");
  std::filesystem::create_directories(dir);
  const DemParameters& prm = scene.dem;
  const double r_min = *std::min_element(radii.begin(), radii.end());
  const double r_max = *std::max_element(radii.begin(), radii.end());
  const double d_min = 2 * r_min;
  // The container as packbed packs it (outer face, tube faces, plate ends): the geometry layer's.
  const WallSet walls = build_walls(scene);
  std::vector<Tube> tubes;
  std::vector<Plate> plates;
  for (const Wall& w : walls.walls) {
    if (const Tube* t = std::get_if<Tube>(&w)) tubes.push_back(*t);
    if (const Plate* p = std::get_if<Plate>(&w)) plates.push_back(*p);
  }
  const double R = walls.radius;
  const Material particle = dem_material(scene.particle_material, prm), wall = dem_material(scene.wall_material, prm);
  const double t_rayleigh = rayleigh_time(particle, r_min);
  const double dt = dem_time_step(prm, scene.particle_material, r_min);
  check_resolved_skin(scene);
  const double skin = prm.skin;
  const pour::InsertionSlab slab = pour::insertion_slab(scene, radii);
  const double box_top = std::max(walls.height, slab.z_max) + 4 * r_max;
  const double tile = std::max(10 * r_max, 0.01);

  std::ostringstream deck;
  deck << "# LIGGGHTS 3.8 deck written by packbed for scene '" << scene.name << "' (seed " << scene.seed << ").\n"
       << "# Run: liggghts -in in.packbed   or   mpirun -np 4 liggghts -in in.packbed\n"
       << "# Contact law: hertz + tangential history with limitForce on (no pulling normal force), the\n"
       << "# same choice as packbed's DEM. Rayleigh time of the smallest sphere: " << num(t_rayleigh) << " s.\n"
       << "atom_style granular\natom_modify map array\nboundary f f f\nnewton off\n"
       << "communicate single vel yes\nunits si\n\n"
       << "region domain block " << num(-R - 2 * r_max) << " " << num(R + 2 * r_max) << " " << num(-R - 2 * r_max)
       << " " << num(R + 2 * r_max) << " " << num(-2 * r_max) << " " << num(box_top) << " units box\n"
       << "create_box 2 domain\n"
       << "neighbor " << num(skin) << " bin\nneigh_modify delay 0\n\n"
       << "# Materials: atom type 1 = particles, 2 = walls.\n"
       << "fix m1 all property/global youngsModulus peratomtype " << num(particle.youngs_modulus) << " "
       << num(wall.youngs_modulus) << "\n"
       << "fix m2 all property/global poissonsRatio peratomtype " << num(scene.particle_material.poisson_ratio) << " "
       << num(scene.wall_material.poisson_ratio) << "\n";
  const double e_pp = scene.particle_particle.restitution, e_pw = scene.particle_wall.restitution;
  const double mu_pp = scene.particle_particle.friction, mu_pw = scene.particle_wall.friction;
  deck << "fix m3 all property/global coefficientRestitution peratomtypepair 2 " << num(e_pp) << " " << num(e_pw)
       << " " << num(e_pw) << " " << num(e_pw) << "\n"
       << "fix m4 all property/global coefficientFriction peratomtypepair 2 " << num(mu_pp) << " " << num(mu_pw) << " "
       << num(mu_pw) << " " << num(mu_pw) << "\n\n"
       << "pair_style gran model hertz tangential history limitForce on\npair_coeff * *\n"
       << "timestep " << num(dt) << "\n"
       << "fix gravi all gravity " << num(prm.gravity) << " vector 0.0 0.0 -1.0\n\n";

  // Walls.
  // LIGGGHTS 3.8 wants the model's settings after the wall description.
  const std::string wall_model = "wall/gran model hertz tangential history";
  const std::string wall_settings = " limitForce on";
  deck << "fix floor all " << wall_model << " primitive type 2 zplane 0.0" << wall_settings << "\n"
       << "fix outer all " << wall_model << " primitive type 2 zcylinder " << num(R) << " 0.0 0.0" << wall_settings << "\n";
  std::vector<std::string> meshes;
  for (std::size_t k = 0; k < tubes.size(); ++k) {
    const Tube& tube = tubes[k];
    const double h = tube.z_top;
    const bool volume_less = tube.r_inner == tube.r_outer;
    if (volume_less && h >= box_top - 4 * r_max) {
      // Two-sided primitive: one zcylinder is a volume-less tube (checked, docs/design.md "LIGGGHTS deck").
      deck << "fix tube" << k + 1 << " all " << wall_model << " primitive type 2 zcylinder " << num(tube.r_outer) << " 0.0 0.0" << wall_settings << "\n";
      continue;
    }
    StlWriter stl;
    if (volume_less) {
      cylinder_surface(stl, tube.r_outer, h, segments_for(tube.r_outer, d_min));
    } else {
      const double ri = tube.r_inner, ro = tube.r_outer;
      const int n = segments_for(ro, d_min);
      cylinder_surface(stl, ri, h, n);
      cylinder_surface(stl, ro, h, n);
      for (int s = 0; s < n; ++s) {  // top ring
        const double p0 = 2 * M_PI * s / n, p1 = 2 * M_PI * (s + 1) / n;
        const Vec3 e0(std::cos(p0), std::sin(p0), 0), e1(std::cos(p1), std::sin(p1), 0), up(0, 0, h);
        stl.quad(ri * e0 + up, ro * e0 + up, ro * e1 + up, ri * e1 + up);
      }
    }
    const std::string name = "tube" + std::to_string(k + 1);
    stl.write(dir + "/" + name + ".stl", name);
    meshes.push_back(name);
  }
  for (std::size_t k = 0; k < plates.size(); ++k) {
    const Plate& plate = plates[k];
    const double phi = plate.angle, h = plate.z_top;
    const double plate_start = std::max(plate.r_inner, kPlateAxisGap);
    const Vec3 eu(std::cos(phi), std::sin(phi), 0), ev(-std::sin(phi), std::cos(phi), 0), ez(0, 0, 1);
    const double half = plate.half_thickness, length = plate.r_outer - plate_start;
    StlWriter stl;
    if (half == 0) {
      stl.rectangle(plate_start * eu, eu, length, ez, h, tile);
    } else {
      stl.rectangle(plate_start * eu - half * ev, eu, length, ez, h, tile);   // -v face
      stl.rectangle(plate_start * eu + half * ev, eu, length, ez, h, tile);   // +v face
      stl.rectangle(plate_start * eu - half * ev + h * ez, eu, length, ev, 2 * half, tile);  // top
      stl.rectangle(plate_start * eu - half * ev, ev, 2 * half, ez, h, tile);  // inner end
    }
    const std::string name = "plate" + std::to_string(k + 1);
    stl.write(dir + "/" + name + ".stl", name);
    meshes.push_back(name);
  }
  if (!meshes.empty()) {
    for (const std::string& m : meshes)
      deck << "fix " << m << " all mesh/surface file " << m << ".stl type 2 curvature_tolerant yes\n";
    deck << "fix meshwalls all " << wall_model << " mesh n_meshes " << meshes.size() << " meshes";
    for (const std::string& m : meshes) deck << " " << m;
    deck << wall_settings << "\n";
  }
  if (!plates.empty() && plates.front().r_inner < kPlateAxisGap)
    deck << "# plates start " << num(kPlateAxisGap) << " m off the axis (LIGGGHTS aborts on meshes meeting on the axis)\n";

  const std::size_t n = radii.size();
  const long insert_steps = write_particles_and_insertion(deck, scene, radii, tubes, plates, R, dt, insertion);
  const long max_steps = static_cast<long>(std::ceil(prm.max_time / dt));
  const long chunk = std::max(1L, std::lround(prm.settle_hold_time / dt));
  const long pour_steps = std::min(insert_steps, max_steps);
  const long loops = std::max(1L, (max_steps - pour_steps + chunk - 1) / chunk);
  deck << "\nfix integr all nve/sphere\ncompute rke all erotate/sphere\n"
       << "variable speed atom sqrt(vx*vx+vy*vy+vz*vz)\ncompute vmax all reduce max v_speed\n"
       << "thermo_style custom step atoms ke c_rke c_vmax\nthermo " << std::max(1L, chunk) << "\n"
       << "thermo_modify lost ignore norm no\n\n"
       << "# Pour, then settle: stop when the kinetic energy (translational + rotational) per sphere is below\n"
       << "# " << num(prm.settle_kinetic_energy) << " J and the largest speed below " << num(prm.settle_max_velocity)
       << " m/s at the end of two\n# consecutive chunks of " << num(chunk * dt) << " s, or at max_time = "
       << num(prm.max_time) << " s.\n"
       << "run " << pour_steps << "\n"
       << "variable energy equal ke+c_rke\nvariable fastest equal c_vmax\nvariable calm equal 0\n"
       << "variable chunk loop " << loops << "\n"
       << "label settle\n"
       << "run " << chunk << " pre no post no\n"
       << "if \"${energy} < " << num(prm.settle_kinetic_energy * n) << " && ${fastest} < "
       << num(prm.settle_max_velocity) << "\" then \"variable calm equal $(v_calm+1)\" else \"variable calm equal 0\"\n"
       << "if \"${calm} >= 2\" then \"jump SELF settled\"\n"
       << "next chunk\njump SELF settle\nlabel settled\n"
       << "write_dump all custom packing.dump id type x y z radius\n";
  std::ofstream out(dir + "/in.packbed");
  if (!out) throw std::runtime_error("cannot write " + dir + "/in.packbed");
  out << deck.str();
  if (!out) throw std::runtime_error("cannot write " + dir + "/in.packbed");
}

}  // namespace packbed
