#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "core/input_error.hpp"
#include "core/packing_io.hpp"
#include "core/rng.hpp"
#include "tests/scratch_dir.hpp"

using namespace packbed;
namespace fs = std::filesystem;

namespace {

Packing random_packing(int n) {
  Rng rng(3);
  Packing p;
  p.centres.resize(3, n);
  p.radii.resize(n);
  for (int i = 0; i < n; ++i) {
    p.centres.col(i) = Vec3(rng.uniform(-0.06, 0.06), rng.uniform(-0.06, 0.06), rng.uniform(0, 0.1));
    p.radii(i) = rng.uniform(1e-3, 2e-3);
  }
  return p;
}

std::string temp_file(const std::string& name, const std::string& content) {
  const fs::path path = packbed::testing::scratch_dir("packbed_io") / name;
  std::ofstream(path) << content;
  return path.string();
}

std::string error_of(const std::string& path) {
  try {
    read_packing(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("CSV, dump and VTK writers; CSV and dump read back exactly", "[unit]") {
  const Packing p = random_packing(50);
  std::ostringstream csv, dump, vtk;
  write_particles_csv(csv, p);
  write_lammps_dump(dump, p, Vec3(-0.06, -0.06, 0), Vec3(0.06, 0.06, 0.1));
  write_vtk(vtk, p);
  CHECK(csv.str().rfind("x,y,z,r\n", 0) == 0);
  CHECK(dump.str().find("ITEM: ATOMS id type x y z radius\n") != std::string::npos);
  CHECK(vtk.str().find("POINTS 50 double") != std::string::npos);
  CHECK(vtk.str().find("SCALARS radius double 1") != std::string::npos);
  for (const std::string& text : {csv.str(), dump.str()}) {
    const Packing q = read_packing(temp_file("rt", text));
    REQUIRE(q.size() == p.size());
    CHECK(q.centres == p.centres);  // exact: full precision
    CHECK(q.radii == p.radii);
  }
}

TEST_CASE("LIGGGHTS dumps with diameter, scaled coordinates and several snapshots", "[unit]") {
  const std::string dump =
      "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\n"
      "ITEM: ATOMS id type x y z diameter\n1 1 9 9 9 1\n"
      "ITEM: TIMESTEP\n1000\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff ff\n-0.1 0.1\n-0.1 0.1\n0 0.2\n"
      "ITEM: ATOMS id type xs ys zs vx diameter\n1 1 0.5 0.25 0.5 0 0.004\n2 1 1 0 0.1 3 0.006\n";
  const Packing p = read_packing(temp_file("dump", dump));
  REQUIRE(p.size() == 2);  // the last snapshot only
  CHECK(p.centres(0, 0) == Approx(0.0).margin(1e-15));
  CHECK(p.centres(1, 0) == Approx(-0.05));
  CHECK(p.centres(2, 0) == Approx(0.1));
  CHECK(p.centres(0, 1) == Approx(0.1));
  CHECK(p.centres(2, 1) == Approx(0.02));
  CHECK(p.radii(0) == Approx(0.002));
  CHECK(p.radii(1) == Approx(0.003));
}

TEST_CASE("CSV with other column names and order", "[unit]") {
  const Packing p = read_packing(temp_file("cols", "id,D,Z,Y,X\n1,0.004,0.3,0.2,0.1\n"));
  REQUIRE(p.size() == 1);
  CHECK(p.centres.col(0) == Vec3(0.1, 0.2, 0.3));
  CHECK(p.radii(0) == 0.002);
}

TEST_CASE("plain x y z r files with comments", "[unit]") {
  const Packing p = read_packing(temp_file("xyzr", "# a comment\n0 0 0.001 0.001\n\n0.01 0 0.001 0.0015  # tail\n"));
  REQUIRE(p.size() == 2);
  CHECK(p.centres(0, 1) == 0.01);
  CHECK(p.radii(1) == 0.0015);
}

TEST_CASE("malformed packing files report path and line", "[unit]") {
  std::string path = temp_file("bad1", "x,y,z,r\n0,0,0,0.001\n0,0,zero,0.001\n");
  CHECK_THAT(error_of(path), Catch::StartsWith(path + ":3:") && Catch::Contains("'zero'"));
  path = temp_file("bad2", "0 0 0 0.001\n0 0 0\n");
  CHECK_THAT(error_of(path), Catch::StartsWith(path + ":2:"));
  path = temp_file("bad3", "0 0 0 -0.001\n");
  CHECK_THAT(error_of(path), Catch::StartsWith(path + ":1:") && Catch::Contains("not positive"));
  path = temp_file("bad4", "ITEM: NUMBER OF ATOMS\n3\nITEM: ATOMS id x y z radius\n1 0 0 0 1\n2 0 0 0 1\n");
  CHECK_THAT(error_of(path), Catch::StartsWith(path + ":5:") && Catch::Contains("2 of 3"));
  path = temp_file("bad5", "ITEM: NUMBER OF ATOMS\n1\nITEM: ATOMS id x y z mass\n1 0 0 0 1\n");
  CHECK_THAT(error_of(path), Catch::Contains("radius or diameter"));
  CHECK_THAT(error_of("/nonexistent/packing.csv"), Catch::StartsWith("/nonexistent/packing.csv"));
}
