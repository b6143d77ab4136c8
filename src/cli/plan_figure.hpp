#pragma once
/// The SVG figure of `navbed plan --svg`: the grid (blocked cells black, grid lines on small
/// maps), the start (triangle) and goal (circle), and each planner's path in its own colour:
/// raw grid path thin and dashed, smoothed path solid, with a legend, like the paper's
/// Figure 4. Written to a temporary name and renamed, so a failed write leaves no file.

#include <string>
#include <vector>

#include "map/occupancy_grid.hpp"
#include "planning/smoothing.hpp"

namespace navbed::cli {

struct FigurePath {
  std::string label;
  std::vector<Vec2> raw_m;       ///< the planner's cells' centres (or corners), world frame
  planning::SmoothPath smoothed;
};

/// Writes the figure to `path`; throws InputError naming the file when it cannot be written.
void WritePlanFigure(const std::string& path, const map::OccupancyGrid& grid, Cell start,
                     Cell goal, const std::vector<FigurePath>& paths);

}  // namespace navbed::cli
