#include "cli/plan_command.hpp"

#include "cli/plan_figure.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "core/error.hpp"
#include "core/text.hpp"
#include "map/map_io.hpp"
#include "map/yaml_document.hpp"
#include "planning/path_metrics.hpp"
#include "planning/planners.hpp"
#include "planning/smoothing.hpp"
#include "scenario/scenario_io.hpp"

namespace navbed::cli {
namespace {

struct Query {
  map::OccupancyGrid grid;
  Cell start, goal;
  double safety_distance_m = 0.0;  // for smoothing: the robot's radius + margin, or --clearance
};


Cell ParseFileCell(const std::string& text, const char* flag, const map::OccupancyGrid& grid,
                   bool rows_from_top) {
  const std::size_t comma = text.find(',');
  const auto x = comma == std::string::npos ? std::nullopt : ParseInt(std::string_view(text).substr(0, comma));
  const auto y = comma == std::string::npos ? std::nullopt : ParseInt(std::string_view(text).substr(comma + 1));
  if (!x || !y) {
    throw InputError(Problem{SourceLocation{flag, 0, 0}, "", text, "must be X,Y (integers)"});
  }
  const Cell cell{static_cast<int>(*x), rows_from_top ? grid.height() - 1 - static_cast<int>(*y)
                                                      : static_cast<int>(*y)};
  if (!grid.InBounds(cell)) {
    throw InputError(Problem{SourceLocation{flag, 0, 0}, "", text,
                             "is outside the " + std::to_string(grid.width()) + "x" +
                                 std::to_string(grid.height()) + " map"});
  }
  return cell;
}

Query LoadQuery(const PlanOptions& options) {
  const std::string extension = std::filesystem::path(options.file).extension().string();
  const bool map_file = extension == ".map" ||
                        ((extension == ".yaml" || extension == ".yml") && !options.from.empty());
  if (map_file) {
    if (options.from.empty() || options.to.empty()) {
      throw InputError(Problem{SourceLocation{options.file, 0, 0}, "", "",
                               "a map file needs --from X,Y and --to X,Y"});
    }
    Query query{map::LoadMap(options.file), {}, {}};
    const bool rows_from_top = extension == ".map";
    query.start = ParseFileCell(options.from, "--from", query.grid, rows_from_top);
    query.goal = ParseFileCell(options.to, "--to", query.grid, rows_from_top);
    return query;
  }
  std::vector<scenario::Override> overrides;
  for (const std::string& text : options.overrides) overrides.push_back({text});
  scenario::LoadedScenario loaded = scenario::LoadScenario(options.file, overrides);
  const scenario::Scenario& s = loaded.scenario;
  // Validation guarantees both points lie on free cells of the known map.
  const Cell start = *loaded.grid.CellContaining(Vec2(s.start.x_m, s.start.y_m));
  const Cell goal = *loaded.grid.CellContaining(Vec2(s.goal.x_m, s.goal.y_m));
  return Query{std::move(loaded.grid), start, goal, s.robot.radius_m + planning::kSafetyMarginM};
}

}  // namespace

int RunPlan(const PlanOptions& options) {
  Query query = LoadQuery(options);
  if (options.clearance_m >= 0.0) query.safety_distance_m = options.clearance_m;
  planning::SmoothingConfig smoothing;
  smoothing.safety_distance_m = query.safety_distance_m;
  std::vector<std::string> names = planning::GridPlannerNames();
  if (options.planner != "all") names = {options.planner};
  const double res = query.grid.resolution_m();
  if (options.format == "table") {
    std::printf("%-9s %10s %9s %9s %11s %6s %12s %12s %9s\n", "planner", "length_m", "time_ms",
                "expanded", "smoothed_m", "bends", "turning_deg", "min_clear_m", "fallback");
  }
  std::vector<FigurePath> figure;
  // The 8-connected optimum, for the ratio of any-angle and smoothed paths to it.
  const planning::PlanResult optimum = planning::MakeGridPlanner("astar")->Plan(
      query.grid, planning::PlanRequest{query.start, query.goal, {}});
  for (const std::string& name : names) {
    const auto connectivity = options.connectivity == 4 ? planning::Connectivity::kFour
                                                        : planning::Connectivity::kEight;
    auto planner = planning::MakeGridPlanner(name, connectivity);
    if (!planner) {
      if (options.planner == "all") continue;  // eight-direction planners under --connectivity 4
      throw InputError(Problem{SourceLocation{"--planner", 0, 0}, "", name,
                               "is not available with --connectivity 4 (only dijkstra, bfs, astar)"});
    }
    // Plan twice and report the second: the first query sizes the planner's node arrays.
    planner->Plan(query.grid, planning::PlanRequest{query.start, query.goal, {}});
    const planning::PlanResult result =
        planner->Plan(query.grid, planning::PlanRequest{query.start, query.goal, {}});
    const bool found = result.status == planning::PlanStatus::kSuccess;
    const planning::SmoothPath smoothed =
        found ? planning::SmoothCells(query.grid, result.cells, smoothing) : planning::SmoothPath{};
    const planning::PathMetrics metrics =
        planning::MeasurePath(query.grid, smoothed, 0.25 * res);
    if (!options.svg.empty() && found) {
      FigurePath entry{name, {}, smoothed};
      for (const Cell& cell : result.cells) entry.raw_m.push_back(query.grid.CellCenter(cell));
      figure.push_back(std::move(entry));
    }
    if (options.format == "table") {
      std::printf("%-9s %10.4f %9.4f %9lld %11.4f %6d %12.1f %12.3f %9s\n", name.c_str(),
                  found ? result.length_cells * res : 0.0, result.time_us / 1000.0,
                  static_cast<long long>(result.expanded), metrics.length_m, metrics.bends,
                  metrics.total_turning_rad * 180.0 / 3.14159265358979323846,
                  metrics.min_clearance_m, result.fallback ? "yes" : "no");
    } else {
      nlohmann::json line = {{"planner", name},
                             {"status", std::string(planning::ToString(result.status))},
                             {"found", found},
                             {"length", result.length_cells},
                             {"length_m", result.length_cells * res},
                             {"expanded", result.expanded},
                             {"time_us", result.time_us},
                             {"fallback", result.fallback},
                             {"smoothed_length", metrics.length_m / res},
                             {"smoothed_length_m", metrics.length_m},
                             {"bends", metrics.bends},
                             {"total_turning_rad", metrics.total_turning_rad},
                             {"max_arc_curvature_per_m", metrics.max_arc_curvature_per_m},
                             {"min_clearance_m", metrics.min_clearance_m},
                             {"mean_clearance_m", metrics.mean_clearance_m},
                             {"safety_distance_m", query.safety_distance_m}};
      if (found && optimum.length_cells > 0.0) {
        line["length_ratio_to_8_connected_optimum"] = result.length_cells / optimum.length_cells;
        line["smoothed_ratio_to_8_connected_optimum"] = metrics.length_m / res / optimum.length_cells;
      }
      std::cout << line.dump() << '\n';
    }
  }
  if (!options.svg.empty()) WritePlanFigure(options.svg, query.grid, query.start, query.goal, figure);
  return 0;
}

}  // namespace navbed::cli
