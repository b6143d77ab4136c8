// The two-level ray walk (map/block_grid.hpp) against the cell walk it shortens: the same
// first blocked cell's entry distance to the bit, on random grids of every density, from
// random origins and from origins and directions on the lattice (rays along grid lines and
// through block corners, where the walk's tie rule decides), and from part way along.

#include "map/block_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/angles.hpp"
#include "core/rng.hpp"
#include "map/grid_traversal.hpp"

namespace navbed::map {
namespace {

// The first blocked cell's entry distance by the cell walk: what FirstBlocked must equal.
double WalkedFirstBlocked(const OccupancyGrid& grid, const Vec2& origin, const Vec2& direction,
                          double max_m, double from_m) {
  double range = std::numeric_limits<double>::infinity();
  TraverseRay(
      grid, origin, direction, max_m,
      [&](Cell c, double t) {
        if (!grid.IsBlocked(c)) return true;
        range = t;
        return false;
      },
      from_m);
  return range;
}

OccupancyGrid RandomGrid(Rng& rng, int trial) {
  const int w = 1 + static_cast<int>(rng.Uniform(0.0, 120.0));
  const int h = 1 + static_cast<int>(rng.Uniform(0.0, 120.0));
  OccupancyGrid grid(w, h, trial % 2 ? 0.05 : 0.5, Vec2(-1.3, 0.7));
  const double blocked = trial % 3 == 0 ? 0.0005 : rng.Uniform(0.0, 0.1);
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) grid.SetBlocked(Cell{i, j}, rng.Bernoulli(blocked));
  }
  return grid;
}

// A block (and a fine block) is empty exactly when none of its cells is blocked, the outside
// blocked.
TEST(BlockGrid, MarksTheBlocksThatHoldABlockedCell) {
  Rng rng(2);
  for (int trial = 0; trial < 20; ++trial) {
    const OccupancyGrid grid = RandomGrid(rng, trial);
    const BlockGrid blocks(grid);
    ASSERT_TRUE(blocks.Covers(grid));
    for (const int shift : {BlockGrid::kShift, BlockGrid::kFineShift}) {
      const int side = 1 << shift;
      const int across = blocks.width() << (BlockGrid::kShift - shift);
      const int up = blocks.height() << (BlockGrid::kShift - shift);
      for (int bj = -1; bj <= up; ++bj) {
        for (int bi = -1; bi <= across; ++bi) {
          bool empty = true;
          for (int j = bj * side; j < (bj + 1) * side; ++j) {
            for (int i = bi * side; i < (bi + 1) * side; ++i)
              empty = empty && !grid.IsBlocked(Cell{i, j});
          }
          const bool marked =
              shift == BlockGrid::kShift ? blocks.Empty(bi, bj) : blocks.FineEmpty(bi, bj);
          ASSERT_EQ(marked, empty) << trial << ": " << shift << ", " << bi << ", " << bj;
        }
      }
    }
  }
}

// One block grid per map: equal grids share one object, a grid a cell apart gets its own, each
// the blocks of its own grid.
TEST(SharedBlockGrid, IsOnePerGridAndThatGridsBlocks) {
  OccupancyGrid grid(64, 48, 0.1);  // 4 x 3 blocks, every one inside the border
  grid.SetBlocked(Cell{3, 4}, true);
  OccupancyGrid other = grid;
  other.SetBlocked(Cell{20, 20}, true);
  const auto a = SharedBlockGrid(grid), b = SharedBlockGrid(OccupancyGrid(grid));
  const auto c = SharedBlockGrid(other);
  EXPECT_EQ(a.get(), b.get());
  EXPECT_NE(a.get(), c.get());
  EXPECT_TRUE(a->Empty(1, 1));
  EXPECT_FALSE(c->Empty(1, 1));
  EXPECT_FALSE(a->Empty(0, 0));
}

TEST(FirstBlocked, IsTheCellWalksToTheBit) {
  Rng rng(4);
  int long_rays = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const OccupancyGrid grid = RandomGrid(rng, trial);
    const BlockGrid blocks(grid);
    const double res = grid.resolution_m();
    const Vec2 size = res * Vec2(grid.width(), grid.height());
    for (int k = 0; k < 600; ++k) {
      Vec2 origin = grid.origin_m() +
                    Vec2(rng.Uniform(-0.1, 1.1) * size.x(), rng.Uniform(-0.1, 1.1) * size.y());
      const double angle = rng.Uniform(-kPi, kPi);
      Vec2 d(std::cos(angle), std::sin(angle));
      if (k % 3 == 0) {
        // On the lattice: from a cell corner or an edge's middle, along grid lines or exact
        // diagonals (through cell corners, where the walk's tie rule picks the next cell).
        const Vec2 local = ((origin - grid.origin_m()) / res).array().round();
        origin = grid.origin_m() + res * (k % 2 ? local : Vec2(local.x(), local.y() + 0.5));
        const double s = std::sqrt(0.5);
        const Vec2 lattice[8] = {{1, 0}, {0, 1},  {-1, 0},  {0, -1},
                                 {s, s}, {-s, s}, {-s, -s}, {s, -s}};
        d = lattice[rng.UniformInt(0, 7)];
      }
      const double max_m = rng.Uniform(0.0, 1.5) * size.norm();
      const double from_m = k % 5 == 0 ? rng.Uniform(0.0, max_m) : 0.0;
      const double walked = WalkedFirstBlocked(grid, origin, d, max_m, from_m);
      ASSERT_EQ(FirstBlocked(grid, blocks, origin, d, max_m, from_m), walked)
          << "trial " << trial << ", ray " << k;
      long_rays += std::isfinite(walked) && walked > 2 * (1 << BlockGrid::kShift) * res;
    }
  }
  EXPECT_GT(long_rays, 1000);  // rays that cross blocks: the case the walk is for
}

// Rays exactly through cell corners on block corners and on block edges, and along block
// edges, with one blocked cell at each of the places around the corner or beside the edge in
// turn: where the walk's tie rule decides which cell comes next, the block walk must decide
// alike.
TEST(FirstBlocked, DecidesTiesAtBlockCornersAsTheCellWalk) {
  const int side = 1 << BlockGrid::kShift;
  const double s = std::sqrt(0.5);
  const Vec2 diagonals[4] = {{s, s}, {-s, s}, {-s, -s}, {s, -s}};
  const Vec2 axes[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  int cases = 0, hits = 0;
  // Block corners, a block edge's cell corners, and fine block corners inside a block.
  const int fine = 1 << BlockGrid::kFineShift;
  const Cell corners[5] = {{2 * side, 2 * side},
                           {2 * side, 2 * side + 5},
                           {2 * side + 5, 2 * side},
                           {2 * side + fine, 2 * side + 2 * fine},
                           {2 * side + 3 * fine, 2 * side + fine}};
  for (const Cell& corner : corners) {
    for (const Vec2& d : diagonals) {
      for (int di = -1; di <= 0; ++di) {
        for (int dj = -1; dj <= 0; ++dj) {
          OccupancyGrid grid(4 * side, 4 * side, 0.1, Vec2(0.3, -0.4));
          grid.SetBlocked(Cell{corner.i + di, corner.j + dj}, true);
          const BlockGrid blocks(grid);
          for (int back = 1; back <= 20; back += 3) {
            // A cell corner on the diagonal through the block corner, `back` cells before it.
            const Vec2 origin =
                grid.origin_m() + 0.1 * Vec2(corner.i - back * (d.x() > 0 ? 1 : -1),
                                             corner.j - back * (d.y() > 0 ? 1 : -1));
            const double walked = WalkedFirstBlocked(grid, origin, d, 10.0, 0.0);
            ASSERT_EQ(FirstBlocked(grid, blocks, origin, d, 10.0, 0.0), walked)
                << d.transpose() << " " << di << "," << dj << " back " << back;
            ++cases;
            hits += std::isfinite(walked) && walked < 9.0;
          }
        }
      }
    }
  }
  for (const Vec2& d : axes) {
    for (int side_cell = -1; side_cell <= 0; ++side_cell) {
      OccupancyGrid grid(4 * side, 4 * side, 0.1, Vec2(0.3, -0.4));
      // Along the grid line between rows (or columns) 2 side - 1 and 2 side, a blocked cell on
      // one side of it, far along.
      const bool along_x = d.y() == 0.0;
      const int line = 2 * side, far = d.x() + d.y() > 0 ? 3 * side + 3 : side - 3;
      grid.SetBlocked(along_x ? Cell{far, line + side_cell} : Cell{line + side_cell, far}, true);
      const BlockGrid blocks(grid);
      const int from = d.x() + d.y() > 0 ? 2 : 4 * side - 2;
      const Vec2 origin = grid.origin_m() + 0.1 * (along_x ? Vec2(from, line) : Vec2(line, from));
      const double walked = WalkedFirstBlocked(grid, origin, d, 10.0, 0.0);
      ASSERT_EQ(FirstBlocked(grid, blocks, origin, d, 10.0, 0.0), walked)
          << d.transpose() << " " << side_cell;
      ++cases;
      hits += std::isfinite(walked) && walked < 9.0;
    }
  }
  EXPECT_EQ(cases, 5 * 4 * 4 * 7 + 4 * 2);
  EXPECT_GT(hits, 200);  // the rays that meet the corner's cell: those ties decide
}

}  // namespace
}  // namespace navbed::map
