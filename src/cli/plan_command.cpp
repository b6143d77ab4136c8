#include "cli/plan_command.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "core/error.hpp"
#include "core/text.hpp"
#include "map/map_io.hpp"
#include "map/yaml_document.hpp"
#include "planning/planners.hpp"
#include "scenario/scenario_io.hpp"

namespace navbed::cli {
namespace {

struct Query {
  map::OccupancyGrid grid;
  Cell start, goal;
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
  return Query{std::move(loaded.grid), start, goal};
}

}  // namespace

int RunPlan(const PlanOptions& options) {
  const Query query = LoadQuery(options);
  std::vector<std::string> names = planning::GridPlannerNames();
  if (options.planner != "all") names = {options.planner};
  const double res = query.grid.resolution_m();
  if (options.format == "table") {
    std::printf("%-10s %14s %12s %10s %9s\n", "planner", "length_m", "time_ms", "expanded",
                "fallback");
  }
  for (const std::string& name : names) {
    auto planner = planning::MakeGridPlanner(name);
    if (!planner) {
      throw InputError(Problem{SourceLocation{"--planner", 0, 0}, "", name,
                               "unknown planner (known: dijkstra bfs astar improved, or all)"});
    }
    // Plan twice and report the second: the first query sizes the planner's node arrays.
    planner->Plan(query.grid, planning::PlanRequest{query.start, query.goal, {}});
    const planning::PlanResult result =
        planner->Plan(query.grid, planning::PlanRequest{query.start, query.goal, {}});
    const bool found = result.status == planning::PlanStatus::kSuccess;
    if (options.format == "table") {
      std::printf("%-10s %14.4f %12.4f %10lld %9s\n", name.c_str(),
                  found ? result.length_cells * res : 0.0, result.time_us / 1000.0,
                  static_cast<long long>(result.expanded), result.fallback ? "yes" : "no");
    } else {
      nlohmann::json line = {{"planner", name},
                             {"status", std::string(planning::ToString(result.status))},
                             {"found", found},
                             {"length", result.length_cells},
                             {"length_m", result.length_cells * res},
                             {"expanded", result.expanded},
                             {"time_us", result.time_us},
                             {"fallback", result.fallback}};
      std::cout << line.dump() << '\n';
    }
  }
  return 0;
}

}  // namespace navbed::cli
