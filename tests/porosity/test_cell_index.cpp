// The cell locator against the brute-force owner (the one cell whose `contains` holds the point).
#include <catch2/catch.hpp>

#include "core/rng.hpp"
#include "porosity/cell_index.hpp"
#include "porosity_fixtures.hpp"

using namespace packbed;

TEST_CASE("cell index: locate finds the one cell that contains the point, -1 in walls", "[unit]") {
  const Scene scenes[] = {porosity_fixtures::scene_with(0.12, 3, 1e-3, 16, 2e-3),
                          porosity_fixtures::scene_with(0.12, 1, 2e-3, 7, 3e-3, 4e-3),
                          porosity_fixtures::scene_with(0.12, 6, 0.5e-3, 3, 1e-3),
                          porosity_fixtures::scene_with(0.12, 2, 1e-3, 2, 3e-3, 0.03)};
  Rng rng(5);
  for (const Scene& s : scenes) {
    const porosity::CellIndex index(region_cells(s));
    int in_walls = 0;
    for (int k = 0; k < 20000; ++k) {
      double x, y;
      rng.in_disk(s.container.diameter / 2, x, y);
      int owner = -1, owners = 0;
      for (std::size_t c = 0; c < index.cells().size(); ++c)
        if (contains(index.cells()[c], x, y)) ++owners, owner = static_cast<int>(c);
      REQUIRE(owners <= 1);
      CHECK(index.locate(x, y) == owner);
      in_walls += owner < 0;
    }
    CHECK(in_walls > 0);  // the walls were sampled too
  }
}
