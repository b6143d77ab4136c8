#include "map/connectivity.hpp"

#include "core/check.hpp"

namespace navbed::map {

std::vector<std::uint8_t> ReachableCells(const OccupancyGrid& grid, Cell start) {
  NAVBED_CHECK(grid.InBounds(start), start.i, start.j);
  std::vector<std::uint8_t> reached(grid.cell_count(), 0);
  std::vector<Cell> frontier{start};
  reached[grid.Index(start)] = 1;
  while (!frontier.empty()) {
    const Cell c = frontier.back();
    frontier.pop_back();
    for (int di = -1; di <= 1; ++di) {
      for (int dj = -1; dj <= 1; ++dj) {
        if (di == 0 && dj == 0) continue;
        const Cell next{c.i + di, c.j + dj};
        if (grid.IsBlocked(next) || reached[grid.Index(next)]) continue;
        if (di != 0 && dj != 0 &&
            (grid.IsBlocked(Cell{c.i + di, c.j}) || grid.IsBlocked(Cell{c.i, c.j + dj}))) {
          continue;
        }
        reached[grid.Index(next)] = 1;
        frontier.push_back(next);
      }
    }
  }
  return reached;
}

}  // namespace navbed::map
