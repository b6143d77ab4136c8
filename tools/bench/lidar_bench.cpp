// The grid lidar's cost per ray, the cell walk against the block walk (map::FirstBlocked), in
// one run: alternating rounds of the same rays from random free poses (each map's own lidar:
// its scenario's, or a 360-beam 8 m one), the fastest round of each, and a check that every
// range is the same to the bit.
//
//   tools/bench/lidar [SCENARIO.yaml...]   (the shipped set when none is given)

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <numeric>
#include <string>
#include <vector>

#include "core/angles.hpp"
#include "core/rng.hpp"
#include "map/block_grid.hpp"
#include "map/map_io.hpp"
#include "scenario/scenario_io.hpp"
#include "sim/grid_lidar.hpp"

using namespace navbed;
using Clock = std::chrono::steady_clock;

namespace {

struct Case {
  std::string label;
  map::OccupancyGrid grid;
  int beams = 360;
  double fov_rad = 2 * kPi, range_m = 8.0;
};

Case FromScenario(const std::string& path) {
  const scenario::LoadedScenario s = scenario::LoadScenario(path);
  return Case{s.scenario.name, s.grid, s.scenario.lidar.beams, s.scenario.lidar.fov_rad,
              s.scenario.lidar.range_m};
}

void Measure(const Case& c) {
  Rng rng(1);
  std::vector<Vec2> origins;
  while (origins.size() < 300) {
    const Vec2 p =
        c.grid.origin_m() + Vec2(rng.Uniform(0, c.grid.width() * c.grid.resolution_m()),
                                 rng.Uniform(0, c.grid.height() * c.grid.resolution_m()));
    if (c.grid.IsFree(*c.grid.CellContaining(p))) origins.push_back(p);
  }
  const map::BlockGrid blocks(c.grid);
  const auto scan = [&](const map::BlockGrid* b, std::vector<double>& ranges) {
    ranges.clear();
    for (const Vec2& o : origins) {
      for (int k = 0; k < c.beams; ++k) {
        const double angle = -0.5 * c.fov_rad + c.fov_rad * k / c.beams;
        ranges.push_back(sim::CastRay(c.grid, o, angle, c.range_m, {}, {}, b));
      }
    }
  };
  double best[2] = {1e30, 1e30};
  std::vector<double> ranges[2];
  for (int round = 0; round < 5; ++round) {
    for (int variant = 0; variant < 2; ++variant) {
      const auto started = Clock::now();
      scan(variant ? &blocks : nullptr, ranges[variant]);
      const double ns = std::chrono::duration<double, std::nano>(Clock::now() - started).count() /
                        static_cast<double>(ranges[variant].size());
      best[variant] = std::min(best[variant], ns);
    }
  }
  const long differ = std::inner_product(ranges[0].begin(), ranges[0].end(), ranges[1].begin(), 0L,
                                         std::plus<>(), std::not_equal_to<>());
  double mean = 0.0;
  for (double r : ranges[0]) mean += r / static_cast<double>(ranges[0].size());
  std::printf("| %s | %d x %d, %.3g m | %d beams, %.3g m | %.2f m | %.0f | %.0f | %.2f | %ld |\n",
              c.label.c_str(), c.grid.width(), c.grid.height(), c.grid.resolution_m(), c.beams,
              c.range_m, mean, best[0], best[1], best[0] / best[1], differ);
}

}  // namespace

int main(int argc, char** argv) {
  std::printf(
      "| map | grid | lidar | mean range | cell walk ns/ray | block walk ns/ray | ratio | ranges "
      "that differ |\n"
      "|---|---|---|---|---|---|---|---|\n");
  const std::string root = NAVBED_SOURCE_DIR;
  std::vector<Case> cases;
  if (argc > 1) {
    for (int k = 1; k < argc; ++k) cases.push_back(FromScenario(argv[k]));
  } else {
    cases.push_back(FromScenario(root + "/scenarios/paper/static_20x20.yaml"));
    cases.push_back(FromScenario(root + "/scenarios/barn/world_120.yaml"));
    cases.push_back(Case{"maze512-1-0 (1 m cells)",
                         map::LoadMovingAiMap(root + "/assets/maps/movingai/maze512-1-0.map")});
    cases.push_back(
        Case{"warehouse (ROS)", map::LoadRosMap(root + "/assets/maps/rosmaps/warehouse.yaml")});
  }
  for (const Case& c : cases) Measure(c);
  return 0;
}
