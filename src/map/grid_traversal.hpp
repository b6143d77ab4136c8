#pragma once
/// The cells a ray passes through, in order (Amanatides and Woo, "A fast voxel traversal
/// algorithm for ray tracing", Eurographics 1987): the one grid walk navbed has, used by the
/// grid lidar (sim/grid_lidar.cpp) and the fusion planner's beam clearing. Header-only so that
/// the visitor inlines. Ties (the ray through a cell corner) step in j: the cell entered next is
/// the one across the horizontal edge.

#include <cmath>
#include <limits>

#include "core/geometry.hpp"
#include "map/occupancy_grid.hpp"

namespace navbed::map {

/// Calls `visit(cell, t_m)` for each cell of `grid`'s lattice (inside the grid or not) that the
/// ray from `origin_m` along the unit vector `direction` passes through, in order: first the
/// cell containing the origin (t_m = 0), then each cell with the distance at which the ray
/// enters it, up to and including the last cell entered at t_m <= max_m. Stops early when
/// `visit` returns false.
template <typename Visit>
void TraverseRay(const OccupancyGrid& grid, const Vec2& origin_m, const Vec2& direction, double max_m,
                 Visit&& visit) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double res = grid.resolution_m();
  const Vec2 start = (origin_m - grid.origin_m()) / res;  // in cells
  int i = static_cast<int>(std::floor(start.x()));
  int j = static_cast<int>(std::floor(start.y()));
  if (!visit(Cell{i, j}, 0.0)) return;
  const int step_i = direction.x() > 0 ? 1 : -1, step_j = direction.y() > 0 ? 1 : -1;
  // Ray parameter (in cells) at the next vertical and horizontal grid lines, and per cell.
  const double delta_x = direction.x() != 0.0 ? std::abs(1.0 / direction.x()) : kInf;
  const double delta_y = direction.y() != 0.0 ? std::abs(1.0 / direction.y()) : kInf;
  double next_x = direction.x() != 0.0 ? ((step_i > 0 ? i + 1 - start.x() : start.x() - i) * delta_x) : kInf;
  double next_y = direction.y() != 0.0 ? ((step_j > 0 ? j + 1 - start.y() : start.y() - j) * delta_y) : kInf;
  const double max_t = max_m / res;
  while (true) {
    double t;
    if (next_x < next_y) {
      t = next_x;
      next_x += delta_x;
      i += step_i;
    } else {
      t = next_y;
      next_y += delta_y;
      j += step_j;
    }
    if (t > max_t || !visit(Cell{i, j}, t * res)) return;
  }
}

}  // namespace navbed::map
