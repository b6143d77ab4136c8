#pragma once
/// Shape and safety of a path: length, bends, turning, curvature and clearance, for the
/// paper's Table 1 comparison and the episode metrics.

#include <vector>

#include "map/occupancy_grid.hpp"
#include "planning/smoothing.hpp"

namespace navbed::planning {

struct PathMetrics {
  double length_m = 0.0;
  int bends = 0;                  ///< sharp corners plus arcs
  int sharp_corners = 0;          ///< direction changes with no arc (infinite curvature)
  double total_turning_rad = 0.0; ///< sum of |turn| over corners and arcs
  double max_arc_curvature_per_m = 0.0;  ///< max 1/R over the arcs (0 without arcs)
  double min_clearance_m = 0.0;   ///< over samples every `spacing`, capped at the cap
  double mean_clearance_m = 0.0;
};

/// A path of straight segments through `points_m`.
SmoothPath PolylinePath(const std::vector<Vec2>& points_m);
/// The world-frame centres of `cells`, as a polyline path.
SmoothPath CellPath(const map::OccupancyGrid& grid, const std::vector<Cell>& cells);

/// Measures `path` on `grid`. Clearance is exact at samples every `spacing_m` (capped at
/// `clearance_cap_m`, which bounds the cost: O(samples x (cap / resolution)^2)).
PathMetrics MeasurePath(const map::OccupancyGrid& grid, const SmoothPath& path,
                        double spacing_m, double clearance_cap_m = 5.0);

}  // namespace navbed::planning
