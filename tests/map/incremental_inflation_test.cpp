#include "map/incremental_inflation.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "map/distance_field.hpp"
#include "map/test_grids.hpp"

namespace navbed::map {
namespace {

// On random grids with random added cells (some off the grid, some already blocked, some
// twice), the incremental inflation equals Inflate() of the grid with the cells added, cell
// for cell, for each radius asked; among the radii are the field's own values (a cell centre
// exactly at the radius from a blocked square: the strict rule must agree there too).
TEST(IncrementalInflation, EqualsInflateOfTheUnion) {
  Rng rng(2026);
  for (int trial = 0; trial < 60; ++trial) {
    const int width = static_cast<int>(rng.UniformInt(1, 48));
    const int height = static_cast<int>(rng.UniformInt(1, 48));
    const double res = trial % 2 ? 0.05 : 0.25;
    const OccupancyGrid base = testing::RandomGrid(rng, width, height, rng.Uniform(0.0, 0.1), res);
    const double on_value = 0.5 * res * std::sqrt(static_cast<double>(rng.UniformInt(1, 60)));
    const std::vector<double> radii{rng.Uniform(0.0, 12.0 * res), on_value, 0.0};
    IncrementalInflation inflation(base, radii);
    for (int query = 0; query < 3; ++query) {
      std::vector<Cell> added;
      OccupancyGrid with_added = base;
      const int n = static_cast<int>(rng.UniformInt(0, 12));
      for (int k = 0; k < n; ++k) {
        const Cell c{static_cast<int>(rng.UniformInt(-2, width + 1)),
                     static_cast<int>(rng.UniformInt(-2, height + 1))};
        added.push_back(c);
        if (k % 5 == 0) added.push_back(c);
        if (with_added.InBounds(c)) with_added.SetBlocked(c, true);
      }
      for (const double r : radii) {
        ASSERT_TRUE(inflation.Inflated(added, r) == Inflate(with_added, r))
            << "trial " << trial << " query " << query << " radius " << r;
      }
    }
  }
}

}  // namespace
}  // namespace navbed::map
