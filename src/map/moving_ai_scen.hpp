#pragma once
/// Reader for Moving AI scenario files (`.scen`, movingai.com/benchmarks/formats.html):
/// "version 1" (or "version 1.0"), then one problem per line with nine tab-separated fields:
/// bucket, map, map width, map height, start x, start y, goal x, goal y, optimal length.
/// Coordinates are the file's own (x = column, y = row from the top); lengths are in cells
/// with octile costs and no corner cutting. Blank lines are skipped.

#include <string>
#include <vector>

#include "map/occupancy_grid.hpp"

namespace navbed::map {

struct ScenProblem {
  int line = 0;          ///< 1-based line in the file
  int bucket = 0;
  std::string map_name;  ///< as written: a bare name or a path such as maps/dao/arena.map
  int map_width = 0;
  int map_height = 0;
  int start_x = 0, start_y = 0;  ///< file coordinates
  int goal_x = 0, goal_y = 0;    ///< file coordinates
  double optimal_length = 0.0;   ///< cells

  Cell start() const { return Cell{start_x, map_height - 1 - start_y}; }
  Cell goal() const { return Cell{goal_x, map_height - 1 - goal_y}; }
};

std::vector<ScenProblem> ParseScen(std::string_view text, const std::string& path);
std::vector<ScenProblem> LoadScen(const std::string& path);

/// Throws InputError naming the line for every problem whose map size differs from `grid`'s
/// or whose start or goal is out of bounds or on a blocked cell.
void CheckScenAgainstMap(const std::vector<ScenProblem>& problems, const OccupancyGrid& grid,
                         const std::string& scen_path);

/// The map a scenario file refers to: `explicit_map` when given; else the path its first line
/// names, if that file exists (as written, then relative to the .scen's folder, then its bare
/// file name in that folder, since older files name paths such as maps/dao/arena.map);
/// else the .scen path without its ".scen" suffix. Throws InputError when none exists.
std::string ResolveScenMap(const std::string& scen_path, const std::vector<ScenProblem>& problems,
                           const std::string& explicit_map = "");

}  // namespace navbed::map
