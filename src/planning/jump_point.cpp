#include "planning/jump_point.hpp"

#include <optional>

namespace navbed::planning {
namespace {

int Sign(int v) { return (v > 0) - (v < 0); }

/// Scans from (i, j) in direction (di, dj) (the first cell of the jump); returns the jump point.
class Jumper {
 public:
  Jumper(const map::OccupancyGrid& grid, Cell goal)
      : cells_(grid.cells().data()), width_(grid.width()), height_(grid.height()), goal_(goal) {}

  bool Blocked(int i, int j) const {
    return i < 0 || j < 0 || i >= width_ || j >= height_ ||
           cells_[static_cast<std::size_t>(j) * width_ + i] != 0;
  }

  std::optional<Cell> Jump(int i, int j, int di, int dj) const {
    if (di != 0 && dj != 0) return JumpDiagonal(i, j, di, dj);
    return JumpStraight(i, j, di, dj);
  }

 private:
  std::optional<Cell> JumpStraight(int i, int j, int di, int dj) const {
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

  const std::uint8_t* cells_;
  int width_, height_;
  Cell goal_;
};

}  // namespace

PlanResult JumpPointSearch::Plan(const map::OccupancyGrid& grid, const PlanRequest& request) {
  const Jumper jumper(grid, request.goal);
  const int width = grid.width();
  auto successors = [&](const Expansion& at, auto& relax) {
    int directions[8][2];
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
  // Fill in the straight and diagonal runs between jump points.
  if (result.cells.size() > 1) {
    std::vector<Cell> full{result.cells.front()};
    for (std::size_t k = 1; k < result.cells.size(); ++k) {
      const Cell to = result.cells[k];
      const int di = Sign(to.i - full.back().i), dj = Sign(to.j - full.back().j);
      while (full.back() != to) full.push_back(Cell{full.back().i + di, full.back().j + dj});
    }
    result.cells = std::move(full);
  }
  return result;
}

}  // namespace navbed::planning
