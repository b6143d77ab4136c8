#pragma once
/// `navbed scen FILE.scen [--map FILE.map] --planner NAME [--format jsonl|summary]`: runs every
/// line of a Moving AI scenario file (DESIGN.md contract) and prints one JSON object per line,
/// {"index", "found", "length", "optimal", "expanded", "time_us"}, lengths in cells, or a
/// summary (solved, mean and max length/optimal, mean expansions, mean microseconds per query).

#include <string>

namespace navbed::cli {

struct ScenOptions {
  std::string scen_file;
  std::string map_file;   ///< empty: found as DESIGN.md says
  std::string planner = "astar";
  std::string format = "jsonl";
  bool smooth = false;       ///< add "smoothed_length" (cells) after the paper's smoothing
  double clearance_m = 0.0;  ///< smoothing safety distance, in cells (the maps' 1 m cells)
};

int RunScen(const ScenOptions& options);

}  // namespace navbed::cli
