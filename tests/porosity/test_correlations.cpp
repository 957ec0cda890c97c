// Correlations against the values tabulated in data/reference/validation_22mm.csv.
#include <catch2/catch.hpp>

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "porosity/correlations.hpp"

using namespace packbed::porosity;

namespace {
// The eps_inf each correlation used is in its column header: "<name>_eps_inf_<value>".
double eps_inf_from_header(const std::string& h) {
  const auto p = h.rfind('_');
  return std::stod(h.substr(p + 1));
}
}  // namespace

TEST_CASE("Jeschar, Sonntag and De Klerk reproduce the 22 mm validation table", "[regression]") {
  std::ifstream in(std::string(PACKBED_SOURCE_DIR) + "/data/reference/validation_22mm.csv");
  REQUIRE(in.good());
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) header.push_back(cell);
  }
  int rows = 0;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    const double N = std::stod(cells[0]);
    for (std::size_t c = 1; c < header.size() && c < cells.size(); ++c) {
      if (cells[c].empty()) continue;
      const double want = std::stod(cells[c]);
      INFO(header[c] << " at D/d = " << N);
      if (header[c].rfind("de_klerk", 0) == 0) CHECK(de_klerk_porosity(N, eps_inf_from_header(header[c])) == Approx(want).margin(1e-3));
      if (header[c].rfind("jeschar", 0) == 0) CHECK(jeschar_porosity(N) == Approx(want).margin(1e-3));
      if (header[c].rfind("sonntag", 0) == 0) CHECK(sonntag_porosity(N, eps_inf_from_header(header[c])) == Approx(want).margin(1e-3));
    }
    ++rows;
  }
  CHECK(rows == 5);
}

TEST_CASE("Kozeny-Carman and the Mehta-Hawley wall factor", "[unit]") {
  // eps = 0.4, d = 1 mm: k = 1e-6 * 0.064 / (180 * 0.36).
  CHECK(kozeny_carman_permeability(1e-3, 0.4) == Approx(1e-6 * 0.064 / 64.8).epsilon(1e-14));
  CHECK(mehta_hawley_factor(1e-3, 1e-2, 0.4) == Approx(1 + 2.0 / (3 * 10 * 0.6)).epsilon(1e-14));
  CHECK(wall_corrected_permeability(1e-3, 1e3, 0.4) == Approx(kozeny_carman_permeability(1e-3, 0.4)).epsilon(1e-5));
  CHECK(wall_corrected_permeability(1e-3, 1e-2, 0.4) < kozeny_carman_permeability(1e-3, 0.4));
}
