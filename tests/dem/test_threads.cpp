// How many threads the stepper uses: what the caller asked for (--threads), never the OpenMP default.
#include <catch2/catch.hpp>

#include <omp.h>

#include <algorithm>

#include "tests/dem/dem_test_support.hpp"

using namespace packbed;
using namespace packbed::dem;
using namespace packbed::dem::test;

namespace {
int threads_for(int requested, int spheres) {
  StepperSettings set = settings(1e-6);
  set.threads = requested;
  Stepper<HertzHistory> s(no_walls(), params(0.3, 0.9), params(0.3, 0.9), set, spheres);
  for (int i = 0; i < spheres; ++i) s.add(Vec3(0.003 * (i % 100), 0.003 * (i / 100), 0), Vec3::Zero(), 1e-3, 2500);
  return s.threads_used();
}
}  // namespace

TEST_CASE("The stepper runs on the requested threads whatever omp_set_num_threads says", "[unit]") {
  const int before = omp_get_max_threads();
  const int processors = omp_get_num_procs();
  for (int omp_default : {1, 4}) {
    omp_set_num_threads(omp_default);
    INFO("omp_set_num_threads(" << omp_default << "), " << processors << " processors");
    CHECK(threads_for(1, 3000) == 1);
    CHECK(threads_for(2, 3000) == std::min(2, processors));
    CHECK(threads_for(64, 3000) == std::min(64, std::min(processors, 1 + 3000 / 600)));
    CHECK(threads_for(2, 100) == 1);  // below min_particles_per_thread the team shrinks
  }
  omp_set_num_threads(before);
}
