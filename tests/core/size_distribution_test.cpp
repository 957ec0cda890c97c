#include <catch2/catch.hpp>
#include <cmath>
#include <map>

#include "core/presets.hpp"
#include "packers/resolve/scene_resolution.hpp"
#include "core/size_distribution.hpp"

using namespace packbed;

TEST_CASE("drawn radii reproduce the mass fractions to within one particle", "[unit]") {
  Scene s = preset_scene("b", 0);
  s.amount.count = 10001;
  const Scene r = resolve(s);
  const std::vector<double> radii = draw_radii(r);
  REQUIRE(radii.size() == 10001);
  std::map<double, double> mass;  // by radius, volume stands in for mass (one density)
  double total = 0;
  for (double a : radii) {
    mass[a] += a * a * a;
    total += a * a * a;
  }
  REQUIRE(mass.size() == 5);
  for (const SizeClass& c : r.sizes.classes) {
    const double a = c.diameter / 2;
    const double one_particle = a * a * a / total;
    CHECK(std::abs(mass[a] / total - c.fraction) <= one_particle);
  }
}

TEST_CASE("class counts add up and follow the number fractions", "[unit]") {
  const SizeDistribution sd = paper_polydisperse();
  const std::vector<double> n = number_fractions(sd);
  double sum = 0;
  for (double v : n) sum += v;
  CHECK(sum == Approx(1.0));
  // n_i ∝ w_i / d_i^3: class 0 (2.5 mm, 10 %) against class 4 (3.5 mm, 10 %).
  CHECK(n[0] / n[4] == Approx(std::pow(3.5 / 2.5, 3)));
  for (std::int64_t count : {1, 7, 999, 40000}) {
    const std::vector<std::int64_t> c = class_counts(sd, count);
    std::int64_t total = 0;
    for (std::size_t i = 0; i < c.size(); ++i) {
      total += c[i];
      CHECK(std::abs(static_cast<double>(c[i]) - n[i] * count) < 1.0);
    }
    CHECK(total == count);
  }
  const double mean = mean_diameter(sd);
  CHECK(mean > min_diameter(sd));
  CHECK(mean < max_diameter(sd));
  double v = 0;
  for (std::size_t i = 0; i < n.size(); ++i) v += n[i] * M_PI * std::pow(sd.classes[i].diameter, 3) / 6;
  CHECK(mean_particle_volume(sd) == Approx(v));
}

TEST_CASE("radii are deterministic for a seed and differ between seeds", "[unit]") {
  Scene s = preset_scene("b", 0);
  s.amount.count = 2000;
  const Scene r = resolve(s);
  CHECK(draw_radii(r) == draw_radii(r));
  Scene other = r;
  other.seed = 2;
  const std::vector<double> a = draw_radii(r), b = draw_radii(other);
  CHECK(a != b);
  std::vector<double> sa = a, sb = b;
  std::sort(sa.begin(), sa.end());
  std::sort(sb.begin(), sb.end());
  CHECK(sa == sb);  // same multiset, different order
}

TEST_CASE("monodisperse scene draws one radius", "[unit]") {
  Scene s = preset_scene("a", 0);
  s.amount.count = 100;
  const std::vector<double> radii = draw_radii(resolve(s));
  REQUIRE(radii.size() == 100);
  for (double a : radii) CHECK(a == 1.5e-3);
}
