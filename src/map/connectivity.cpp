#include "map/connectivity.hpp"

#include <algorithm>

#include "core/check.hpp"

namespace navbed::map {

// A diagonal step needs both orthogonal neighbours free, so it reaches nothing that two
// orthogonal steps do not: the reachable set is the start's 4-connected component. It is
// filled a row span at a time (scanline): each span is found by walking its row, and seeds
// the free runs of the rows above and below it that touch it.
std::vector<std::uint8_t> ReachableCells(const OccupancyGrid& grid, Cell start) {
  NAVBED_CHECK(grid.InBounds(start), start.i, start.j);
  const int width = grid.width(), height = grid.height();
  const std::uint8_t* blocked = grid.cells().data();
  std::vector<std::uint8_t> reached(grid.cell_count(), 0);
  const auto row_of = [width](int j) { return static_cast<std::size_t>(j) * width; };
  std::vector<Cell> seeds;
  // The start counts even when blocked; then its free orthogonal neighbours seed the fill.
  if (blocked[grid.Index(start)]) {
    reached[grid.Index(start)] = 1;
    for (const Cell& next : {Cell{start.i - 1, start.j}, Cell{start.i + 1, start.j},
                             Cell{start.i, start.j - 1}, Cell{start.i, start.j + 1}}) {
      if (grid.IsFree(next)) seeds.push_back(next);
    }
  } else {
    seeds.push_back(start);
  }
  // Pushes the first cell of each free, unreached run of row j within [lo, hi].
  const auto seed_row = [&](int j, int lo, int hi) {
    if (j < 0 || j >= height) return;
    const std::size_t row = row_of(j);
    for (int i = lo; i <= hi; ++i) {
      if (blocked[row + i] || reached[row + i]) continue;
      seeds.push_back(Cell{i, j});
      while (i + 1 <= hi && !blocked[row + i + 1] && !reached[row + i + 1]) ++i;
    }
  };
  while (!seeds.empty()) {
    const Cell seed = seeds.back();
    seeds.pop_back();
    const std::size_t row = row_of(seed.j);
    if (reached[row + seed.i]) continue;
    int lo = seed.i, hi = seed.i;
    while (lo > 0 && !blocked[row + lo - 1] && !reached[row + lo - 1]) --lo;
    while (hi + 1 < width && !blocked[row + hi + 1] && !reached[row + hi + 1]) ++hi;
    std::fill(reached.begin() + static_cast<std::ptrdiff_t>(row + lo),
              reached.begin() + static_cast<std::ptrdiff_t>(row + hi + 1), std::uint8_t{1});
    seed_row(seed.j - 1, lo, hi);
    seed_row(seed.j + 1, lo, hi);
  }
  return reached;
}

}  // namespace navbed::map
