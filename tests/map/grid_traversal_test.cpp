// The one grid walk (map/grid_traversal.hpp): the cells a ray passes through against a fine
// sampling of the ray, and a walk started part way along as the suffix of the whole walk.

#include "map/grid_traversal.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "core/angles.hpp"
#include "core/rng.hpp"

namespace navbed::map {
namespace {

using Visits = std::vector<std::pair<Cell, double>>;

Visits Walk(const OccupancyGrid& grid, const Vec2& origin, const Vec2& direction, double max_m,
            double from_m) {
  Visits visits;
  TraverseRay(
      grid, origin, direction, max_m,
      [&](Cell c, double t) {
        visits.emplace_back(c, t);
        return true;
      },
      from_m);
  return visits;
}

// Every cell a fine sampling of the ray lands in is visited, in the order the samples meet
// them, and each cell's entry distance is where the samples first land in it (within the
// sampling step).
TEST(TraverseRay, VisitsTheCellsTheRayPassesThroughInOrder) {
  Rng rng(3);
  const OccupancyGrid grid(20, 20, 0.25, Vec2(-1.0, 2.0));
  for (int k = 0; k < 200; ++k) {
    const Vec2 origin(rng.Uniform(-2.0, 5.0), rng.Uniform(1.0, 8.0));
    const double angle = rng.Uniform(-kPi, kPi);
    const Vec2 d(std::cos(angle), std::sin(angle));
    const Visits visits = Walk(grid, origin, d, 4.0, 0.0);
    std::size_t at = 0;
    for (double t = 0.0; t <= 4.0; t += 1e-4) {
      const Vec2 p = (origin + t * d - grid.origin_m()) / grid.resolution_m();
      const Cell c{static_cast<int>(std::floor(p.x())), static_cast<int>(std::floor(p.y()))};
      while (at < visits.size() && !(visits[at].first == c)) ++at;
      ASSERT_LT(at, visits.size()) << "ray " << k << " misses the cell at t = " << t;
      EXPECT_LE(visits[at].second, t + 1e-9);
    }
  }
}

// A walk from part way along visits, after its first cell, exactly the whole walk's cells
// entered beyond that point, with the same distances to the bit; its first cell is the one the
// whole walk is in there.
TEST(TraverseRay, AWalkFromPartWayIsTheSuffixOfTheWholeWalk) {
  Rng rng(5);
  const OccupancyGrid grid(40, 40, 0.05, Vec2(0.3, -0.2));
  for (int k = 0; k < 2000; ++k) {
    const Vec2 origin(rng.Uniform(0.0, 2.5), rng.Uniform(-0.5, 2.0));
    const double angle = rng.Uniform(-kPi, kPi);
    const Vec2 d(std::cos(angle), std::sin(angle));
    const double from = rng.Uniform(0.0, 2.5);
    const Visits whole = Walk(grid, origin, d, 3.0, 0.0);
    const Visits part = Walk(grid, origin, d, 3.0, from);
    std::size_t first = 0;  // the whole walk's cell at `from`
    while (first + 1 < whole.size() && whole[first + 1].second <= from) ++first;
    ASSERT_EQ(part.size(), whole.size() - first) << "ray " << k;
    EXPECT_TRUE(part[0].first == whole[first].first) << "ray " << k;
    for (std::size_t n = 1; n < part.size(); ++n) {
      ASSERT_TRUE(part[n].first == whole[first + n].first) << "ray " << k << ", cell " << n;
      ASSERT_EQ(part[n].second, whole[first + n].second) << "ray " << k << ", cell " << n;
    }
  }
}

}  // namespace
}  // namespace navbed::map
