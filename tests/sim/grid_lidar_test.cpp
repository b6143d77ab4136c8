#include "sim/grid_lidar.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/angles.hpp"
#include "core/rng.hpp"
#include "map/block_grid.hpp"
#include "map/distance_field.hpp"

namespace navbed::sim {
namespace {

// A w x h grid whose cells are each blocked with probability `blocked`, drawn row by row.
map::OccupancyGrid RandomGrid(int w, int h, double resolution_m, const Vec2& origin_m,
                              double blocked, Rng& rng) {
  map::OccupancyGrid grid(w, h, resolution_m, origin_m);
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) grid.SetBlocked(Cell{i, j}, rng.Bernoulli(blocked));
  }
  return grid;
}

// A wall along a known line: every beam that hits it reads the analytic range within 1e-6 m.
TEST(CastRay, WallAtAKnownDistanceGivesTheAnalyticRange) {
  map::OccupancyGrid grid(100, 100, 0.05);  // 5 m x 5 m
  for (int j = 0; j < 100; ++j) grid.SetBlocked(Cell{80, j}, true);  // wall face at x = 4.0 m
  const Vec2 origin(1.234, 2.5);
  for (int k = -60; k <= 60; ++k) {
    const double angle = DegToRad(k);
    const double expected = (4.0 - origin.x()) / std::cos(angle);
    const double range = CastRay(grid, origin, angle, 10.0);
    if (expected < 10.0 && std::abs(origin.y() + expected * std::sin(angle) - 2.5) < 2.49) {
      EXPECT_NEAR(range, expected, 1e-6) << k;
    }
  }
}

// The border is closed: a ray in an empty grid stops at the edge; the range cap applies.
TEST(CastRay, StopsAtTheBorderAndAtTheMaximumRange) {
  const map::OccupancyGrid grid(10, 10, 1.0);
  EXPECT_NEAR(CastRay(grid, Vec2(2.5, 5.0), 0.0, 20.0), 7.5, 1e-12);
  EXPECT_NEAR(CastRay(grid, Vec2(2.5, 5.0), kPi, 20.0), 2.5, 1e-12);
  EXPECT_NEAR(CastRay(grid, Vec2(2.5, 5.0), 0.0, 3.0), 3.0, 1e-12);
  EXPECT_NEAR(CastRay(grid, Vec2(5.0, 5.0), kPi / 4, 20.0), 5.0 * std::sqrt(2.0), 1e-9);
}

// Circles and boxes: the analytic distances, from outside and from inside.
TEST(CastRay, CirclesAndBoxes) {
  const map::OccupancyGrid grid(20, 20, 1.0);
  const std::vector<CircleShape> circles{{Vec2(10.0, 5.0), 1.0}};
  EXPECT_NEAR(CastRay(grid, Vec2(2.0, 5.0), 0.0, 20.0, circles), 7.0, 1e-12);
  EXPECT_NEAR(CastRay(grid, Vec2(10.0, 5.0), 0.0, 20.0, circles), 0.0, 1e-12);
  const std::vector<BoxShape> boxes{{Vec2(10.0, 10.0), Vec2(1.0, 0.5), kPi / 2}};  // rotated
  EXPECT_NEAR(CastRay(grid, Vec2(2.0, 10.0), 0.0, 20.0, {}, boxes), 7.5, 1e-12);
  EXPECT_NEAR(CastRay(grid, Vec2(10.0, 2.0), kPi / 2, 20.0, {}, boxes), 7.0, 1e-12);
}

// Random rays on a random grid agree with a fine brute-force march (1e-4 m steps).
TEST(CastRay, MatchesFineMarchingOnRandomGrids) {
  Rng rng(4);
  const map::OccupancyGrid grid = RandomGrid(30, 30, 0.1, Vec2::Zero(), 0.1, rng);
  for (int k = 0; k < 200; ++k) {
    const Vec2 origin(rng.Uniform(0.1, 2.9), rng.Uniform(0.1, 2.9));
    if (grid.IsBlocked(*grid.CellContaining(origin))) continue;
    const double angle = rng.Uniform(-kPi, kPi);
    const Vec2 d(std::cos(angle), std::sin(angle));
    double t = 0.0;
    while (t < 5.0) {
      const auto cell = grid.CellContaining(origin + t * d);
      if (!cell || grid.IsBlocked(*cell)) break;
      t += 1e-4;
    }
    EXPECT_NEAR(CastRay(grid, origin, angle, 5.0), std::min(t, 5.0), 1.5e-4) << k;
  }
}

// Crossing empty blocks a block at a time gives the walk's range to the bit: sparse and dense
// random grids, origins in free space, inside obstacles and off the grid, short and long
// maximum ranges, circles and boxes too.
TEST(CastRay, WithBlocksIsTheWalkToTheBit) {
  Rng rng(8);
  for (int trial = 0; trial < 40; ++trial) {
    const int w = 10 + static_cast<int>(rng.Uniform(0.0, 150.0));
    const int h = 10 + static_cast<int>(rng.Uniform(0.0, 150.0));
    const double blocked = trial % 3 == 0 ? 0.002 : rng.Uniform(0.0, 0.3);
    const map::OccupancyGrid grid =
        RandomGrid(w, h, trial % 2 ? 0.05 : 0.5, Vec2(-1.3, 0.7), blocked, rng);
    const map::BlockGrid blocks(grid);
    const Vec2 size = grid.resolution_m() * Vec2(w, h);
    const std::vector<CircleShape> circles{{grid.origin_m() + 0.5 * size, 0.3}};
    const std::vector<BoxShape> boxes{{grid.origin_m() + 0.25 * size, Vec2(0.2, 0.4), 0.3}};
    for (int k = 0; k < 500; ++k) {
      const Vec2 origin = grid.origin_m() + Vec2(rng.Uniform(-0.1, 1.1) * size.x(),
                                                 rng.Uniform(-0.1, 1.1) * size.y());
      const double angle = rng.Uniform(-kPi, kPi);
      const double max_range = rng.Uniform(0.1, 1.5) * size.norm();
      const double walked = CastRay(grid, origin, angle, max_range, circles, boxes);
      const double by_blocks = CastRay(grid, origin, angle, max_range, circles, boxes, &blocks);
      ASSERT_EQ(walked, by_blocks) << "trial " << trial << ", ray " << k;
    }
  }
}

// A walk that starts at the origin's clearance (a lower bound of it: the distance field's
// lookup, the lidar's case, and the exact distance) gives the walk from the origin's range to
// the bit: sparse and dense random grids, free origins, every direction of a 720-beam scan.
TEST(CastRay, FromTheOriginsClearanceIsTheWalkToTheBit) {
  Rng rng(9);
  int leaps = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const int w = 40 + static_cast<int>(rng.Uniform(0.0, 200.0));
    const int h = 40 + static_cast<int>(rng.Uniform(0.0, 200.0));
    const double blocked = trial % 3 == 0 ? 0.002 : rng.Uniform(0.0, 0.1);
    const map::OccupancyGrid grid =
        RandomGrid(w, h, trial % 2 ? 0.05 : 0.02, Vec2(-1.3, 0.7), blocked, rng);
    const map::BlockGrid blocks(grid);
    const map::DistanceField field(grid);
    const Vec2 size = grid.resolution_m() * Vec2(w, h);
    for (int k = 0; k < 30; ++k) {
      const Vec2 origin = grid.origin_m() +
                          Vec2(rng.Uniform(0.0, 1.0) * size.x(), rng.Uniform(0.0, 1.0) * size.y());
      if (grid.IsBlocked(*grid.CellContaining(origin))) continue;
      const double bound = map::FieldLowerBound(grid, field, origin, 0.0);
      const double exact = map::PointClearance(grid, origin, size.norm());
      ASSERT_LE(bound, exact);
      leaps += bound >= 2.0 * grid.resolution_m();
      const double max_range = rng.Uniform(0.5, 1.5) * size.norm();
      for (int b = 0; b < 720; ++b) {
        const double angle = -kPi + 2.0 * kPi * b / 720.0;
        const Vec2 direction(std::cos(angle), std::sin(angle));
        const double walked = CastRayAlong(grid, origin, direction, max_range, {}, {}, &blocks);
        for (const double clear : {bound, exact}) {
          ASSERT_EQ(walked,
                    CastRayAlong(grid, origin, direction, max_range, {}, {}, &blocks, clear))
              << "trial " << trial << ", origin " << k << ", beam " << b << ", clear " << clear;
        }
      }
    }
  }
  EXPECT_GT(leaps, 100);  // most origins leapt (a test of something)
}

}  // namespace
}  // namespace navbed::sim
