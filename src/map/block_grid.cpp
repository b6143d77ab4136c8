#include "map/block_grid.hpp"

#include <cmath>
#include <limits>

#include "core/shared_cache.hpp"

namespace navbed::map {

BlockGrid::BlockGrid(const OccupancyGrid& grid) {
  constexpr int kFinePerBlock = kShift - kFineShift;
  width_ = BlocksFor(grid.width());
  height_ = BlocksFor(grid.height());
  fine_width_ = width_ << kFinePerBlock;
  fine_height_ = height_ << kFinePerBlock;
  empty_.assign(static_cast<std::size_t>(width_) * height_, 1);
  fine_empty_.assign(static_cast<std::size_t>(fine_width_) * fine_height_, 1);
  const auto mark = [&](int i, int j) {
    empty_[static_cast<std::size_t>(j >> kShift) * width_ + (i >> kShift)] = 0;
    fine_empty_[static_cast<std::size_t>(j >> kFineShift) * fine_width_ + (i >> kFineShift)] = 0;
  };
  const std::uint8_t* cells = grid.cells().data();
  for (int j = 0; j < grid.height(); ++j) {
    const std::uint8_t* row = cells + static_cast<std::size_t>(j) * grid.width();
    for (int i = 0; i < grid.width(); ++i) {
      if (row[i]) mark(i, j);
    }
  }
  // The cells past the border are blocked: the blocks that reach past it hold one.
  for (int j = 0; j < height_ << kShift; ++j) {
    for (int i = grid.width(); i < width_ << kShift; ++i) mark(i, j);
  }
  for (int j = grid.height(); j < height_ << kShift; ++j) {
    for (int i = 0; i < width_ << kShift; ++i) mark(i, j);
  }
}

std::shared_ptr<const BlockGrid> SharedBlockGrid(const OccupancyGrid& grid) {
  static SharedCache<OccupancyGrid, BlockGrid> cache(
      8, std::size_t{64} << 20,
      [](const BlockGrid& b) { return std::size_t(b.width()) * b.height() * 17; });  // + 16 fine
  return cache.Get(grid, [&] { return BlockGrid(grid); });
}

namespace {

/// One axis of the walk: the ray's start `start` (in cells), its parameter per cell `per`
/// (1 / direction, signed) and step. A grid line's parameter is (line - start) * per, the one
/// expression map::TraverseRay uses, so a line's crossing is the same to the bit either way.
struct Axis {
  double start, per;
  int step;
  double At(double line) const { return (line - start) * per; }
  /// The line the walk crosses next from cell k.
  double NextLine(int k) const { return step > 0 ? k + 1.0 : double(k); }
  /// The cell the walk is in at parameter t, given the cell `from` it was in earlier (the walk
  /// only goes forward): every line after it up to t crossed (`ties`: a line at exactly t
  /// counts as crossed), found from the estimate k (at most a cell off).
  int CellAt(double t, int from, int k, bool ties) const {
    const auto crossed = [&](double line) { return ties ? At(line) <= t : At(line) < t; };
    if ((k - from) * step < 0) k = from;
    while (crossed(NextLine(k))) k += step;
    while (k != from && !crossed(NextLine(k - step))) k -= step;  // the line that led into k
    return k;
  }
};

/// Where a walk across blocks of 2^shift cells stopped: the parameter at which it entered the
/// first block it may not cross (beyond max_t when it went that far first), the axis whose line
/// it crossed there, and that block.
struct BlockExit {
  double t;
  bool across_x;
  int bi, bj;
};

/// Block by block from the block of cell (i, j) while `crossable(bi, bj)` holds for the block
/// entered, across the lines the cell walk would cross (ties in j, as there).
template <typename Crossable>
BlockExit CrossBlocks(const Axis& ax, const Axis& ay, bool moves_x, bool moves_y, int shift, int i,
                      int j, double max_t, const Crossable& crossable) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double side = 1 << shift;
  BlockExit e{0.0, false, i >> shift, j >> shift};  // (an arithmetic shift: the floor)
  double block_x = ax.NextLine(e.bi) * side, block_y = ay.NextLine(e.bj) * side;
  double out_x = moves_x ? ax.At(block_x) : kInf;
  double out_y = moves_y ? ay.At(block_y) : kInf;
  do {
    e.across_x = out_x < out_y;
    if (e.across_x) {
      e.t = out_x;
      e.bi += ax.step;
      block_x += ax.step * side;
      out_x = ax.At(block_x);
    } else {
      e.t = out_y;
      e.bj += ay.step;
      block_y += ay.step * side;
      out_y = ay.At(block_y);
    }
  } while (e.t <= max_t && crossable(e.bi, e.bj));
  return e;
}

}  // namespace

double FirstBlocked(const OccupancyGrid& grid, const BlockGrid& blocks, const Vec2& origin_m,
                    const Vec2& direction, double max_m, double from_m) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  constexpr int kShift = BlockGrid::kShift, kFine = BlockGrid::kFineShift;
  const double res = grid.resolution_m();
  const Vec2 start = (origin_m - grid.origin_m()) / res;  // the origin, in cells
  const Vec2 first = from_m > 0.0 ? Vec2(start + (from_m / res) * direction) : start;
  int i = static_cast<int>(std::floor(first.x()));
  int j = static_cast<int>(std::floor(first.y()));
  if (grid.IsBlocked(Cell{i, j})) return from_m;
  const bool moves_x = direction.x() != 0.0, moves_y = direction.y() != 0.0;
  const Axis ax{start.x(), moves_x ? 1.0 / direction.x() : kInf, direction.x() > 0 ? 1 : -1};
  const Axis ay{start.y(), moves_y ? 1.0 / direction.y() : kInf, direction.y() > 0 ? 1 : -1};
  const double max_t = max_m / res;
  const auto coarse = [&](int bi, int bj) { return blocks.Empty(bi, bj); };
  // A fine block is crossed while it is empty and its block is not (an empty block is crossed
  // whole, by the coarse walk).
  const auto fine = [&](int fi, int fj) {
    return blocks.FineEmpty(fi, fj) &&
           !blocks.Empty(fi >> (kShift - kFine), fj >> (kShift - kFine));
  };
  while (true) {
    // Cell by cell while the fine block holds a blocked cell.
    double line_x = ax.NextLine(i), line_y = ay.NextLine(j);
    double next_x = moves_x ? ax.At(line_x) : kInf;
    double next_y = moves_y ? ay.At(line_y) : kInf;
    while (!blocks.FineEmpty(i >> kFine, j >> kFine)) {
      double t;
      if (next_x < next_y) {
        t = next_x;
        i += ax.step;
        line_x += ax.step;
        next_x = ax.At(line_x);
      } else {
        t = next_y;
        j += ay.step;
        line_y += ay.step;
        next_y = ay.At(line_y);
      }
      if (t > max_t) return kInf;
      if (grid.IsBlocked(Cell{i, j})) return t * res;
    }
    // Across empty blocks, the coarse ones whole, from the cell (i, j) the walk is in.
    const int shift = blocks.Empty(i >> kShift, j >> kShift) ? kShift : kFine;
    const BlockExit e = shift == kShift
                            ? CrossBlocks(ax, ay, moves_x, moves_y, kShift, i, j, max_t, coarse)
                            : CrossBlocks(ax, ay, moves_x, moves_y, kFine, i, j, max_t, fine);
    if (e.t > max_t) return kInf;
    // Into the cell the walk enters there: on the crossed line's side by the line, on the other
    // axis where the lines crossed by t put it.
    if (e.across_x) {
      i = ax.step > 0 ? e.bi << shift : ((e.bi + 1) << shift) - 1;
      if (moves_y)
        j = ay.CellAt(e.t, j, static_cast<int>(std::floor(start.y() + e.t * direction.y())), true);
    } else {
      j = ay.step > 0 ? e.bj << shift : ((e.bj + 1) << shift) - 1;
      if (moves_x)
        i = ax.CellAt(e.t, i, static_cast<int>(std::floor(start.x() + e.t * direction.x())), false);
    }
    if (grid.IsBlocked(Cell{i, j})) return e.t * res;
  }
}

}  // namespace navbed::map
