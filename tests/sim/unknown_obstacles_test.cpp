#include "sim/unknown_obstacles.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <queue>

namespace navbed::sim {
namespace {

// An independent reachability check (BFS written here, no corner cutting).
bool Reachable(const map::OccupancyGrid& grid, Cell from, Cell to) {
  std::vector<char> seen(grid.cell_count(), 0);
  std::queue<Cell> queue;
  queue.push(from);
  seen[grid.Index(from)] = 1;
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop();
    if (c == to) return true;
    for (int di = -1; di <= 1; ++di) {
      for (int dj = -1; dj <= 1; ++dj) {
        const Cell n{c.i + di, c.j + dj};
        if ((di == 0 && dj == 0) || grid.IsBlocked(n) || seen[grid.Index(n)]) continue;
        if (di && dj && (grid.IsBlocked(Cell{c.i + di, c.j}) || grid.IsBlocked(Cell{c.i, c.j + dj}))) continue;
        seen[grid.Index(n)] = 1;
        queue.push(n);
      }
    }
  }
  return false;
}

// Over 1000 seeds on a corridor map whose path passes a one-cell gap: the placed cells lie on
// the path, keep their gaps, and never block every path to the goal.
TEST(PlaceOnPath, NeverSealsTheGoalOffOver1000Seeds) {
  map::OccupancyGrid grid(20, 5, 1.0);
  for (int j = 0; j < 5; ++j) {
    if (j != 2) grid.SetBlocked(Cell{10, j}, true);  // a wall with one gap at (10, 2)
  }
  std::vector<Cell> path;
  for (int i = 0; i < 20; ++i) path.push_back(Cell{i, 2});
  int placed_total = 0;
  for (std::uint64_t seed = 1; seed <= 1000; ++seed) {
    Rng rng = Rng::ForStream(seed, "unknown_obstacles");
    const std::vector<Cell> cells = PlaceOnPath(grid, path, UnknownPlacement{3, 2}, rng);
    map::OccupancyGrid blocked = grid;
    for (const Cell c : cells) {
      ASSERT_NE(std::find(path.begin(), path.end(), c), path.end());
      ASSERT_GE(std::max(std::abs(c.i - 0), std::abs(c.j - 2)), 2);
      ASSERT_GE(std::max(std::abs(c.i - 19), std::abs(c.j - 2)), 2);
      blocked.SetBlocked(c, true);
    }
    for (std::size_t a = 0; a < cells.size(); ++a) {
      for (std::size_t b = a + 1; b < cells.size(); ++b) {
        ASSERT_GE(std::max(std::abs(cells[a].i - cells[b].i), std::abs(cells[a].j - cells[b].j)), 2);
      }
    }
    ASSERT_TRUE(Reachable(blocked, Cell{0, 2}, Cell{19, 2})) << seed;
    ASSERT_EQ(std::find(cells.begin(), cells.end(), Cell{10, 2}), cells.end()) << seed;
    placed_total += static_cast<int>(cells.size());
  }
  EXPECT_EQ(placed_total, 3000);  // there is always room for three
}

}  // namespace
}  // namespace navbed::sim
