// The whole report is bit-identical for 1, 2 and 3 threads (fixed chunking, integer counts,
// chunk sums added in order).
#include <catch2/catch.hpp>
#include <omp.h>

#include "porosity/analysis.hpp"
#include "report/analysis_report.hpp"
#include "porosity_fixtures.hpp"

using namespace packbed;

TEST_CASE("analysis report is identical for any thread count", "[regression]") {
  Scene s = porosity_fixtures::scene_with(0.04, 1, 1e-3, 4, 1e-3, 0.0, 0.06);
  s.analysis.window_height = 0.01;
  s.analysis.window_count = 3;
  s.analysis.porosity_method = AnalysisParameters::PorosityMethod::mc;
  s.analysis.mc_points = 300'000;
  const Packing p = porosity_fixtures::rsa_packing(s, 1.5e-3, 0.045, 100000, 41, 100000);
  AnalysisOptions o;
  const int before = omp_get_max_threads();
  std::string dumps[3];
  for (int t = 1; t <= 3; ++t) {
    omp_set_num_threads(t);
    dumps[t - 1] = to_json(analyse(p, s, o)).dump();
  }
  omp_set_num_threads(before);
  CHECK(dumps[0] == dumps[1]);
  CHECK(dumps[0] == dumps[2]);
}
