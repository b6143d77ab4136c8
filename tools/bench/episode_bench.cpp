// Episode speed (issue "Fusion navigation"), in one run on one core:
//  - the control cycle (rolling-window update + fusion step + DWA) per cycle: mean and p99;
//  - the real-time factor of whole headless episodes (sim time / wall time), per scenario;
//  - what the same episodes cost without planning: the world (physics + lidar) stepped for as
//    long with the wheels held, so the planner's share is the difference.
//
//   build/release/tools/bench/episode_bench [SEEDS [SCENARIO...]]   (default 20 seeds; the
//   scenarios below, relative to scenarios/)

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "episode/episode_runner.hpp"
#include "episode/statistics.hpp"
#include "episode/world_builder.hpp"
#include "scenario/scenario_io.hpp"
#include "sim/lidar.hpp"

using namespace navbed;
using Clock = std::chrono::steady_clock;

namespace {

double Seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

using episode::Percentile;

// The world alone for `sim_s` seconds: physics every step, a grid scan at the lidar rate.
double WorldOnlySeconds(const scenario::LoadedScenario& loaded, std::uint64_t seed, double sim_s) {
  const scenario::Scenario& s = loaded.scenario;
  const auto started = Clock::now();
  auto world = episode::BuildWorld(loaded, seed);
  const sim::LidarConfig lidar = episode::LidarConfigFor(s);
  Rng rng = Rng::ForStream(seed, "lidar");
  const int per_scan = static_cast<int>(std::lround(s.sim.physics_hz / s.lidar.rate_hz));
  const auto steps = static_cast<std::int64_t>(sim_s * s.sim.physics_hz);
  world->CommandWheels(2.0, 2.2);
  for (std::int64_t k = 0; k < steps; ++k) {
    if (k % per_scan == 0) world->ScanGrid(lidar, rng);
    world->Step();
  }
  return Seconds(started);
}

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 20;
  const std::string root = NAVBED_SOURCE_DIR "/scenarios/";
  std::vector<std::string> names{"paper/fusion_unknown_obstacles.yaml", "paper/random_20x20.yaml",
                                 "paper/static_20x20.yaml", "dynamic/crossing_paths.yaml",
                                 "corridor/oncoming.yaml", "maps/arena_diagonal.yaml",
                                 "maps/berlin_city.yaml", "maps/warehouse_crossing.yaml"};
  if (argc > 2) names.assign(argv + 2, argv + argc);
  std::printf("| scenario | episodes | arrived | sim s (mean) | RTF median | RTF min | cycle mean ms | "
              "cycle p99 ms (median / worst episode) | world-only RTF | planner share |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& name : names) {
    const scenario::LoadedScenario loaded = scenario::LoadScenario(root + name);
    std::vector<double> rtf, cycle_mean, cycle_p99;
    double sim_total = 0.0, wall_total = 0.0, world_total = 0.0;
    int arrived = 0;
    for (int seed = 1; seed <= seeds; ++seed) {
      const episode::EpisodeResult r = episode::RunEpisode(loaded, static_cast<std::uint64_t>(seed));
      arrived += r.outcome == "arrived";
      rtf.push_back(r.real_time_factor);
      cycle_mean.push_back(r.control_ms_mean);
      cycle_p99.push_back(r.control_ms_p99);
      sim_total += r.time_s;
      wall_total += r.wall_s;
      world_total += WorldOnlySeconds(loaded, static_cast<std::uint64_t>(seed), r.time_s);
    }
    double mean_cycle = 0.0;
    for (double m : cycle_mean) mean_cycle += m / static_cast<double>(cycle_mean.size());
    std::printf("| %s | %d | %d | %.1f | %.0f | %.0f | %.3f | %.3f / %.3f | %.0f | %.0f %% |\n",
                name.c_str(), seeds, arrived, sim_total / seeds, Percentile(rtf, 0.5),
                Percentile(rtf, 0.0), mean_cycle, Percentile(cycle_p99, 0.5),
                *std::max_element(cycle_p99.begin(), cycle_p99.end()), sim_total / world_total,
                100.0 * (wall_total - world_total) / wall_total);
    std::fflush(stdout);
  }
  return 0;
}
