#include "map/distance_field.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "map/test_grids.hpp"

namespace navbed::map {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Brute force, written from the geometry alone: the distance from point p to the nearest
// blocked square, and (when the outside is blocked) to the grid's rectangle boundary.
double BruteDistance(const OccupancyGrid& grid, const Vec2& p, bool outside_is_blocked) {
  const double res = grid.resolution_m();
  double best = kInf;
  for (int j = 0; j < grid.height(); ++j) {
    for (int i = 0; i < grid.width(); ++i) {
      if (!grid.IsBlocked(Cell{i, j})) continue;
      const Vec2 lo = grid.origin_m() + Vec2(i * res, j * res);
      const Vec2 hi = lo + Vec2(res, res);
      const double dx = std::max({lo.x() - p.x(), p.x() - hi.x(), 0.0});
      const double dy = std::max({lo.y() - p.y(), p.y() - hi.y(), 0.0});
      best = std::min(best, std::hypot(dx, dy));
    }
  }
  if (outside_is_blocked) {
    const Vec2 lo = grid.origin_m();
    const Vec2 hi = lo + Vec2(grid.width() * res, grid.height() * res);
    best = std::min({best, p.x() - lo.x(), hi.x() - p.x(), p.y() - lo.y(), hi.y() - p.y()});
  }
  return best;
}

// On 200 random grids up to 64x64, with random resolution, origin and density, the field
// equals the brute-force distance at every cell centre to 1e-9, with the border open or closed.
TEST(DistanceField, EqualsBruteForceOnRandomGrids) {
  Rng rng(2024);
  for (int trial = 0; trial < 200; ++trial) {
    const int width = static_cast<int>(rng.UniformInt(1, 64));
    const int height = static_cast<int>(rng.UniformInt(1, 64));
    const double density = rng.Uniform(0.0, 0.5) * (trial % 10 == 0 ? 0.0 : 1.0);
    const OccupancyGrid grid = testing::RandomGrid(rng, width, height, density, rng.Uniform(0.05, 2.0));
    for (const bool closed : {true, false}) {
      const DistanceField field(grid, DistanceFieldOptions{closed});
      for (int j = 0; j < height; ++j) {
        for (int i = 0; i < width; ++i) {
          const double expected = BruteDistance(grid, grid.CellCenter(Cell{i, j}), closed);
          const double actual = field.Distance(Cell{i, j});
          if (std::isinf(expected)) {
            ASSERT_TRUE(std::isinf(actual)) << trial << " " << i << "," << j;
          } else {
            ASSERT_NEAR(actual, expected, 1e-9)
                << "trial " << trial << " cell " << i << "," << j << " closed " << closed;
          }
        }
      }
    }
  }
}

// A map subdivided into finer cells (the rolling window's fine map) has rows of long runs of
// equal values, where the row pass takes only the runs' edges: on 100 random coarse grids
// subdivided 2 to 9 times, the field still equals the brute force at every cell.
TEST(DistanceField, EqualsBruteForceOnSubdividedGrids) {
  Rng rng(31);
  for (int trial = 0; trial < 100; ++trial) {
    const int n = static_cast<int>(rng.UniformInt(2, 9));
    const OccupancyGrid coarse =
        testing::RandomGrid(rng, static_cast<int>(rng.UniformInt(1, 8)),
                            static_cast<int>(rng.UniformInt(1, 8)), rng.Uniform(0.0, 0.4), 1.0);
    OccupancyGrid grid(coarse.width() * n, coarse.height() * n, 1.0 / n, Vec2::Zero());
    for (int j = 0; j < grid.height(); ++j) {
      for (int i = 0; i < grid.width(); ++i)
        grid.SetBlocked(Cell{i, j}, coarse.IsBlocked(Cell{i / n, j / n}));
    }
    for (const bool closed : {true, false}) {
      const DistanceField field(grid, DistanceFieldOptions{closed});
      for (int j = 0; j < grid.height(); ++j) {
        for (int i = 0; i < grid.width(); ++i) {
          const double expected = BruteDistance(grid, grid.CellCenter(Cell{i, j}), closed);
          const double actual = field.Distance(Cell{i, j});
          if (std::isinf(expected)) {
            ASSERT_TRUE(std::isinf(actual)) << trial << " " << i << "," << j;
          } else {
            ASSERT_NEAR(actual, expected, 1e-9) << "trial " << trial << " cell " << i << "," << j;
          }
        }
      }
    }
  }
}

// The field made from the coarse grid's cells (ComputeSubdivided) is the fine grid's to the bit,
// open or closed, capped or not, and Subdivide is the fine grid built cell by cell: on 150
// random coarse grids (some empty, some full) subdivided 1 to 9 times.
TEST(DistanceField, MadeFromTheCoarseCellsIsTheSubdividedGridsToTheBit) {
  Rng rng(77);
  for (int trial = 0; trial < 150; ++trial) {
    const int n = static_cast<int>(rng.UniformInt(1, 9));
    const double density = trial % 15 == 0 ? 0.0 : trial % 15 == 1 ? 1.0 : rng.Uniform(0.0, 0.4);
    const OccupancyGrid coarse = testing::RandomGrid(rng, static_cast<int>(rng.UniformInt(1, 12)),
                                                     static_cast<int>(rng.UniformInt(1, 12)),
                                                     density, rng.Uniform(0.1, 2.0));
    OccupancyGrid grid(coarse.width() * n, coarse.height() * n, coarse.resolution_m() / n,
                       coarse.origin_m());
    for (int j = 0; j < grid.height(); ++j) {
      for (int i = 0; i < grid.width(); ++i)
        grid.SetBlocked(Cell{i, j}, coarse.IsBlocked(Cell{i / n, j / n}));
    }
    ASSERT_EQ(Subdivide(coarse, n), grid) << trial;
    for (const bool closed : {true, false}) {
      for (const double cap : {kInf, rng.Uniform(0.0, 2.0) * coarse.resolution_m()}) {
        const DistanceFieldOptions options{closed, cap};
        DistanceField from_coarse;
        from_coarse.ComputeSubdivided(coarse, n, options);
        const DistanceField fine(grid, options);
        ASSERT_EQ(from_coarse.width(), fine.width());
        ASSERT_EQ(from_coarse.height(), fine.height());
        ASSERT_EQ(from_coarse.distances_m(), fine.distances_m())
            << "trial " << trial << " n " << n << " closed " << closed << " cap " << cap;
      }
    }
  }
}

// A capped field: on random grids (sparse ones too, where the cap leaves most of the row
// pass out), every cell within the cap reads the brute-force distance and every other +inf.
TEST(DistanceField, ACappedFieldIsExactUpToItsCapAndInfiniteBeyond) {
  Rng rng(77);
  for (int trial = 0; trial < 200; ++trial) {
    const int width = static_cast<int>(rng.UniformInt(1, 64));
    const int height = static_cast<int>(rng.UniformInt(1, 64));
    const double res = rng.Uniform(0.05, 1.0);
    const OccupancyGrid grid = testing::RandomGrid(rng, width, height, rng.Uniform(0.0, 0.1), res);
    const double cap = rng.Uniform(0.0, 10.0) * res;
    for (const bool closed : {true, false}) {
      const DistanceField field(grid, DistanceFieldOptions{closed, cap});
      for (int j = 0; j < height; ++j) {
        for (int i = 0; i < width; ++i) {
          const double expected = BruteDistance(grid, grid.CellCenter(Cell{i, j}), closed);
          const double actual = field.Distance(Cell{i, j});
          if (expected > cap + 1e-9) {
            ASSERT_TRUE(std::isinf(actual)) << trial << " " << i << "," << j << " " << expected;
          } else if (expected >= cap - 1e-9) {  // at the cap itself: either
            ASSERT_TRUE(std::isinf(actual) || std::abs(actual - expected) <= 1e-9) << trial;
          } else {
            ASSERT_NEAR(actual, expected, 1e-9) << "trial " << trial << " cell " << i << "," << j;
          }
        }
      }
    }
  }
}

// The shared field: one object for equal grids and options, another for a grid that differs
// in one cell or for other options, and each equal to the brute force.
TEST(SharedDistanceField, OneFieldPerGridAndOptions) {
  Rng rng(77);
  const OccupancyGrid grid = testing::RandomGrid(rng, 40, 30, 0.2, 0.1);
  OccupancyGrid other = grid;
  other.SetBlocked(Cell{5, 5}, !grid.IsBlocked(Cell{5, 5}));
  const auto a = SharedDistanceField(grid);
  EXPECT_EQ(SharedDistanceField(OccupancyGrid(grid)).get(), a.get());
  const auto b = SharedDistanceField(other);
  const auto open = SharedDistanceField(grid, DistanceFieldOptions{false});
  EXPECT_NE(b.get(), a.get());
  EXPECT_NE(open.get(), a.get());
  for (int j = 0; j < grid.height(); ++j) {
    for (int i = 0; i < grid.width(); ++i) {
      const Cell c{i, j};
      ASSERT_NEAR(a->Distance(c), BruteDistance(grid, grid.CellCenter(c), true), 1e-9);
      ASSERT_NEAR(b->Distance(c), BruteDistance(other, other.CellCenter(c), true), 1e-9);
      const double open_expected = BruteDistance(grid, grid.CellCenter(c), false);
      if (std::isinf(open_expected)) {
        ASSERT_TRUE(std::isinf(open->Distance(c)));
      } else {
        ASSERT_NEAR(open->Distance(c), open_expected, 1e-9);
      }
    }
  }
}

// Hand-checked values: half a cell next to a wall, and the corner distance sqrt(2)/2.
TEST(DistanceField, KnownValuesNextToWallsAndCorners) {
  const OccupancyGrid grid = testing::GridFromRows({".....", ".....", "..#..", ".....", "....."}, 0.1);
  const DistanceField field(grid, DistanceFieldOptions{false});
  EXPECT_DOUBLE_EQ(field.Distance(Cell{2, 2}), 0.0);
  EXPECT_NEAR(field.Distance(Cell{3, 2}), 0.05, 1e-12);
  EXPECT_NEAR(field.Distance(Cell{3, 3}), 0.1 * std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(field.Distance(Cell{4, 0}), 0.1 * std::hypot(1.5, 1.5), 1e-12);
  const DistanceField closed(grid);
  EXPECT_NEAR(closed.Distance(Cell{4, 0}), 0.05, 1e-12);
}

// Inflation blocks exactly the cells whose centre lies closer than the radius to a blocked
// square (brute force), on random grids and radii.
TEST(Inflate, MatchesBruteForce) {
  Rng rng(99);
  for (int trial = 0; trial < 100; ++trial) {
    const int width = static_cast<int>(rng.UniformInt(1, 40));
    const int height = static_cast<int>(rng.UniformInt(1, 40));
    const OccupancyGrid grid = testing::RandomGrid(rng, width, height, rng.Uniform(0.0, 0.2), 0.25);
    const double radius = rng.Uniform(0.0, 1.5);
    const OccupancyGrid inflated = Inflate(grid, radius);
    for (int j = 0; j < height; ++j) {
      for (int i = 0; i < width; ++i) {
        const Cell c{i, j};
        const bool expected =
            grid.IsBlocked(c) || BruteDistance(grid, grid.CellCenter(c), true) < radius;
        ASSERT_EQ(inflated.IsBlocked(c), expected) << trial << " " << i << "," << j;
      }
    }
  }
}

// PointClearance equals the brute force at random points, capped at the search radius.
TEST(PointClearance, MatchesBruteForceAtRandomPoints) {
  Rng rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const OccupancyGrid grid = testing::RandomGrid(rng, 30, 20, 0.1, 0.5);
    for (int k = 0; k < 50; ++k) {
      const Vec2 p = grid.origin_m() + Vec2(rng.Uniform(0, 15), rng.Uniform(0, 10));
      const double cap = rng.Uniform(0.1, 3.0);
      ASSERT_NEAR(PointClearance(grid, p, cap), std::min(cap, BruteDistance(grid, p, true)), 1e-12);
    }
  }
}

// With the grid's field the search skips the cells the field proves free and stops where it
// proves the nearest lies: the same value to the bit as the search of every cell, on random
// grids at random points (some off the grid, some on cell edges) and search radii.
TEST(PointClearance, WithAFieldMatchesTheFullSearchBitForBit) {
  Rng rng(11);
  for (int trial = 0; trial < 60; ++trial) {
    const int width = static_cast<int>(rng.UniformInt(1, 60));
    const int height = static_cast<int>(rng.UniformInt(1, 60));
    const double res = rng.Uniform(0.02, 0.5);
    const OccupancyGrid grid = testing::RandomGrid(rng, width, height, rng.Uniform(0.0, 0.15), res);
    const DistanceField field(grid);
    for (int k = 0; k < 200; ++k) {
      Vec2 local(rng.Uniform(-2.0, width + 2.0), rng.Uniform(-2.0, height + 2.0));
      if (k % 4 == 0) local.x() = std::round(local.x());  // on a vertical cell edge
      const Vec2 p = grid.origin_m() + res * local;
      const double cap = rng.Uniform(0.0, 0.7 * res * std::max(width, height));
      const double full = PointClearance(grid, p, cap);
      ASSERT_EQ(PointClearance(grid, field, p, cap), full) << trial << " " << k;
      ASSERT_NEAR(full, std::min(cap, std::max(0.0, BruteDistance(grid, p, true))), 1e-12);
    }
  }
}

}  // namespace
}  // namespace navbed::map
