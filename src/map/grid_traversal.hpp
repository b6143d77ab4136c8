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
/// cell containing the point `from_m` along the ray (t_m = from_m), then each cell with the
/// distance at which the ray enters it, up to and including the last cell entered at
/// t_m <= max_m. Stops early when `visit` returns false.
///
/// Each entry distance is computed from the grid line crossed (its index), not accumulated
/// step by step, so a walk started at `from_m > 0` visits the cells the walk from 0 visits
/// beyond that point with the same distances to the bit (where the starting point lies
/// within rounding of a grid line, the first cell may be its neighbour across that line).
template <typename Visit>
void TraverseRay(const OccupancyGrid& grid, const Vec2& origin_m, const Vec2& direction,
                 double max_m, Visit&& visit, double from_m = 0.0) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double res = grid.resolution_m();
  const Vec2 start = (origin_m - grid.origin_m()) / res;  // the origin, in cells
  const Vec2 first = from_m > 0.0 ? Vec2(start + (from_m / res) * direction) : start;
  int i = static_cast<int>(std::floor(first.x()));
  int j = static_cast<int>(std::floor(first.y()));
  if (!visit(Cell{i, j}, from_m)) return;
  const int step_i = direction.x() > 0 ? 1 : -1, step_j = direction.y() > 0 ? 1 : -1;
  // The next vertical and horizontal grid lines' indices (exact in a double) and the ray
  // parameter (in cells) per cell along each axis, signed as the direction: the parameter at a
  // line is (line - start) times that, which for a line behind is never the next.
  double line_x = step_i > 0 ? i + 1.0 : double(i), line_y = step_j > 0 ? j + 1.0 : double(j);
  const double per_x = direction.x() != 0.0 ? 1.0 / direction.x() : kInf;
  const double per_y = direction.y() != 0.0 ? 1.0 / direction.y() : kInf;
  double next_x = direction.x() != 0.0 ? (line_x - start.x()) * per_x : kInf;
  double next_y = direction.y() != 0.0 ? (line_y - start.y()) * per_y : kInf;
  const double max_t = max_m / res;
  while (true) {
    double t;
    if (next_x < next_y) {
      t = next_x;
      i += step_i;
      line_x += step_i;
      next_x = (line_x - start.x()) * per_x;
    } else {
      t = next_y;
      j += step_j;
      line_y += step_j;
      next_y = (line_y - start.y()) * per_y;
    }
    if (t > max_t || !visit(Cell{i, j}, t * res)) return;
  }
}

}  // namespace navbed::map
