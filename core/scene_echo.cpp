#include "core/scene_echo.hpp"

#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace packbed {
namespace {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\', out += c;
    else if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else out += c;
  }
  return out + "\"";
}

std::string array(const std::vector<double>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + format_double(v[i]);
  return out + "]";
}

const char* basis_name(SizeDistribution::Basis b) { return b == SizeDistribution::Basis::mass ? "mass" : "number"; }
const char* pouring_name(DemParameters::Pouring p) { return p == DemParameters::Pouring::rain ? "rain" : "cloud"; }
const char* porosity_method_name(AnalysisParameters::PorosityMethod m) {
  return m == AnalysisParameters::PorosityMethod::exact ? "exact" : "mc";
}

void material_toml(std::ostream& o, const char* section, const Material& m) {
  o << "\n[" << section << "]\nname = " << quoted(m.name) << "\nyoungs_modulus = " << format_double(m.youngs_modulus)
    << "  # Pa\npoisson_ratio = " << format_double(m.poisson_ratio) << "\ndensity = " << format_double(m.density)
    << "  # kg/m^3\n";
}

void contact_toml(std::ostream& o, const char* section, const ContactLaw& c) {
  o << "\n[" << section << "]\nfriction = " << format_double(c.friction)
    << "\nrestitution = " << format_double(c.restitution) << "\n";
}

nlohmann::json material_json(const Material& m) {
  return {{"name", m.name}, {"youngs_modulus", m.youngs_modulus}, {"poisson_ratio", m.poisson_ratio},
          {"density", m.density}};
}

}  // namespace

std::string format_double(double v) {
  char buf[40];
  for (int precision = 15; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  std::string s = buf;
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // 'n': inf/nan never get ".0"
  return s;
}

std::string to_toml(const Scene& s) {
  std::ostringstream o;
  o << "# packbed scene (SI units: m, kg, Pa, s)\n";
  for (const Note& a : s.assumptions) o << "# assumed: " << a.text << "\n";
  for (const Note& w : s.warnings) o << "# warning: " << w.text << "\n";
  o << "name = " << quoted(s.name) << "\nseed = " << s.seed << "\nunits = \"m\"\n";

  o << "\n[container]\ndiameter = " << format_double(s.container.diameter)
    << "\nheight = " << format_double(s.container.height) << "\n";

  o << "\n[inserts]\ncount = " << s.inserts.count << "\nthickness = " << format_double(s.inserts.thickness)
    << "\nheight = " << format_double(s.inserts.height) << "  # 0 = container height\n";
  if (!s.inserts.radii.empty()) o << "radii = " << array(s.inserts.radii) << "\n";

  o << "\n[plates]\ncount = " << s.plates.count << "\nthickness = " << format_double(s.plates.thickness)
    << "\ninner_radius = " << format_double(s.plates.inner_radius) << "\nheight = " << format_double(s.plates.height)
    << "  # 0 = container height\n";
  if (!s.plates.angles.empty()) o << "angles = " << array(s.plates.angles) << "  # rad\n";

  o << "\n[particles]\nbasis = \"" << basis_name(s.sizes.basis) << "\"\nsizes = [\n";
  for (const SizeClass& c : s.sizes.classes)
    o << "  { diameter = " << format_double(c.diameter) << ", fraction = " << format_double(c.fraction) << " },\n";
  o << "]\n";
  if (s.amount.count) o << "count = " << *s.amount.count << "\n";
  if (s.amount.mass) o << "mass = " << format_double(*s.amount.mass) << "  # kg\n";
  if (s.amount.fill_height) o << "fill_height = " << format_double(*s.amount.fill_height) << "\n";
  o << "assumed_porosity = " << format_double(s.amount.assumed_porosity) << "\n";

  material_toml(o, "materials.particle", s.particle_material);
  material_toml(o, "materials.wall", s.wall_material);
  contact_toml(o, "contact.particle_particle", s.particle_particle);
  contact_toml(o, "contact.particle_wall", s.particle_wall);

  const DemParameters& d = s.dem;
  o << "\n[dem]\ndt = " << format_double(d.dt) << "  # s; 0 = rayleigh_fraction x Rayleigh time\nrayleigh_fraction = " << format_double(d.rayleigh_fraction)
    << "\npouring = \"" << pouring_name(d.pouring) << "\"\ninsertion_rate = " << format_double(d.insertion_rate)
    << "\ninsertion_z_min = " << format_double(d.insertion_z_min)
    << "\ninsertion_z_max = " << format_double(d.insertion_z_max) << "  # both 0 = automatic (rain: above the expected bed; cloud: sized for the pool)"
    << "\ninitial_velocity = " << format_double(d.initial_velocity)
    << "\nsettle_kinetic_energy = " << format_double(d.settle_kinetic_energy)
    << "\nsettle_max_velocity = " << format_double(d.settle_max_velocity)
    << "\nsettle_hold_time = " << format_double(d.settle_hold_time) << "\nmax_time = " << format_double(d.max_time)
    << "\nskin = " << format_double(d.skin) << "  # 0 = 0.25 x smallest diameter" << "\ngravity = " << format_double(d.gravity)
    << "\nstiffness_scale = " << format_double(d.stiffness_scale) << "  # 1 = the materials' own stiffness"
    << "\nsettle_displacement_fraction = " << format_double(d.settle_displacement_fraction)
    << "  # 0 = settled by kinetic energy alone"
    << "\nsleeping = " << (d.sleeping ? "true" : "false") << "  # a shortcut: slow spheres frozen until touched"
    << "\nsleep_speed = " << format_double(d.sleep_speed) << "\nsleep_time = " << format_double(d.sleep_time)
    << "\nwake_speed = " << format_double(d.wake_speed) << "  # 0 = from the settle_* values\n";

  o << "\n[drop]\ntolerance = " << format_double(s.drop.tolerance)
    << "\nmax_events_per_sphere = " << s.drop.max_events_per_sphere << "\nmax_redrops = " << s.drop.max_redrops
    << "\n";

  const RigidParameters& r = s.rigid;
  o << "\n[rigid]  # pours as [dem] says; 0 = chosen by the packer\ndt = " << format_double(r.dt)
    << "\nstep_fraction = " << format_double(r.step_fraction) << "\nmax_sweeps = " << r.max_sweeps
    << "\nsweeps_per_layer = " << format_double(r.sweeps_per_layer)
    << "\nsweep_tolerance = " << format_double(r.sweep_tolerance) << "\nsleeping = " << (r.sleeping ? "true" : "false")
    << "\nsleep_speed = " << format_double(r.sleep_speed) << "\nsleep_time = " << format_double(r.sleep_time)
    << "\nwake_speed = " << format_double(r.wake_speed) << "\nmax_time = " << format_double(r.max_time)
    << "\nsettle_awake_fraction = " << format_double(r.settle_awake_fraction) << "\n";

  const AnalysisParameters& a = s.analysis;
  o << "\n[analysis]\nporosity_method = \"" << porosity_method_name(a.porosity_method)
    << "\"\nwindow_height = " << format_double(a.window_height) << "\nwindow_count = " << a.window_count
    << "\nmc_points = " << a.mc_points << "\nprofile_bin = " << format_double(a.profile_bin) << "  # 0 = mean diameter / 40"
    << "\nexclude_inaccessible = " << (a.exclude_inaccessible ? "true" : "false") << "\n";
  return o.str();
}

nlohmann::json to_json(const Scene& s) {
  using nlohmann::json;
  json sizes = json::array();
  for (const SizeClass& c : s.sizes.classes) sizes.push_back({{"diameter", c.diameter}, {"fraction", c.fraction}});
  json particles = {{"basis", basis_name(s.sizes.basis)}, {"sizes", sizes},
                    {"assumed_porosity", s.amount.assumed_porosity}};
  particles["count"] = s.amount.count ? json(*s.amount.count) : json(nullptr);
  particles["mass"] = s.amount.mass ? json(*s.amount.mass) : json(nullptr);
  particles["fill_height"] = s.amount.fill_height ? json(*s.amount.fill_height) : json(nullptr);
  const DemParameters& d = s.dem;
  const AnalysisParameters& a = s.analysis;
  json echo = {
      {"name", s.name},
      {"seed", s.seed},
      {"container", {{"diameter", s.container.diameter}, {"height", s.container.height}}},
      {"inserts",
       {{"count", s.inserts.count}, {"thickness", s.inserts.thickness}, {"height", s.inserts.height},
        {"radii", s.inserts.radii}}},
      {"plates",
       {{"count", s.plates.count}, {"thickness", s.plates.thickness}, {"inner_radius", s.plates.inner_radius},
        {"height", s.plates.height}, {"angles", s.plates.angles}}},
      {"particles", particles},
      {"materials", {{"particle", material_json(s.particle_material)}, {"wall", material_json(s.wall_material)}}},
      {"contact",
       {{"particle_particle", {{"friction", s.particle_particle.friction}, {"restitution", s.particle_particle.restitution}}},
        {"particle_wall", {{"friction", s.particle_wall.friction}, {"restitution", s.particle_wall.restitution}}}}},
      {"dem",
       {{"dt", d.dt}, {"rayleigh_fraction", d.rayleigh_fraction}, {"pouring", pouring_name(d.pouring)},
        {"insertion_rate", d.insertion_rate}, {"insertion_z_min", d.insertion_z_min},
        {"insertion_z_max", d.insertion_z_max}, {"initial_velocity", d.initial_velocity},
        {"settle_kinetic_energy", d.settle_kinetic_energy}, {"settle_max_velocity", d.settle_max_velocity},
        {"settle_hold_time", d.settle_hold_time}, {"max_time", d.max_time}, {"skin", d.skin},
        {"gravity", d.gravity}}},
      {"drop",
       {{"tolerance", s.drop.tolerance}, {"max_events_per_sphere", s.drop.max_events_per_sphere},
        {"max_redrops", s.drop.max_redrops}}},
      {"rigid",
       {{"dt", s.rigid.dt}, {"step_fraction", s.rigid.step_fraction}, {"max_sweeps", s.rigid.max_sweeps},
        {"sweeps_per_layer", s.rigid.sweeps_per_layer},
        {"sweep_tolerance", s.rigid.sweep_tolerance}, {"sleeping", s.rigid.sleeping},
        {"sleep_speed", s.rigid.sleep_speed}, {"sleep_time", s.rigid.sleep_time},
        {"wake_speed", s.rigid.wake_speed}, {"max_time", s.rigid.max_time},
        {"settle_awake_fraction", s.rigid.settle_awake_fraction}}},
      {"analysis",
       {{"porosity_method", porosity_method_name(a.porosity_method)}, {"window_height", a.window_height},
        {"window_count", a.window_count}, {"mc_points", a.mc_points}, {"profile_bin", a.profile_bin},
        {"exclude_inaccessible", a.exclude_inaccessible}}},
      {"assumptions", note_texts(s.assumptions)},
      {"warnings", note_texts(s.warnings)},
  };
  // Only when set: echoes (and sweeps saved) before the shortcut existed stay equal to today's.
  if (s.dem.stiffness_scale != 1.0) echo["dem"]["stiffness_scale"] = s.dem.stiffness_scale;
  if (s.dem.settle_displacement_fraction != 0.0)
    echo["dem"]["settle_displacement_fraction"] = s.dem.settle_displacement_fraction;
  if (s.dem.sleeping)
    echo["dem"].update({{"sleeping", true}, {"sleep_speed", s.dem.sleep_speed}, {"sleep_time", s.dem.sleep_time},
                        {"wake_speed", s.dem.wake_speed}});
  return echo;
}

}  // namespace packbed
