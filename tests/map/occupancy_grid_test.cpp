// OccupancyGrid's copies: they share their cells until one is edited (copy on write), each
// edit seen by its own grid alone, in one thread or several.

#include "map/occupancy_grid.hpp"

#include <gtest/gtest.h>

#include <thread>
#include <utility>
#include <vector>

namespace navbed::map {
namespace {

OccupancyGrid Striped() {
  OccupancyGrid grid(8, 5, 0.5, Vec2(-1.0, 2.0));
  for (int i = 0; i < 8; i += 2) grid.SetBlocked(Cell{i, 2}, true);
  return grid;
}

TEST(OccupancyGrid, CopiesShareTheirCellsUntilOneIsEdited) {
  const OccupancyGrid original = Striped();
  OccupancyGrid copy = original;
  EXPECT_EQ(copy.cells().data(), original.cells().data());  // shared, not copied
  EXPECT_TRUE(copy == original);
  copy.SetBlocked(Cell{1, 2}, true);
  EXPECT_NE(copy.cells().data(), original.cells().data());
  EXPECT_TRUE(copy.IsBlocked(Cell{1, 2}));
  EXPECT_FALSE(original.IsBlocked(Cell{1, 2}));  // the original keeps its cells
  EXPECT_EQ(original.BlockedCount(), 4u);
  EXPECT_EQ(copy.BlockedCount(), 5u);
  EXPECT_FALSE(copy == original);
  // The edited copy owns its cells now: further edits write them in place.
  const std::uint8_t* own = copy.cells().data();
  copy.SetBlocked(Cell{1, 2}, false);
  EXPECT_EQ(copy.cells().data(), own);
  EXPECT_TRUE(copy == original);  // equal cells in two buffers
}

TEST(OccupancyGrid, AnAssignedGridSharesAndAMovedFromOneIsEmpty) {
  OccupancyGrid a = Striped();
  OccupancyGrid b(3, 3, 1.0);
  b = a;
  EXPECT_EQ(b.cells().data(), a.cells().data());
  a.SetBlocked(Cell{0, 0}, true);  // a is no longer the one owner: it copies first
  EXPECT_FALSE(b.IsBlocked(Cell{0, 0}));
  const std::uint8_t* cells = a.cells().data();
  OccupancyGrid moved = std::move(a);
  EXPECT_EQ(moved.cells().data(), cells);
  EXPECT_TRUE(moved.IsBlocked(Cell{0, 0}));
  EXPECT_EQ(a.width(), 0);  // NOLINT(bugprone-use-after-move): the documented state
  EXPECT_EQ(a.cell_count(), 0u);
  EXPECT_TRUE(a.cells().empty());
  EXPECT_TRUE(a.IsBlocked(Cell{0, 0}));  // outside a 0x0 grid
  EXPECT_TRUE(a == OccupancyGrid());
}

TEST(OccupancyGrid, CopiesEditedInOtherThreadsLeaveTheSharedCellsAlone) {
  const OccupancyGrid original = Striped();
  std::vector<OccupancyGrid> edited(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      OccupancyGrid mine = original;
      for (int i = 0; i < 8; ++i) mine.SetBlocked(Cell{i, t}, true);
      edited[static_cast<std::size_t>(t)] = std::move(mine);
    });
  }
  for (std::thread& thread : threads) thread.join();
  EXPECT_TRUE(original == Striped());
  for (int t = 0; t < 4; ++t) {
    for (int i = 0; i < 8; ++i) {
      EXPECT_TRUE(edited[static_cast<std::size_t>(t)].IsBlocked(Cell{i, t}));
      EXPECT_EQ(edited[static_cast<std::size_t>(t)].IsBlocked(Cell{i, (t + 1) % 5}),
                (t + 1) % 5 == 2 && i % 2 == 0);
    }
  }
}

}  // namespace
}  // namespace navbed::map
