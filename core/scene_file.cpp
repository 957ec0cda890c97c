#include "core/scene_file.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <toml++/toml.h>

#include "core/input_error.hpp"
#include "core/material_library.hpp"

namespace packbed {
namespace {

// One TOML table being read: knows its dotted prefix (for messages) and the length unit of the file.
class Section {
 public:
  Section(const toml::table& table, std::string prefix, const std::string& source, double length_scale)
      : table_(table), prefix_(std::move(prefix)), source_(source), scale_(length_scale) {}

  std::string key(const std::string& k) const { return prefix_.empty() ? k : prefix_ + "." + k; }

  std::string where(const toml::node& n) const {
    return " (" + source_ + ":" + std::to_string(n.source().begin.line) + ")";
  }

  // Every key present must be one of `known`; otherwise the nearest known key is suggested.
  void only(std::initializer_list<const char*> known) const {
    for (auto&& [k, node] : table_) {
      const std::string name(k.str());
      if (std::any_of(known.begin(), known.end(), [&](const char* s) { return name == s; })) continue;
      std::string best;
      std::size_t best_distance = 0;
      for (const char* s : known) {
        const std::size_t d = edit_distance(name, s);
        if (best.empty() || d < best_distance) best = s, best_distance = d;
      }
      std::string reason = "unknown key" + where(node);
      if (!best.empty() && best_distance <= std::max<std::size_t>(2, name.size() / 3))
        reason += "; did you mean '" + best + "'?";
      throw InputError(key(name), reason);
    }
  }

  const toml::node* node(const char* k) const { return table_.get(k); }

  std::optional<Section> table(const char* k) const {
    const toml::node* n = node(k);
    if (!n) return std::nullopt;
    if (!n->is_table()) throw InputError(key(k), "expected a table" + where(*n));
    return Section(*n->as_table(), key(k), source_, scale_);
  }

  double number_of(const toml::node& n, const std::string& full_key, bool length) const {
    if (n.is_integer()) return static_cast<double>(n.as_integer()->get()) * (length ? scale_ : 1.0);
    if (n.is_floating_point()) return n.as_floating_point()->get() * (length ? scale_ : 1.0);
    throw InputError(full_key, "expected a number" + where(n));
  }

  void number(const char* k, double& out, bool length = false) const {
    if (const toml::node* n = node(k)) out = number_of(*n, key(k), length);
  }
  void number(const char* k, std::optional<double>& out, bool length = false) const {
    if (const toml::node* n = node(k)) out = number_of(*n, key(k), length);
  }
  void length(const char* k, double& out) const { number(k, out, true); }
  void length(const char* k, std::optional<double>& out) const { number(k, out, true); }

  std::int64_t integer_of(const toml::node& n, const std::string& full_key) const {
    if (!n.is_integer()) throw InputError(full_key, "expected an integer" + where(n));
    return n.as_integer()->get();
  }
  template <class Int>
  void integer(const char* k, Int& out) const {
    if (const toml::node* n = node(k)) {
      const std::int64_t v = integer_of(*n, key(k));
      if (v < static_cast<std::int64_t>(std::numeric_limits<Int>::min()) ||
          v > static_cast<std::int64_t>(std::numeric_limits<Int>::max()))
        throw InputError(key(k), "out of range" + where(*n));
      out = static_cast<Int>(v);
    }
  }
  void integer(const char* k, std::optional<std::int64_t>& out) const {
    if (const toml::node* n = node(k)) out = integer_of(*n, key(k));
  }

  void boolean(const char* k, bool& out) const {
    if (const toml::node* n = node(k)) {
      if (!n->is_boolean()) throw InputError(key(k), "expected true or false" + where(*n));
      out = n->as_boolean()->get();
    }
  }

  std::optional<std::string> string(const char* k) const {
    const toml::node* n = node(k);
    if (!n) return std::nullopt;
    if (!n->is_string()) throw InputError(key(k), "expected a string" + where(*n));
    return n->as_string()->get();
  }

  // A string that must be one of `choices`; returns its index.
  std::optional<std::size_t> choice(const char* k, std::initializer_list<const char*> choices) const {
    const std::optional<std::string> s = string(k);
    if (!s) return std::nullopt;
    std::string list;
    std::size_t i = 0;
    for (const char* c : choices) {
      if (*s == c) return i;
      list += std::string(i++ ? ", " : "") + "'" + c + "'";
    }
    throw InputError(key(k), "'" + *s + "' is not one of " + list + where(*node(k)));
  }

  void numbers(const char* k, std::vector<double>& out, bool length) const {
    const toml::node* n = node(k);
    if (!n) return;
    if (!n->is_array()) throw InputError(key(k), "expected an array of numbers" + where(*n));
    out.clear();
    std::size_t i = 0;
    for (const toml::node& e : *n->as_array())
      out.push_back(number_of(e, key(k) + "[" + std::to_string(i++) + "]", length));
  }

  const std::string& source() const { return source_; }
  double scale() const { return scale_; }

 private:
  const toml::table& table_;
  std::string prefix_;
  const std::string& source_;
  double scale_;
};

void read_material(const Section& s, Material& m) {
  s.only({"material", "name", "youngs_modulus", "poisson_ratio", "density"});
  if (const std::optional<std::string> lib = s.string("material")) m = material_named(*lib, s.key("material")).material;
  if (const std::optional<std::string> name = s.string("name")) m.name = *name;
  s.number("youngs_modulus", m.youngs_modulus);
  s.number("poisson_ratio", m.poisson_ratio);
  s.number("density", m.density);
}

void read_contact(const Section& s, ContactLaw& c) {
  s.only({"friction", "restitution"});
  s.number("friction", c.friction);
  s.number("restitution", c.restitution);
}

void read_particles(const Section& s, Scene& scene) {
  s.only({"basis", "sizes", "diameter", "count", "mass", "fill_height", "assumed_porosity"});
  SizeDistribution& sd = scene.sizes;
  if (auto b = s.choice("basis", {"mass", "number"}))
    sd.basis = *b == 0 ? SizeDistribution::Basis::mass : SizeDistribution::Basis::number;
  if (s.node("sizes") && s.node("diameter"))
    throw InputError(s.key("diameter"), "give particles.diameter or particles.sizes, not both");
  if (s.node("diameter")) {
    SizeClass c{0.0, 1.0};
    s.length("diameter", c.diameter);
    sd.classes = {c};
  }
  if (const toml::node* n = s.node("sizes")) {
    const toml::array* arr = n->as_array();
    if (!arr) throw InputError(s.key("sizes"), "expected an array of {diameter, fraction} tables" + s.where(*n));
    sd.classes.clear();
    for (std::size_t i = 0; i < arr->size(); ++i) {
      const std::string k = s.key("sizes") + "[" + std::to_string(i) + "]";
      const toml::node& e = *arr->get(i);
      if (!e.is_table()) throw InputError(k, "expected a table {diameter = ..., fraction = ...}" + s.where(e));
      const Section entry(*e.as_table(), k, s.source(), s.scale());
      entry.only({"diameter", "fraction"});
      if (!entry.node("diameter")) throw InputError(k + ".diameter", "missing" + s.where(e));
      if (!entry.node("fraction")) throw InputError(k + ".fraction", "missing" + s.where(e));
      SizeClass c;
      entry.length("diameter", c.diameter);
      entry.number("fraction", c.fraction);
      sd.classes.push_back(c);
    }
  }
  // A count, mass or fill height in the file replaces whatever amount the defaults carried.
  if (s.node("count") || s.node("mass") || s.node("fill_height")) scene.amount = ParticleAmount{};
  s.integer("count", scene.amount.count);
  s.number("mass", scene.amount.mass);
  s.length("fill_height", scene.amount.fill_height);
  s.number("assumed_porosity", scene.amount.assumed_porosity);
}

void read_dem(const Section& s, DemParameters& d) {
  s.only({"dt", "rayleigh_fraction", "pouring", "insertion_rate", "insertion_z_min", "insertion_z_max",
          "initial_velocity", "settle_kinetic_energy", "settle_max_velocity", "settle_hold_time", "max_time",
          "skin", "gravity", "stiffness_scale", "settle_displacement_fraction", "sleeping", "sleep_speed",
          "sleep_time", "wake_speed"});
  s.number("dt", d.dt);
  s.number("rayleigh_fraction", d.rayleigh_fraction);
  if (auto p = s.choice("pouring", {"rain", "cloud"}))
    d.pouring = *p == 0 ? DemParameters::Pouring::rain : DemParameters::Pouring::cloud;
  s.number("insertion_rate", d.insertion_rate);
  s.length("insertion_z_min", d.insertion_z_min);
  s.length("insertion_z_max", d.insertion_z_max);
  s.number("initial_velocity", d.initial_velocity);
  s.number("settle_kinetic_energy", d.settle_kinetic_energy);
  s.number("settle_max_velocity", d.settle_max_velocity);
  s.number("settle_hold_time", d.settle_hold_time);
  s.number("max_time", d.max_time);
  s.length("skin", d.skin);
  s.number("gravity", d.gravity);
  s.number("stiffness_scale", d.stiffness_scale);
  s.number("settle_displacement_fraction", d.settle_displacement_fraction);
  s.boolean("sleeping", d.sleeping);
  s.number("sleep_speed", d.sleep_speed);
  s.number("sleep_time", d.sleep_time);
  s.number("wake_speed", d.wake_speed);
}

void read_drop(const Section& s, DropParameters& d) {
  s.only({"tolerance", "max_events_per_sphere", "max_redrops", "release_height"});
  s.number("tolerance", d.tolerance);
  s.integer("max_events_per_sphere", d.max_events_per_sphere);
  s.integer("max_redrops", d.max_redrops);
  double ignored = 0.0;  // checked as a length, then only noted (DropParameters::release_height_given)
  s.length("release_height", ignored);
  d.release_height_given = s.node("release_height") != nullptr;
}

void read_rigid(const Section& s, RigidParameters& r) {
  s.only({"dt", "step_fraction", "max_sweeps", "sweeps_per_layer", "sweep_tolerance", "sleeping", "sleep_speed", "sleep_time",
          "wake_speed", "max_time", "settle_awake_fraction"});
  s.number("dt", r.dt);
  s.number("step_fraction", r.step_fraction);
  s.integer("max_sweeps", r.max_sweeps);
  s.number("sweeps_per_layer", r.sweeps_per_layer);
  s.number("sweep_tolerance", r.sweep_tolerance);
  s.boolean("sleeping", r.sleeping);
  s.number("sleep_speed", r.sleep_speed);
  s.number("sleep_time", r.sleep_time);
  s.number("wake_speed", r.wake_speed);
  s.number("max_time", r.max_time);
  s.number("settle_awake_fraction", r.settle_awake_fraction);
}

void read_analysis(const Section& s, AnalysisParameters& a) {
  s.only({"porosity_method", "window_height", "window_count", "mc_points", "profile_bin", "exclude_inaccessible"});
  if (auto m = s.choice("porosity_method", {"exact", "mc"}))
    a.porosity_method = *m == 0 ? AnalysisParameters::PorosityMethod::exact : AnalysisParameters::PorosityMethod::mc;
  s.length("window_height", a.window_height);
  s.integer("window_count", a.window_count);
  s.integer("mc_points", a.mc_points);
  s.length("profile_bin", a.profile_bin);
  s.boolean("exclude_inaccessible", a.exclude_inaccessible);
}

}  // namespace

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

Scene parse_scene_toml(std::string_view text, const std::string& source_name) {
  toml::table root;
  try {
    root = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    throw InputError(source_name, "line " + std::to_string(e.source().begin.line) + ": " +
                                      std::string(e.description()));
  }
  Section top(root, "", source_name, 1.0);
  top.only({"name", "seed", "units", "container", "inserts", "plates", "particles", "materials", "contact",
            "dem", "drop", "rigid", "analysis"});
  double scale = 1.0;
  if (auto u = top.choice("units", {"m", "mm"})) scale = *u == 0 ? 1.0 : 1e-3;
  const Section s(root, "", source_name, scale);

  Scene scene;
  if (auto name = s.string("name")) scene.name = *name;
  if (const toml::node* n = s.node("seed")) {
    const std::int64_t seed = s.integer_of(*n, "seed");
    if (seed < 0) throw InputError("seed", "must not be negative" + s.where(*n));
    scene.seed = static_cast<std::uint64_t>(seed);
  }
  if (auto c = s.table("container")) {
    c->only({"diameter", "height"});
    c->length("diameter", scene.container.diameter);
    c->length("height", scene.container.height);
  }
  if (auto in = s.table("inserts")) {
    in->only({"count", "thickness", "height", "radii"});
    in->integer("count", scene.inserts.count);
    in->length("thickness", scene.inserts.thickness);
    in->length("height", scene.inserts.height);
    in->numbers("radii", scene.inserts.radii, true);
  }
  if (auto p = s.table("plates")) {
    p->only({"count", "thickness", "inner_radius", "height", "angles"});
    p->integer("count", scene.plates.count);
    p->length("thickness", scene.plates.thickness);
    p->length("inner_radius", scene.plates.inner_radius);
    p->length("height", scene.plates.height);
    p->numbers("angles", scene.plates.angles, false);
  }
  if (auto p = s.table("particles")) read_particles(*p, scene);
  if (auto m = s.table("materials")) {
    m->only({"particle", "wall"});
    if (auto t = m->table("particle")) read_material(*t, scene.particle_material);
    if (auto t = m->table("wall")) read_material(*t, scene.wall_material);
  }
  if (auto c = s.table("contact")) {
    c->only({"particle_particle", "particle_wall"});
    if (auto t = c->table("particle_particle")) read_contact(*t, scene.particle_particle);
    if (auto t = c->table("particle_wall")) read_contact(*t, scene.particle_wall);
  }
  if (auto d = s.table("dem")) read_dem(*d, scene.dem);
  if (auto d = s.table("drop")) read_drop(*d, scene.drop);
  if (auto r = s.table("rigid")) read_rigid(*r, scene.rigid);
  if (auto a = s.table("analysis")) read_analysis(*a, scene.analysis);
  return scene;
}

Scene load_scene_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "cannot read scene file: is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot read scene file (" + std::string(std::filesystem::exists(path, ec) ? "permission denied" : "no such file") + ")");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path, "cannot read scene file");
  return parse_scene_toml(text.str(), path);
}

}  // namespace packbed
