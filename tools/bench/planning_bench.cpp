// Grid-planner speed on the Moving AI benchmark files: every line of each .scen, every
// planner, in one run, so the figures compare with each other on the same machine state.
// Prints a Markdown table: mean microseconds per query (search only: the map is loaded once),
// mean expansions, million expansions per second, and whether every length matched the
// file's optimum (relative 1e-5) for the optimal planners.
//
//   build/release/tools/bench/planning_bench [map...]      (default: the five reference maps)

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "map/map_io.hpp"
#include "map/moving_ai_scen.hpp"
#include "planning/planners.hpp"

using namespace navbed;

int main(int argc, char** argv) {
  std::vector<std::string> maps;
  for (int k = 1; k < argc; ++k) maps.emplace_back(argv[k]);
  if (maps.empty()) maps = {"random512-10-0", "maze512-1-0", "8room_000", "Berlin_0_256", "lak303d"};
  const std::string folder = std::string(NAVBED_SOURCE_DIR) + "/assets/maps/movingai/";
  std::printf("| map | planner | queries | us/query | expanded | M expansions/s | optimal |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const std::string& name : maps) {
    const map::OccupancyGrid grid = map::LoadMovingAiMap(folder + name + ".map");
    const std::vector<map::ScenProblem> problems = map::LoadScen(folder + name + ".map.scen");
    for (const char* planner_name : {"astar", "jps", "dijkstra", "improved", "bfs", "theta"}) {
      auto planner = planning::MakeGridPlanner(planner_name);
      planner->Plan(grid, planning::PlanRequest{problems[0].start(), problems[0].goal(), {}});  // warm-up
      double time_us = 0.0, expanded = 0.0;
      bool all_optimal = true;
      // The lines are sorted by length, so a slow planner that cannot do them all must not
      // stop after a prefix: ten passes over every 10th line, stopping only between passes
      // once 10 s have gone, keep each finished pass a sample of every bucket.
      const auto started = std::chrono::steady_clock::now();
      std::size_t done = 0;
      for (std::size_t pass = 0; pass < 10; ++pass) {
        if (pass > 0 && std::chrono::steady_clock::now() - started > std::chrono::seconds(10)) break;
        for (std::size_t k = pass; k < problems.size(); k += 10) {
          const map::ScenProblem& problem = problems[k];
          const planning::PlanResult result =
              planner->Plan(grid, planning::PlanRequest{problem.start(), problem.goal(), {}});
          time_us += result.time_us;
          expanded += static_cast<double>(result.expanded);
          all_optimal = all_optimal && result.status == planning::PlanStatus::kSuccess &&
                        std::abs(result.length_cells - problem.optimal_length) <=
                            1e-5 * problem.optimal_length;
          ++done;
        }
      }
      const double n = static_cast<double>(done);
      std::printf("| %s | %s | %zu | %.1f | %.0f | %.2f | %s |\n", name.c_str(), planner_name, done,
                  time_us / n, expanded / n, expanded / time_us,
                  std::string(planner_name) == "astar" || std::string(planner_name) == "jps" ||
                          std::string(planner_name) == "dijkstra"
                      ? (all_optimal ? "yes" : "NO")
                      : "-");
      std::fflush(stdout);
    }
  }
  return 0;
}
