#include "map/rectangles.hpp"

#include <cstdint>

namespace navbed::map {

std::vector<CellRect> MergeBlockedCells(const OccupancyGrid& grid) {
  const int width = grid.width(), height = grid.height();
  const std::vector<std::uint8_t>& cells = grid.cells();
  std::vector<std::uint8_t> used(cells.size(), 0);
  auto free_to_take = [&](int i, int j) {
    const std::size_t index = static_cast<std::size_t>(j) * width + i;
    return cells[index] != 0 && used[index] == 0;
  };
  std::vector<CellRect> rects;
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width;) {
      if (!free_to_take(i, j)) {
        ++i;
        continue;
      }
      int end = i;
      while (end < width && free_to_take(end, j)) ++end;
      // Grow upwards while the whole run [i, end) is blocked and unused in the next row. (A
      // row is checked in full once per rectangle, so the total work stays O(cells).)
      int top = j + 1;
      while (top < height) {
        bool whole = true;
        for (int k = i; k < end && whole; ++k) whole = free_to_take(k, top);
        if (!whole) break;
        ++top;
      }
      for (int row = j; row < top; ++row) {
        for (int k = i; k < end; ++k) used[static_cast<std::size_t>(row) * width + k] = 1;
      }
      rects.push_back(CellRect{i, j, end, top});
      i = end;
    }
  }
  return rects;
}

}  // namespace navbed::map
