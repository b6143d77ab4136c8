// ReachableCells (map/connectivity.hpp) against a brute force that takes the rule as written:
// a breadth-first search of 8-connected steps, a diagonal only when both orthogonal
// neighbours are free, from the start (reachable even when blocked).

#include "map/connectivity.hpp"

#include <gtest/gtest.h>

#include <deque>

#include "core/rng.hpp"
#include "test_grids.hpp"

namespace navbed::map {
namespace {

std::vector<std::uint8_t> BruteForceReachable(const OccupancyGrid& grid, Cell start) {
  std::vector<std::uint8_t> reached(grid.cell_count(), 0);
  std::deque<Cell> queue{start};
  reached[grid.Index(start)] = 1;
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    for (int di = -1; di <= 1; ++di) {
      for (int dj = -1; dj <= 1; ++dj) {
        const Cell next{c.i + di, c.j + dj};
        if ((di == 0 && dj == 0) || grid.IsBlocked(next) || reached[grid.Index(next)]) continue;
        const bool cuts =
            di != 0 && dj != 0 &&
            (grid.IsBlocked(Cell{c.i + di, c.j}) || grid.IsBlocked(Cell{c.i, c.j + dj}));
        if (cuts) continue;
        reached[grid.Index(next)] = 1;
        queue.push_back(next);
      }
    }
  }
  return reached;
}

TEST(ReachableCells, EqualsTheBruteForceOnRandomGrids) {
  Rng rng(20261221);
  for (int trial = 0; trial < 400; ++trial) {
    const int w = 1 + static_cast<int>(rng.Uniform(0.0, 60.0));
    const int h = 1 + static_cast<int>(rng.Uniform(0.0, 60.0));
    const OccupancyGrid grid = testing::RandomGrid(rng, w, h, rng.Uniform(0.0, 0.6), 0.1);
    const Cell start{static_cast<int>(rng.Uniform(0.0, w)), static_cast<int>(rng.Uniform(0.0, h))};
    ASSERT_EQ(ReachableCells(grid, start), BruteForceReachable(grid, start))
        << "trial " << trial << ", " << w << " x " << h << ", start blocked "
        << grid.IsBlocked(start);
  }
}

TEST(ReachableCells, DiagonalsThroughACornerAreNotSteps) {
  // Two free cells touching only at a corner: neither reaches the other.
  const OccupancyGrid grid = testing::GridFromRows({".#", "#."});
  const std::vector<std::uint8_t> reached = ReachableCells(grid, Cell{0, 1});
  EXPECT_EQ(reached[grid.Index(Cell{0, 1})], 1);
  EXPECT_EQ(reached[grid.Index(Cell{1, 0})], 0);
}

TEST(ReachableCells, ABlockedStartReachesItsFreeNeighboursRegions) {
  const OccupancyGrid grid = testing::GridFromRows({"...", "###", "#.#"});
  // The start (1, 1) is blocked: the row above is reached through its neighbour above; the
  // free cell below is reached too; no other blocked cell is.
  const std::vector<std::uint8_t> reached = ReachableCells(grid, Cell{1, 1});
  int count = 0;
  for (std::uint8_t r : reached) count += r;
  EXPECT_EQ(count, 5);
  EXPECT_EQ(reached[grid.Index(Cell{0, 1})], 0);
}

}  // namespace
}  // namespace navbed::map
