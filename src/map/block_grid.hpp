#pragma once
/// Which square blocks of a grid's cells hold a blocked cell, at two sizes, and the ray walk
/// that crosses an empty block in one step (an Amanatides-Woo traversal on three levels). On
/// Stage's 0.02 m cave a lidar beam walks about 240 cells, 97 % of them in empty blocks of
/// 16 x 16: the walk takes a block step for each of those; near obstacles, where a 16 x 16
/// block holds one, it crosses that block's empty 4 x 4 blocks a step each, and walks cells
/// only in those that hold one. Pure; deterministic; read-only after construction, so one may
/// be shared across threads.

#include <cstdint>
#include <memory>
#include <vector>

#include "core/geometry.hpp"
#include "map/occupancy_grid.hpp"

namespace navbed::map {

class BlockGrid {
 public:
  /// Blocks are 2^kShift cells a side, fine blocks 2^kFineShift (each block is 4 x 4 of them).
  static constexpr int kShift = 4;
  static constexpr int kFineShift = 2;
  /// O(cells). A block reaching past the grid's border is not empty (the outside is blocked).
  explicit BlockGrid(const OccupancyGrid& grid);

  /// Whether this is a grid of that size's (the blocks cover it, and no more).
  bool Covers(const OccupancyGrid& grid) const {
    return width_ == BlocksFor(grid.width()) && height_ == BlocksFor(grid.height());
  }
  static int BlocksFor(int cells) { return (cells + (1 << kShift) - 1) >> kShift; }
  int width() const { return width_; }    ///< blocks along x
  int height() const { return height_; }  ///< blocks along y
  /// Whether block (bi, bj) (the cells [bi, bi + 1) x [bj, bj + 1) times 2^kShift) holds no
  /// blocked cell; false off the grid.
  bool Empty(int bi, int bj) const {
    return bi >= 0 && bj >= 0 && bi < width_ && bj < height_ &&
           empty_[static_cast<std::size_t>(bj) * width_ + bi] != 0;
  }
  /// The same for fine block (fi, fj), the cells [fi, fi + 1) x [fj, fj + 1) times
  /// 2^kFineShift.
  bool FineEmpty(int fi, int fj) const {
    return fi >= 0 && fj >= 0 && fi < fine_width_ && fj < fine_height_ &&
           fine_empty_[static_cast<std::size_t>(fj) * fine_width_ + fi] != 0;
  }

 private:
  int width_ = 0, height_ = 0;
  int fine_width_ = 0, fine_height_ = 0;  ///< 4 x the blocks: fine blocks past the grid too
  std::vector<std::uint8_t> empty_, fine_empty_;
};

/// The block grid of `grid`, made once for each grid (compared whole) asked for lately and shared
/// read-only by every world, episode and thread that asks (core/shared_cache.hpp, the 8 newest):
/// a pure function of the map, as the distance field is (0.43 ms on Stage's 0.02 m cave).
std::shared_ptr<const BlockGrid> SharedBlockGrid(const OccupancyGrid& grid);

/// The distance along the ray from `origin_m` along the unit vector `direction` at which it
/// enters the first blocked cell of `grid` (the outside blocked), starting with the cell that
/// contains the point `from_m` along the ray (which gives `from_m` itself when blocked), or
/// infinity when no cell entered at t <= max_m is blocked. `blocks` must be `grid`'s. The same
/// value to the bit as walking every cell with map::TraverseRay: an empty block is left across
/// the grid line the cell walk would cross (its entry distance computed from that line's index
/// alike, ties stepping in j as there), and the cell walk resumes in the cell it would be in.
double FirstBlocked(const OccupancyGrid& grid, const BlockGrid& blocks, const Vec2& origin_m,
                    const Vec2& direction, double max_m, double from_m = 0.0);

}  // namespace navbed::map
