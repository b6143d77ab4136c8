#include "cli/scen_command.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>

#include "core/error.hpp"
#include "map/map_io.hpp"
#include "map/moving_ai_scen.hpp"
#include "planning/planners.hpp"
#include "planning/smoothing.hpp"

namespace navbed::cli {

int RunScen(const ScenOptions& options) {
  const std::vector<map::ScenProblem> problems = map::LoadScen(options.scen_file);
  const std::string map_file = map::ResolveScenMap(options.scen_file, problems, options.map_file);
  const map::OccupancyGrid grid = map::LoadMovingAiMap(map_file);
  map::CheckScenAgainstMap(problems, grid, options.scen_file);
  std::unique_ptr<planning::GlobalPlanner> planner = planning::MakeGridPlanner(options.planner);
  if (!planner) {
    std::string known;
    for (const std::string& name : planning::GlobalPlannerNames()) known += " " + name;
    throw InputError(Problem{SourceLocation{"--planner", 0, 0}, "", options.planner,
                             "unknown planner (known:" + known + ")"});
  }
  std::size_t solved = 0;
  double ratio_sum = 0.0, ratio_max = 0.0, expanded_sum = 0.0, time_sum = 0.0;
  for (std::size_t index = 0; index < problems.size(); ++index) {
    const map::ScenProblem& problem = problems[index];
    const planning::PlanResult result =
        planner->Plan(grid, planning::PlanRequest{problem.start(), problem.goal(), {}});
    const bool found = result.status == planning::PlanStatus::kSuccess;
    expanded_sum += static_cast<double>(result.expanded);
    time_sum += result.time_us;
    if (found) {
      ++solved;
      const double ratio =
          problem.optimal_length > 0.0 ? result.length_cells / problem.optimal_length : 1.0;
      ratio_sum += ratio;
      ratio_max = std::max(ratio_max, ratio);
    }
    if (options.format == "jsonl") {
      nlohmann::json line = {{"index", index},
                             {"found", found},
                             {"length", found ? result.length_cells : 0.0},
                             {"optimal", problem.optimal_length},
                             {"expanded", result.expanded},
                             {"time_us", result.time_us}};
      if (result.fallback) line["fallback"] = true;
      if (options.smooth) {
        planning::SmoothingConfig config;
        config.safety_distance_m = options.clearance_m;
        line["smoothed_length"] =
            found ? planning::SmoothCells(grid, result.cells, config).length_m() : 0.0;
      }
      std::cout << line.dump() << '\n';
    }
  }
  if (options.format == "summary") {
    const double n = static_cast<double>(std::max<std::size_t>(1, problems.size()));
    std::printf("%s on %s: solved %zu/%zu, length/optimal mean %.6f max %.6f, "
                "expanded mean %.1f, %.2f us per query\n",
                std::string(planner->name()).c_str(), map_file.c_str(), solved, problems.size(),
                solved ? ratio_sum / static_cast<double>(solved) : 0.0, ratio_max,
                expanded_sum / n, time_sum / n);
  }
  return 0;
}

}  // namespace navbed::cli
