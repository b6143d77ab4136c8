#pragma once
/// `navbed plan SCENARIO.yaml | MAP --from X,Y --to X,Y [--planner NAME|all]
/// [--format table|json] [--set key=value]...`: plans on the known map of a scenario (start and
/// goal cells from its start and goal points) or on a map file (cells in the file's own
/// indexing: Moving AI x, y with y from the top). Prints the paper's Table 1 columns (path
/// length in m, computing time in ms, expanded nodes) per planner, or one JSON object per
/// planner with the `navbed scen` fields, and for each path smoothed by the paper's steps
/// (safety distance: the robot's radius + 0.1 m, or --clearance) its length, bends, total
/// turning and minimum clearance.

#include <string>
#include <vector>

namespace navbed::cli {

struct PlanOptions {
  std::string file;
  std::string from;  ///< "X,Y" with a map file
  std::string to;
  std::string planner = "all";
  std::string format = "table";
  int connectivity = 8;       ///< 8 (Moving AI) or 4 (the paper's four-way grid)
  std::string svg;            ///< write the paper-style figure here when not empty
  double clearance_m = -1.0;  ///< smoothing safety distance, m; < 0: the default above
  std::vector<std::string> overrides;
};

int RunPlan(const PlanOptions& options);

}  // namespace navbed::cli
