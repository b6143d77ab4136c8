#include "map/block_grid.hpp"

#include <cmath>
#include <limits>

#include "core/shared_cache.hpp"

namespace navbed::map {

BlockGrid::BlockGrid(const OccupancyGrid& grid) {
  const int side = 1 << kShift;
  width_ = BlocksFor(grid.width());
  height_ = BlocksFor(grid.height());
  empty_.assign(static_cast<std::size_t>(width_) * height_, 1);
  for (int j = 0; j < height_ * side; ++j) {
    for (int i = 0; i < width_ * side; ++i) {
      if (grid.IsBlocked(Cell{i, j}))  // (cells past the border are blocked)
        empty_[static_cast<std::size_t>(j >> kShift) * width_ + (i >> kShift)] = 0;
    }
  }
}

std::shared_ptr<const BlockGrid> SharedBlockGrid(const OccupancyGrid& grid) {
  static SharedCache<OccupancyGrid, BlockGrid> cache(
      8, std::size_t{64} << 20,
      [](const BlockGrid& b) { return std::size_t(b.width()) * b.height(); });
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

}  // namespace

double FirstBlocked(const OccupancyGrid& grid, const BlockGrid& blocks, const Vec2& origin_m,
                    const Vec2& direction, double max_m, double from_m) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  constexpr int kShift = BlockGrid::kShift;
  constexpr double kSide = 1 << kShift;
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
  while (true) {
    // Cell by cell while the block holds a blocked cell.
    double line_x = ax.NextLine(i), line_y = ay.NextLine(j);
    double next_x = moves_x ? ax.At(line_x) : kInf;
    double next_y = moves_y ? ay.At(line_y) : kInf;
    int bi = i >> kShift, bj = j >> kShift;  // (an arithmetic shift: the floor for negatives)
    while (!blocks.Empty(bi, bj)) {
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
      bi = i >> kShift, bj = j >> kShift;
    }
    // Block by block while they are empty, across the lines the cell walk would cross (ties
    // in j, as there), from the cell (i, j) the walk entered the first of them in.
    double block_x = ax.NextLine(bi) * kSide, block_y = ay.NextLine(bj) * kSide;
    double out_x = moves_x ? ax.At(block_x) : kInf;
    double out_y = moves_y ? ay.At(block_y) : kInf;
    double t;
    bool across_x;
    do {
      across_x = out_x < out_y;
      if (across_x) {
        t = out_x;
        bi += ax.step;
        block_x += ax.step * kSide;
        out_x = ax.At(block_x);
      } else {
        t = out_y;
        bj += ay.step;
        block_y += ay.step * kSide;
        out_y = ay.At(block_y);
      }
      if (t > max_t) return kInf;
    } while (blocks.Empty(bi, bj));
    // Into the cell the walk enters there: on the crossed line's side by the line, on the other
    // axis where the lines crossed by t put it.
    if (across_x) {
      i = ax.step > 0 ? bi << kShift : ((bi + 1) << kShift) - 1;
      if (moves_y)
        j = ay.CellAt(t, j, static_cast<int>(std::floor(start.y() + t * direction.y())), true);
    } else {
      j = ay.step > 0 ? bj << kShift : ((bj + 1) << kShift) - 1;
      if (moves_x)
        i = ax.CellAt(t, i, static_cast<int>(std::floor(start.x() + t * direction.x())), false);
    }
    if (grid.IsBlocked(Cell{i, j})) return t * res;
  }
}

}  // namespace navbed::map
