#pragma once
/// Inflation of a map that differs from a fixed base map by a few added blocked cells (a
/// planner's known map plus what its lidar sensed): each radius's inflation of the base is
/// computed once (one distance field, O(cells)), and each query copies it and stamps every
/// added cell's disc (a list of offsets per radius: O(added x (r / resolution)^2)). The result is Inflate() of the base with
/// the cells added, bit for bit: the distance field is a minimum over blocked cells of the
/// same per-cell expression (half-cell integers, then res / 2 * sqrt), so the union's field is
/// the minimum of the base's and the added cells' own, and a cell is inflated when either is
/// below the radius.

#include <vector>

#include "map/occupancy_grid.hpp"

namespace navbed::map {

class IncrementalInflation {
 public:
  /// For `base` and the radii it will be asked for (others are refused by a check). Nothing
  /// is computed until the first query; then all radii at once, and the field is dropped.
  IncrementalInflation(OccupancyGrid base, std::vector<double> radii_m);

  /// Inflate(base with every cell of `added` blocked, radius_m); cells off the grid are
  /// ignored.
  OccupancyGrid Inflated(const std::vector<Cell>& added, double radius_m);

 private:
  OccupancyGrid base_;
  std::vector<double> radii_m_;
  std::vector<OccupancyGrid> inflated_;  ///< per radius, once computed
  std::vector<std::vector<Cell>> discs_;  ///< per radius: the cells an added cell blocks
};

}  // namespace navbed::map
