#include "planning/jump_point.hpp"

#include <chrono>
#include <cstring>
#include <optional>

namespace navbed::planning {

void JumpPointSearch::BitLines::Build(int line_count, int line_length, const std::uint8_t* cells,
                                      bool rows) {
  lines = line_count;
  length = line_length;
  words = (line_length + 63) / 64;
  // Bits past the end of a line are set: the outside is blocked.
  bits.assign(static_cast<std::size_t>(lines) * words, 0);
  for (int l = 0; l < lines; ++l) {
    std::uint64_t* line = bits.data() + static_cast<std::size_t>(l) * words;
    for (int p = 0; p < words * 64; ++p) {
      const bool blocked =
          p >= length ||
          cells[rows ? static_cast<std::size_t>(l) * length + p
                     : static_cast<std::size_t>(p) * lines + l] != 0;
      if (blocked) line[p / 64] |= std::uint64_t{1} << (p % 64);
    }
  }
}

std::optional<int> JumpPointSearch::BitLines::Scan(int l, int pos, int dir, int goal_pos) const {
  const std::uint64_t* centre = Line(l);
  const std::uint64_t* below = Line(l - 1);
  const std::uint64_t* above = Line(l + 1);
  auto word = [](const std::uint64_t* line, int w) { return line ? line[w] : ~std::uint64_t{0}; };
  // A side cell is forced when it is free and the side cell one step back is blocked; the
  // step back from the first cell of a line is outside, hence blocked.
  auto forced = [&](const std::uint64_t* side, int w) {
    const std::uint64_t s = word(side, w);
    if (dir > 0) {
      const std::uint64_t carry = w == 0 ? 1 : word(side, w - 1) >> 63;
      return ~s & ((s << 1) | carry);
    }
    const std::uint64_t carry = w + 1 == words ? 1 : word(side, w + 1) & 1;
    return ~s & ((s >> 1) | (carry << 63));
  };
  const int first = pos / 64;
  for (int w = first; w >= 0 && w < words; w += dir) {
    std::uint64_t stops = centre[w] | forced(below, w) | forced(above, w);
    if (goal_pos >= 0 && goal_pos / 64 == w) stops |= std::uint64_t{1} << (goal_pos % 64);
    if (w == first) {
      const int bit = pos % 64;
      stops &= dir > 0 ? (~std::uint64_t{0} << bit)
                       : (bit == 63 ? ~std::uint64_t{0} : (std::uint64_t{1} << (bit + 1)) - 1);
    }
    if (stops == 0) continue;
    const int k = w * 64 + (dir > 0 ? __builtin_ctzll(stops) : 63 - __builtin_clzll(stops));
    if (k == goal_pos) return k;                              // the goal is free
    if ((centre[w] >> (k % 64)) & 1) return std::nullopt;     // a wall before any jump point
    return k;                                                 // a forced neighbour
  }
  return std::nullopt;  // ran off the grid
}

namespace {

int Sign(int v) { return (v > 0) - (v < 0); }

/// Scans from (i, j) in direction (di, dj) (the first cell of the jump); returns the jump point.
class Jumper {
 public:
  /// With `rows` and `columns` (bit lines of the grid), straight scans test 64 cells a word;
  /// without, one cell at a time (the reference the bit scans are tested against).
  /// `padded` is the grid with a ring of blocked cells around it, (width + 2) cells a row, so
  /// that a lookup one cell outside the grid needs no bounds test.
  Jumper(const map::OccupancyGrid& grid, const std::uint8_t* padded, Cell goal,
         const JumpPointSearch::BitLines* rows, const JumpPointSearch::BitLines* columns)
      : padded_(padded), stride_(grid.width() + 2), goal_(goal), rows_(rows), columns_(columns) {}

  bool Blocked(int i, int j) const {
    return padded_[static_cast<std::ptrdiff_t>(j + 1) * stride_ + (i + 1)] != 0;
  }

  std::optional<Cell> Jump(int i, int j, int di, int dj) const {
    if (di != 0 && dj != 0) return JumpDiagonal(i, j, di, dj);
    return JumpStraight(i, j, di, dj);
  }

 private:
  std::optional<Cell> JumpStraight(int i, int j, int di, int dj) const {
    if (rows_ != nullptr) {
      if (Blocked(i, j)) return std::nullopt;
      if (di != 0) {
        const auto k = rows_->Scan(j, i, di, goal_.j == j ? goal_.i : -1);
        return k ? std::optional<Cell>(Cell{*k, j}) : std::nullopt;
      }
      const auto k = columns_->Scan(i, j, dj, goal_.i == i ? goal_.j : -1);
      return k ? std::optional<Cell>(Cell{i, *k}) : std::nullopt;
    }
    while (!Blocked(i, j)) {
      if (i == goal_.i && j == goal_.j) return Cell{i, j};
      if (di != 0) {
        // A side cell that is free here but was blocked beside the previous cell: forced.
        if ((!Blocked(i, j - 1) && Blocked(i - di, j - 1)) ||
            (!Blocked(i, j + 1) && Blocked(i - di, j + 1))) {
          return Cell{i, j};
        }
      } else if ((!Blocked(i - 1, j) && Blocked(i - 1, j - dj)) ||
                 (!Blocked(i + 1, j) && Blocked(i + 1, j - dj))) {
        return Cell{i, j};
      }
      i += di;
      j += dj;
    }
    return std::nullopt;
  }

  std::optional<Cell> JumpDiagonal(int i, int j, int di, int dj) const {
    while (!Blocked(i, j)) {
      if (i == goal_.i && j == goal_.j) return Cell{i, j};
      if (JumpStraight(i + di, j, di, 0) || JumpStraight(i, j + dj, 0, dj)) return Cell{i, j};
      if (Blocked(i + di, j) || Blocked(i, j + dj)) return std::nullopt;  // no corner cutting
      i += di;
      j += dj;
    }
    return std::nullopt;
  }

  const std::uint8_t* padded_;
  std::ptrdiff_t stride_;
  Cell goal_;
  const JumpPointSearch::BitLines* rows_;
  const JumpPointSearch::BitLines* columns_;
};

/// The directions to jump in from `at` (Harabor and Grastien's pruning): all eight at the
/// start, else the natural and forced neighbours of the move from its parent. Returns how
/// many were written into `directions`.
int JumpDirections(const Expansion& at, int width, const Jumper& jumper, int (&directions)[8][2]) {
  int count = 0;
  auto add = [&](int di, int dj) {
    directions[count][0] = di;
    directions[count][1] = dj;
    ++count;
  };
  if (at.parent < 0) {
    for (int di = -1; di <= 1; ++di) {
      for (int dj = -1; dj <= 1; ++dj) {
        if (di != 0 || dj != 0) add(di, dj);
      }
    }
  } else {
    const int pi = at.parent % width, pj = at.parent / width;
    const int di = Sign(at.i - pi), dj = Sign(at.j - pj);
    if (di != 0 && dj != 0) {
      add(di, 0);
      add(0, dj);
      add(di, dj);
    } else if (di != 0) {
      add(di, 0);
      // Forced: a side cell free here whose neighbour behind is blocked can only be reached
      // through this cell (the diagonal from the parent would cut that corner).
      for (const int side : {1, -1}) {
        if (!jumper.Blocked(at.i, at.j + side) && jumper.Blocked(at.i - di, at.j + side)) {
          add(0, side);
          add(di, side);
        }
      }
    } else {
      add(0, dj);
      for (const int side : {1, -1}) {
        if (!jumper.Blocked(at.i + side, at.j) && jumper.Blocked(at.i + side, at.j - dj)) {
          add(side, 0);
          add(side, dj);
        }
      }
    }
  }
  return count;
}

/// The straight and diagonal runs between consecutive jump points, filled in cell by cell.
std::vector<Cell> FillRuns(const std::vector<Cell>& jump_points) {
  std::vector<Cell> full{jump_points.front()};
  for (std::size_t k = 1; k < jump_points.size(); ++k) {
    const Cell to = jump_points[k];
    const int di = Sign(to.i - full.back().i), dj = Sign(to.j - full.back().j);
    while (full.back() != to) full.push_back(Cell{full.back().i + di, full.back().j + dj});
  }
  return full;
}

}  // namespace

void JumpPointSearch::RebuildIfChanged(const map::OccupancyGrid& grid) {
  const std::vector<std::uint8_t>& cells = grid.cells();
  const int width = grid.width(), height = grid.height();
  // The padded copy and the bit lines are rebuilt only when the grid differs from the one
  // they were built from.
  if (built_width_ != width || built_height_ != height || built_cells_.size() != cells.size() ||
      std::memcmp(built_cells_.data(), cells.data(), cells.size()) != 0) {
    built_cells_ = cells;
    built_width_ = width;
    built_height_ = height;
    padded_.assign(static_cast<std::size_t>(width + 2) * (height + 2), 1);
    for (int j = 0; j < height; ++j) {
      std::memcpy(padded_.data() + static_cast<std::size_t>(j + 1) * (width + 2) + 1,
                  cells.data() + static_cast<std::size_t>(j) * width, static_cast<std::size_t>(width));
    }
    rows_.Build(height, width, cells.data(), true);
    columns_.Build(width, height, cells.data(), false);
  }
}

PlanResult JumpPointSearch::Plan(const map::OccupancyGrid& grid, const PlanRequest& request) {
  const auto started = std::chrono::steady_clock::now();
  RebuildIfChanged(grid);
  const int width = grid.width();
  const Jumper jumper(grid, padded_.data(), request.goal, bit_scans_ ? &rows_ : nullptr,
                      bit_scans_ ? &columns_ : nullptr);
  auto successors = [&](const Expansion& at, auto& relax) {
    int directions[8][2];
    const int count = JumpDirections(at, width, jumper, directions);
    for (int k = 0; k < count; ++k) {
      const int di = directions[k][0], dj = directions[k][1];
      if (di != 0 && dj != 0 && (jumper.Blocked(at.i + di, at.j) || jumper.Blocked(at.i, at.j + dj))) {
        continue;  // no corner cutting
      }
      const std::optional<Cell> point = jumper.Jump(at.i + di, at.j + dj, di, dj);
      if (!point) continue;
      relax(grid.Index(*point), point->i, point->j,
            at.g + OctileDistance(point->i - at.i, point->j - at.j),
            static_cast<std::int32_t>(at.index));
    }
  };
  PlanResult result = search_.Run(grid, request, SearchPolicy{}, successors);
  // The reported time includes the check (and any rebuild) of the bit lines.
  result.time_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - started).count();
  if (result.cells.size() > 1) result.cells = FillRuns(result.cells);
  return result;
}

}  // namespace navbed::planning
