#include "map/rectangles.hpp"

#include <gtest/gtest.h>

#include "map/map_io.hpp"
#include "map/test_grids.hpp"

namespace navbed::map {
namespace {

// Paints the rectangles and checks they are disjoint and cover exactly the blocked cells.
void ExpectExactCover(const OccupancyGrid& grid, const std::vector<CellRect>& rects) {
  std::vector<int> cover(grid.cell_count(), 0);
  for (const CellRect& r : rects) {
    ASSERT_LT(r.i0, r.i1);
    ASSERT_LT(r.j0, r.j1);
    for (int j = r.j0; j < r.j1; ++j) {
      for (int i = r.i0; i < r.i1; ++i) ++cover[grid.Index(Cell{i, j})];
    }
  }
  for (std::size_t k = 0; k < cover.size(); ++k) {
    ASSERT_EQ(cover[k], grid.cells()[k] ? 1 : 0) << "cell " << k;
  }
}

// On random grids and on a benchmark map the rectangles tile the blocked cells exactly.
TEST(MergeBlockedCells, CoversExactlyTheBlockedCells) {
  Rng rng(12);
  for (int trial = 0; trial < 100; ++trial) {
    const OccupancyGrid grid = testing::RandomGrid(rng, static_cast<int>(rng.UniformInt(1, 60)),
                                                   static_cast<int>(rng.UniformInt(1, 60)),
                                                   rng.Uniform(0.0, 1.0), 1.0);
    ExpectExactCover(grid, MergeBlockedCells(grid));
  }
  const OccupancyGrid maze = LoadMovingAiMap(std::string(NAVBED_SOURCE_DIR) +
                                             "/assets/maps/movingai/maze512-1-0.map");
  const std::vector<CellRect> rects = MergeBlockedCells(maze);
  ExpectExactCover(maze, rects);
  EXPECT_LT(rects.size(), maze.BlockedCount() / 2);  // merging must pay off on a maze
}

// A solid block becomes one rectangle; an L becomes two.
TEST(MergeBlockedCells, MergesSolidShapes) {
  const OccupancyGrid block = testing::GridFromRows({"....", ".##.", ".##.", "...."});
  ASSERT_EQ(MergeBlockedCells(block).size(), 1u);
  EXPECT_EQ(MergeBlockedCells(block)[0].area(), 4);
  const OccupancyGrid ell = testing::GridFromRows({"#...", "#...", "###."});
  EXPECT_EQ(MergeBlockedCells(ell).size(), 2u);
}

}  // namespace
}  // namespace navbed::map
