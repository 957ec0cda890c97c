// The report files of an analysis: report.json keys, CSV headers, plots; the one plotter and the
// table formatter.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>

#include "../porosity/porosity_fixtures.hpp"
#include "report/analysis_report.hpp"
#include "report/svg_plot.hpp"
#include "report/table_format.hpp"

using namespace packbed;

TEST_CASE("report JSON keys and CSV headers", "[unit]") {
  Scene s = porosity_fixtures::scene_with(0.04, 1, 0.0, 2, 0.0, 0.0, 0.06);
  s.analysis.window_height = 0.01;
  s.analysis.window_count = 3;
  s.seed = 11;
  const Packing p = porosity_fixtures::rsa_packing(s, 1.5e-3, 0.05, 100000, 23, 100000);
  const AnalysisReport r = analyse(p, s);
  const nlohmann::json j = to_json(r);
  CHECK(j["porosity"]["bulk"]["mean"].get<double>() == r.bulk_mean);
  CHECK(j["porosity"]["bulk"].contains("std"));
  CHECK(j["porosity"]["windows"].size() == 3);
  for (const char* key : {"z_min", "z_max", "porosity"}) CHECK(j["porosity"]["windows"][0].contains(key));
  CHECK(j["porosity"]["level"].get<double>() == r.level);
  for (const char* key : {"name", "r_min", "r_max", "theta_min", "theta_max", "z_min", "z_max", "porosity", "accessible"})
    CHECK(j["porosity"]["cells"][0].contains(key));
  CHECK(j["porosity"]["overlap"].contains("total_volume"));
  CHECK(j.contains("structure"));
  REQUIRE(j["structure"].contains("laguerre"));
  const double phi = j["structure"]["laguerre"]["local_packing_fraction_mean"].get<double>();
  CHECK(phi > 0.1);
  CHECK(phi < M_PI / (3 * std::sqrt(2.0)));
  CHECK(j.contains("correlations"));
  CHECK(j.contains("permeability"));
  std::ostringstream a, b;
  write_profile_csv(a, r);
  write_rdf_csv(b, r);
  CHECK(a.str().rfind("distance_m,porosity\n", 0) == 0);
  CHECK(b.str().rfind("r_m,g\n", 0) == 0);
  CHECK(profile_svg(r).find("<svg") == 0);
  CHECK(rdf_svg(r).find("polyline") != std::string::npos);
}

TEST_CASE("plot: tick labels are round numbers, never -0 or rounding noise", "[unit]") {
  // A span whose ticks pass through zero by accumulated steps of 0.1 (0.1 * 3 - 0.3 != 0 in doubles).
  const std::string svg = plot_svg({{"", {-0.3, 0.0, 0.7}, {0.1, 0.5, 0.9}}}, {"t", "x", "y", 1.0, std::nullopt, std::nullopt});
  CHECK(svg.find("e-1") == std::string::npos);
  CHECK(svg.find(">-0<") == std::string::npos);
  CHECK(svg.find(">0<") != std::string::npos);
  CHECK(svg.find("<polyline") != std::string::npos);
  // Unlabelled series: no legend; labelled: one entry each.
  CHECK(svg.find("stroke-width=\"2\"") == std::string::npos);
  const std::string two = plot_svg({{"a", {0, 1}, {0, 1}}, {"b", {0, 1}, {1, 0}}}, {"t", "x", "y", 1.0, 0.0, 1.0});
  CHECK(two.find(">a</text>") != std::string::npos);
  CHECK(two.find(">b</text>") != std::string::npos);
}

TEST_CASE("table format: exact numbers, CSV quoting, aligned columns", "[unit]") {
  CHECK(std::stod(exact(0.1 + 0.2)) == 0.1 + 0.2);
  CHECK(exact(std::nan("")).empty());
  CHECK(exact(std::optional<double>()).empty());
  CHECK(csv_field("plain") == "plain");
  CHECK(csv_field("a,b") == "\"a,b\"");
  CHECK(csv_field("say \"x\"") == "\"say \"\"x\"\"\"");
  TextTable t;
  t.header = {"name", "value"};
  t.rows = {{"a", "0.4 ± 0.1"}, {"long name", "1"}};
  t.first_column_left = true;
  std::ostringstream text, md;
  write_text(text, t);
  write_markdown(md, t);
  // Columns as wide as their widest cell, counting "±" as one; names left, numbers right.
  CHECK(text.str() == "name           value\n"
                      "--------------------\n"
                      "a          0.4 ± 0.1\n"
                      "long name          1\n");
  CHECK(md.str() == "| name | value |\n| --- | ---: |\n| a | 0.4 ± 0.1 |\n| long name | 1 |\n");
}
