// STL files and the export's solids: binary and ASCII of the same mesh read back (with a reader
// written here, not the production code) to the same triangles; no sphere lost in particles.stl;
// the manifest's counts are the files'.
#include <catch2/catch.hpp>

#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "geometry/convex_mesh.hpp"
#include "geometry/wall_mesh.hpp"
#include "report/stl_export.hpp"
#include "report/stl_writer.hpp"
#include "tests/mesh_checks.hpp"
#include "tests/scratch_dir.hpp"

using namespace packbed;
namespace fs = std::filesystem;

namespace {

using Facet = std::array<float, 12>;  // normal, then three vertices

struct StlRead {
  std::string name;  // ASCII only
  std::vector<Facet> facets;
};

StlRead read_binary(const std::string& bytes) {
  StlRead r;
  REQUIRE(bytes.size() >= 84);
  CHECK(bytes.compare(0, 5, "solid") != 0);
  std::uint32_t n = 0;
  for (int k = 3; k >= 0; --k) n = (n << 8) | static_cast<unsigned char>(bytes[80 + k]);
  REQUIRE(bytes.size() == 84 + 50 * static_cast<std::size_t>(n));
  for (std::uint32_t t = 0; t < n; ++t) {
    Facet f;
    std::memcpy(f.data(), bytes.data() + 84 + 50 * t, 48);  // the test host is little-endian
    r.facets.push_back(f);
  }
  return r;
}

StlRead read_ascii(const std::string& text) {
  StlRead r;
  std::istringstream in(text);
  std::string word;
  in >> word;
  REQUIRE(word == "solid");
  in >> r.name;
  while (in >> word) {
    if (word == "endsolid") {
      std::string end_name;
      in >> end_name;
      CHECK(end_name == r.name);
      break;
    }
    REQUIRE(word == "facet");
    Facet f;
    in >> word;  // normal
    for (int k = 0; k < 3; ++k) in >> f[k];
    in >> word >> word;  // outer loop
    for (int v = 0; v < 3; ++v) {
      in >> word;
      REQUIRE(word == "vertex");
      for (int k = 0; k < 3; ++k) in >> f[3 + 3 * v + k];
    }
    in >> word >> word;  // endloop endfacet
    r.facets.push_back(f);
  }
  return r;
}

std::string binary_of(const TriangleMesh& m, const std::string& name) {
  std::ostringstream s;
  write_stl(s, m, name, false);
  return s.str();
}

std::string ascii_of(const TriangleMesh& m, const std::string& name) {
  std::ostringstream s;
  write_stl(s, m, name, true);
  return s.str();
}

porosity::TreatedBed bed_of(const std::vector<Vec3>& centres, double r) {
  porosity::TreatedBed bed;
  bed.spheres.centres.resize(3, static_cast<Eigen::Index>(centres.size()));
  bed.spheres.radii = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(centres.size()), r);
  for (std::size_t i = 0; i < centres.size(); ++i) bed.spheres.centres.col(static_cast<Eigen::Index>(i)) = centres[i];
  bed.cuts.assign(centres.size(), {});
  return bed;
}

}  // namespace

TEST_CASE("STL: binary and ASCII of the same mesh read back to the same triangles", "[unit]") {
  TriangleMesh m = icosphere(Vec3(0.0123456789, -0.02, 0.1), 0.00123, 2);
  append(m, cylinder_between(Vec3(0, 0, 0), Vec3(0.001, 0.002, 0.003), 0.0001, 9));
  const StlRead bin = read_binary(binary_of(m, "particles"));
  const StlRead asc = read_ascii(ascii_of(m, "particles"));
  CHECK(asc.name == "particles");
  REQUIRE(bin.facets.size() == m.size());
  REQUIRE(asc.facets.size() == m.size());
  for (std::size_t t = 0; t < m.size(); ++t) {
    CHECK(bin.facets[t] == asc.facets[t]);  // bit for bit, normals included
    for (int v = 0; v < 3; ++v)
      for (int k = 0; k < 3; ++k)
        CHECK(bin.facets[t][3 + 3 * v + k] == static_cast<float>(m.vertices[m.triangles[t][v]][k]));
    const Vec3 n = triangle_normal(m, t);
    CHECK(Vec3(bin.facets[t][0], bin.facets[t][1], bin.facets[t][2]).dot(n) == Approx(1.0).epsilon(1e-6));
  }
}

TEST_CASE("STL: the writer streams bodies and counts them all in the binary header", "[unit]") {
  const TriangleMesh a = icosphere(Vec3::Zero(), 1, 1), b = icosphere(Vec3(3, 0, 0), 1, 2);
  std::ostringstream s;
  StlWriter w(s, "two", false);
  w.add(a);
  w.add(b);
  w.finish();
  CHECK(w.triangles() == a.size() + b.size());
  CHECK(read_binary(s.str()).facets.size() == a.size() + b.size());
}

TEST_CASE("particle_mesh: every sphere a closed body, none lost, N x faces-per-sphere triangles", "[unit]") {
  const double r = 0.0015;
  std::vector<Vec3> centres;
  for (int i = 0; i < 4; ++i)
    // Nearly touching (exactly touching spheres share an icosphere vertex, and then one body).
    for (int j = 0; j < 3; ++j) centres.emplace_back(i * 2.000001 * r, j * 2.000001 * r, r);
  porosity::TreatedBed bed = bed_of(centres, r);
  for (int n : {1, 2}) {
    const TriangleMesh m = particle_mesh(bed, n);
    CHECK(m.size() == centres.size() * icosphere_triangles(n));
    CHECK(testing::components(m) == centres.size());
    CHECK(testing::closed_and_oriented(m));
  }
  // Caps: still one closed body per sphere.
  bed.cuts[0].push_back({Vec3::UnitX(), centres[0].x() + 0.9 * r});
  bed.cuts[1].push_back({-Vec3::UnitZ(), -centres[1].z() + 0.95 * r});
  const TriangleMesh capped = particle_mesh(bed, 2);
  CHECK(testing::components(capped) == centres.size());
  CHECK(testing::closed_and_oriented(capped));
}

TEST_CASE("write_stl_export: one file per solid, the manifest's counts are the files'", "[unit]") {
  Scene scene;
  scene.container = {0.03, 0.05};
  scene.inserts.count = 1;
  scene.inserts.thickness = 0.001;
  scene.inserts.height = 0.05;
  scene.inserts.radii = {0.005};
  scene.plates.count = 2;
  scene.plates.angles = {0.0, M_PI};
  scene.plates.inner_radius = 0.0055;
  scene.plates.height = 0.05;
  const WallSet walls = build_walls(scene);
  porosity::TreatedBed bed = bed_of({Vec3(0.008, 0.004, 0.0015), Vec3(-0.008, 0.004, 0.0015)}, 0.0015);
  bed.bridges.push_back({0, 1, bed.spheres.centres.col(0), bed.spheres.centres.col(1), 0.0003});
  const fs::path dir = testing::scratch_dir() / "stl_export";
  fs::remove_all(dir);
  OutputDir out(dir.string(), "export");
  StlOptions options;
  options.segments = 32;
  const nlohmann::json manifest = write_stl_export(out, walls, bed, AnalysisReport{}, options);
  out.commit();
  std::vector<std::string> names;
  for (const auto& s : manifest["solids"]) {
    names.push_back(s["name"]);
    std::ifstream in(dir / s["file"].get<std::string>(), std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    CHECK(read_binary(bytes.str()).facets.size() == s["triangles"].get<std::size_t>());
  }
  CHECK(names == std::vector<std::string>{"floor", "outer", "tube_1", "plate_1", "plate_2", "top", "particles", "bridges"});
  CHECK(manifest["solids"][2]["kind"] == "wall solid");
  CHECK(manifest["solids"][3]["kind"] == "wall patch");
  CHECK(manifest["solids"][6]["triangles"] == 2 * icosphere_triangles(options.sphere_subdivisions));
  CHECK(manifest["solids"][6]["bodies"] == 2);
  CHECK(fs::exists(dir / "stl.json"));
}
