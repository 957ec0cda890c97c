#include "core/packing_io.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <vector>

#include "core/input_error.hpp"
#include "core/scene_echo.hpp"
#include "core/scene_resolve.hpp"  // kMaxParticles

namespace packbed {

void write_particles_csv(std::ostream& out, const Packing& p) {
  out << "x,y,z,r\n";
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto c = p.centres.col(static_cast<Eigen::Index>(i));
    out << format_double(c.x()) << ',' << format_double(c.y()) << ',' << format_double(c.z()) << ','
        << format_double(p.radii(static_cast<Eigen::Index>(i))) << '\n';
  }
}

void write_lammps_dump(std::ostream& out, const Packing& p, const Vec3& lo, const Vec3& hi, long timestep) {
  out << "ITEM: TIMESTEP\n" << timestep << "\nITEM: NUMBER OF ATOMS\n" << p.size() << "\nITEM: BOX BOUNDS ff ff ff\n";
  for (int k = 0; k < 3; ++k) out << format_double(lo[k]) << ' ' << format_double(hi[k]) << '\n';
  out << "ITEM: ATOMS id type x y z radius\n";
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto c = p.centres.col(static_cast<Eigen::Index>(i));
    out << i + 1 << " 1 " << format_double(c.x()) << ' ' << format_double(c.y()) << ' ' << format_double(c.z()) << ' '
        << format_double(p.radii(static_cast<Eigen::Index>(i))) << '\n';
  }
}

void write_vtk(std::ostream& out, const Packing& p) {
  const std::size_t n = p.size();
  out << "# vtk DataFile Version 3.0\npackbed packing (sphere centres, radius in m)\nASCII\nDATASET POLYDATA\n"
      << "POINTS " << n << " double\n";
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = p.centres.col(static_cast<Eigen::Index>(i));
    out << format_double(c.x()) << ' ' << format_double(c.y()) << ' ' << format_double(c.z()) << '\n';
  }
  out << "VERTICES " << n << ' ' << 2 * n << '\n';
  for (std::size_t i = 0; i < n; ++i) out << "1 " << i << '\n';
  out << "POINT_DATA " << n << "\nSCALARS radius double 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < n; ++i) out << format_double(p.radii(static_cast<Eigen::Index>(i))) << '\n';
}

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> tokens;
  std::string t;
  for (char c : line) {
    if (c == ',' || c == ' ' || c == '\t' || c == '\r') {
      if (!t.empty()) tokens.push_back(t), t.clear();
    } else {
      t += c;
    }
  }
  if (!t.empty()) tokens.push_back(t);
  return tokens;
}

bool parse_number(const std::string& s, double& v) {
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end != s.c_str() && *end == '\0' && std::isfinite(v);
}

// Reads line by line, remembering the line number for messages.
class LineReader {
 public:
  explicit LineReader(const std::string& path) : path_(path), in_(path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec) || !in_) throw InputError(path, "cannot read packing file");
  }
  bool next(std::string& line) {
    if (!std::getline(in_, line)) return false;
    ++number_;
    return true;
  }
  [[noreturn]] void fail(const std::string& reason) const {
    throw InputError(path_ + ":" + std::to_string(number_), reason);
  }
  double number(const std::string& token) const {
    double v;
    if (!parse_number(token, v)) fail("'" + token + "' is not a number");
    return v;
  }

 private:
  std::string path_;
  std::ifstream in_;
  int number_ = 0;
};

struct Columns {
  int x = -1, y = -1, z = -1, size = -1;
  bool scaled = false, diameter = false;
  std::size_t count = 0;
};

void add_sphere(const LineReader& in, std::vector<double>& data, double x, double y, double z, double r) {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z) || !std::isfinite(r))
    in.fail("a coordinate or radius is not a finite number");
  if (!(r > 0)) in.fail("radius " + std::to_string(r) + " is not positive");
  if (data.size() / 4 >= static_cast<std::size_t>(kMaxParticles))
    in.fail("more than " + std::to_string(kMaxParticles) + " spheres, the most a run can hold");
  data.insert(data.end(), {x, y, z, r});
}

Packing to_packing(const std::vector<double>& data) {
  Packing p;
  const Eigen::Index n = static_cast<Eigen::Index>(data.size() / 4);
  p.centres.resize(3, n);
  p.radii.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    p.centres.col(i) = Vec3(data[4 * i], data[4 * i + 1], data[4 * i + 2]);
    p.radii(i) = data[4 * i + 3];
  }
  return p;
}

Packing read_dump(LineReader& in, std::string line) {
  std::vector<double> data;
  long atoms = -1;
  double lo[3] = {0, 0, 0}, hi[3] = {1, 1, 1};
  bool pending = true;  // `line` holds a line not yet handled
  while (pending || in.next(line)) {
    pending = false;
    if (split(line).empty()) continue;
    if (line.rfind("ITEM:", 0) != 0) in.fail("expected an ITEM: line");
    const std::string item = line.substr(5);
    if (item.find("NUMBER OF ATOMS") != std::string::npos) {
      if (!in.next(line)) in.fail("missing atom count");
      const std::vector<std::string> t = split(line);
      if (t.size() != 1) in.fail("expected the number of atoms");
      const double count = in.number(t[0]);
      if (!(count >= 0 && count <= static_cast<double>(kMaxParticles)) || count != std::floor(count))
        in.fail("the number of atoms must be a whole number from 0 to " + std::to_string(kMaxParticles) + " (got " +
                t[0] + ")");
      atoms = static_cast<long>(count);
    } else if (item.find("BOX BOUNDS") != std::string::npos) {
      for (int k = 0; k < 3; ++k) {
        if (!in.next(line)) in.fail("missing box bounds");
        const std::vector<std::string> t = split(line);
        if (t.size() < 2) in.fail("expected lo hi");
        lo[k] = in.number(t[0]);
        hi[k] = in.number(t[1]);
      }
    } else if (item.find("ATOMS") != std::string::npos) {
      const std::vector<std::string> names = split(item.substr(item.find("ATOMS") + 5));
      Columns c;
      for (int i = 0; i < static_cast<int>(names.size()); ++i) {
        const std::string& n = names[static_cast<std::size_t>(i)];
        if (n == "x" || n == "xu") c.x = i;
        if (n == "y" || n == "yu") c.y = i;
        if (n == "z" || n == "zu") c.z = i;
        if (n == "xs") c.x = i, c.scaled = true;
        if (n == "ys") c.y = i;
        if (n == "zs") c.z = i;
        if (n == "radius") c.size = i, c.diameter = false;
        if (n == "diameter") c.size = i, c.diameter = true;
      }
      if (c.x < 0 || c.y < 0 || c.z < 0) in.fail("ITEM: ATOMS has no x y z (or xs ys zs) columns");
      if (c.size < 0) in.fail("ITEM: ATOMS has no radius or diameter column");
      if (atoms < 0) in.fail("ITEM: ATOMS before ITEM: NUMBER OF ATOMS");
      data.clear();  // keep only the last snapshot
      for (long a = 0; a < atoms; ++a) {
        if (!in.next(line)) in.fail("file ends after " + std::to_string(a) + " of " + std::to_string(atoms) + " atoms");
        const std::vector<std::string> t = split(line);
        if (t.size() != names.size())
          in.fail("expected " + std::to_string(names.size()) + " columns, found " + std::to_string(t.size()));
        double v[3] = {in.number(t[static_cast<std::size_t>(c.x)]), in.number(t[static_cast<std::size_t>(c.y)]),
                       in.number(t[static_cast<std::size_t>(c.z)])};
        if (c.scaled)
          for (int k = 0; k < 3; ++k) v[k] = lo[k] + v[k] * (hi[k] - lo[k]);
        const double s = in.number(t[static_cast<std::size_t>(c.size)]);
        add_sphere(in, data, v[0], v[1], v[2], c.diameter ? s / 2 : s);
      }
    } else {
      // TIMESTEP and any other item: skip its value lines up to the next item.
      while (in.next(line))
        if (line.rfind("ITEM:", 0) == 0) {
          pending = true;
          break;
        }
    }
  }
  return to_packing(data);
}

// CSV with a header, or headerless whitespace/comma x y z r.
Packing read_columns(LineReader& in, std::string line) {
  std::vector<double> data;
  int ix = 0, iy = 1, iz = 2, is = 3;
  bool diameter = false;
  std::size_t width = 4;
  bool first = true;
  do {
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    const std::vector<std::string> t = split(line);
    if (t.empty()) continue;
    double probe;
    if (first && !parse_number(t[0], probe)) {
      ix = iy = iz = is = -1;
      for (int i = 0; i < static_cast<int>(t.size()); ++i) {
        std::string n = t[static_cast<std::size_t>(i)];
        for (char& ch : n) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
        if (n == "x") ix = i;
        if (n == "y") iy = i;
        if (n == "z") iz = i;
        if (n == "r" || n == "radius") is = i, diameter = false;
        if (n == "d" || n == "diameter") is = i, diameter = true;
      }
      if (ix < 0 || iy < 0 || iz < 0 || is < 0) in.fail("header needs columns x, y, z and r (or radius, diameter)");
      width = t.size();
      first = false;
      continue;
    }
    first = false;
    if (t.size() != width)
      in.fail("expected " + std::to_string(width) + " values, found " + std::to_string(t.size()));
    const double s = in.number(t[static_cast<std::size_t>(is)]);
    add_sphere(in, data, in.number(t[static_cast<std::size_t>(ix)]), in.number(t[static_cast<std::size_t>(iy)]),
               in.number(t[static_cast<std::size_t>(iz)]), diameter ? s / 2 : s);
  } while (in.next(line));
  return to_packing(data);
}

}  // namespace

Packing read_packing(const std::string& path) {
  LineReader in(path);
  std::string line;
  while (in.next(line) && split(line).empty()) {
  }
  Packing p = line.rfind("ITEM:", 0) == 0 ? read_dump(in, line) : read_columns(in, line);
  if (p.size() == 0) throw InputError(path, "no particles in the file");
  return p;
}

}  // namespace packbed
