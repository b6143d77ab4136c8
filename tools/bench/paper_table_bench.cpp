// The paper's Table 1 over many maps instead of one: 1000 random 20x20 grids (30% of cells
// blocked, seeds 1..1000), start at the bottom-left corner and goal at the top-right (both
// cells forced free, as the paper places start and goal on free cells), draws with no path
// skipped and counted. For each planner: mean and 95% interval (normal approximation,
// mean +- 1.96 sd / sqrt(n)) of the raw path length, the smoothed length (safety distance
// 0.3 m: a 0.2 m robot + 0.1 m), bends and turning of the smoothed path, expansions and
// microseconds per query; and the improved A*'s fallback rate.
//
//   build/release/tools/bench/paper_table_bench [maps=1000] [blocked=0.3]

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "planning/path_metrics.hpp"
#include "planning/planners.hpp"
#include "planning/smoothing.hpp"

using namespace navbed;

namespace {

struct Stat {
  std::vector<double> values;
  void Add(double v) { values.push_back(v); }
  std::string Interval(int decimals) const {
    const double n = static_cast<double>(values.size());
    double sum = 0, sum_sq = 0;
    for (double v : values) sum += v, sum_sq += v * v;
    const double mean = sum / n;
    const double sd = n > 1 ? std::sqrt(std::max(0.0, (sum_sq - n * mean * mean) / (n - 1))) : 0.0;
    char text[64];
    std::snprintf(text, sizeof text, "%.*f +- %.*f", decimals, mean, decimals, 1.96 * sd / std::sqrt(n));
    return text;
  }
};

}  // namespace

int main(int argc, char** argv) {
  const int maps = argc > 1 ? std::atoi(argv[1]) : 1000;
  const double blocked = argc > 2 ? std::atof(argv[2]) : 0.3;
  const std::vector<std::string>& names = planning::GridPlannerNames();
  std::map<std::string, Stat> length, smoothed, bends, turning, expanded, micros;
  int solvable = 0, unsolvable = 0, fallbacks = 0;
  planning::SmoothingConfig smoothing;
  smoothing.safety_distance_m = 0.3;
  std::map<std::string, std::unique_ptr<planning::GlobalPlanner>> planners;
  for (const std::string& name : names) planners[name] = planning::MakeGridPlanner(name);
  for (int seed = 1; seed <= maps; ++seed) {
    Rng rng = Rng::ForStream(static_cast<std::uint64_t>(seed), "paper_table/map");
    map::OccupancyGrid grid(20, 20, 1.0);
    for (int j = 0; j < 20; ++j) {
      for (int i = 0; i < 20; ++i) grid.SetBlocked(Cell{i, j}, rng.Bernoulli(blocked));
    }
    const Cell start{0, 0}, goal{19, 19};
    grid.SetBlocked(start, false);
    grid.SetBlocked(goal, false);
    const planning::PlanRequest request{start, goal, {}};
    if (planners["astar"]->Plan(grid, request).status != planning::PlanStatus::kSuccess) {
      ++unsolvable;
      continue;
    }
    ++solvable;
    for (const std::string& name : names) {
      const planning::PlanResult result = planners[name]->Plan(grid, request);
      const planning::PathMetrics metrics = planning::MeasurePath(
          grid, planning::SmoothCells(grid, result.cells, smoothing), 0.05, 2.0);
      length[name].Add(result.length_cells);
      smoothed[name].Add(metrics.length_m);
      bends[name].Add(metrics.bends);
      turning[name].Add(metrics.total_turning_rad * 180.0 / 3.14159265358979323846);
      expanded[name].Add(static_cast<double>(result.expanded));
      micros[name].Add(result.time_us);
      if (name == "improved" && result.fallback) ++fallbacks;
    }
  }
  std::printf("%d random 20x20 maps, %.0f%% blocked: %d solvable, %d without a path (skipped); "
              "improved A* fell back to 8 directions on %d (%.1f%%)\n\n",
              maps, 100 * blocked, solvable, unsolvable, fallbacks, 100.0 * fallbacks / solvable);
  std::printf("| planner | length m | smoothed m | bends | turning deg | expanded | us/query |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const std::string& name : names) {
    std::printf("| %s | %s | %s | %s | %s | %s | %s |\n", name.c_str(),
                length[name].Interval(3).c_str(), smoothed[name].Interval(3).c_str(),
                bends[name].Interval(2).c_str(), turning[name].Interval(1).c_str(),
                expanded[name].Interval(1).c_str(), micros[name].Interval(2).c_str());
  }
  return 0;
}
