#pragma once
// Grid fixtures shared by the map tests: inline ASCII maps and seeded random grids.

#include <string>
#include <vector>

#include "core/rng.hpp"
#include "map/map_io.hpp"

namespace navbed::map::testing {

/// An inline map from rows written top first, at the given resolution.
inline OccupancyGrid GridFromRows(const std::vector<std::string>& rows, double resolution_m = 1.0) {
  std::vector<TextRow> text_rows;
  for (const std::string& row : rows) text_rows.push_back(TextRow{row, SourceLocation{"test", 0, 0}});
  return ParseRows(text_rows, resolution_m);
}

/// A width x height grid with each cell blocked with probability `density`.
inline OccupancyGrid RandomGrid(Rng& rng, int width, int height, double density,
                                double resolution_m) {
  OccupancyGrid grid(width, height, resolution_m, Vec2(rng.Uniform(-5, 5), rng.Uniform(-5, 5)));
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i) grid.SetBlocked(Cell{i, j}, rng.Bernoulli(density));
  }
  return grid;
}

}  // namespace navbed::map::testing
