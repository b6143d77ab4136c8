// The lidar tracker's cost per scan (control/scan_tracker.hpp): a recorded scene of the circle
// crossing's kind (5 walkers crossing a 4 m circle past a standing robot, a 360-beam 6 m
// lidar at 10 Hz on a 12 m open floor at 0.1 m cells, and the same with 20 walkers on a 6 m
// circle), its scans recorded first, then replayed through the tracker ROUNDS times; prints
// the median microseconds per scan over the rounds.
//   scan_tracker_bench [ROUNDS=9]

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "control/scan_tracker.hpp"
#include "crowd/orca.hpp"
#include "sim/world.hpp"

using namespace navbed;

namespace {

std::vector<sim::LidarScan> Record(int walkers, double circle_m) {
  const map::OccupancyGrid grid(120, 120, 0.1, Vec2(-6.0, -6.0));
  sim::World world(grid, sim::WorldConfig{}, sim::RobotSpec{});
  std::vector<crowd::AgentSpec> agents;
  for (int k = 0; k < walkers; ++k) {
    const double a = 2.0 * 3.14159265358979323846 * (k + 0.3) / walkers;
    crowd::AgentSpec agent;
    agent.route_m = {circle_m * Vec2(std::cos(a), std::sin(a)), -circle_m * Vec2(std::cos(a), std::sin(a))};
    agent.route_end = crowd::RouteEnd::kPingPong;
    agents.push_back(agent);
  }
  world.SetCrowd(std::make_unique<crowd::Crowd>(agents, std::make_unique<crowd::OrcaModel>(),
                                                std::make_shared<const crowd::StaticObstacles>(grid), 0.1),
                 false);
  sim::LidarConfig lidar;
  lidar.beams = 360;
  lidar.max_range_m = 6.0;
  lidar.noise_std_m = 0.01;
  Rng noise(1);
  std::vector<sim::LidarScan> scans;
  for (int cycle = 0; cycle < 200; ++cycle) {
    for (int k = 0; k < 24; ++k) world.Step();
    scans.push_back(world.ScanGrid(lidar, noise));
  }
  return scans;
}

}  // namespace

int main(int argc, char** argv) {
  const int rounds = argc > 1 ? std::atoi(argv[1]) : 9;
  const map::OccupancyGrid grid(120, 120, 0.1, Vec2(-6.0, -6.0));
  for (const auto& [walkers, circle] : {std::pair{5, 4.0}, std::pair{20, 5.0}}) {
    const std::vector<sim::LidarScan> scans = Record(walkers, circle);
    std::vector<double> us;
    std::size_t reported = 0;
    for (int round = 0; round < rounds; ++round) {
      control::ScanTracker tracker;
      const auto start = std::chrono::steady_clock::now();
      for (const sim::LidarScan& s : scans) {
        tracker.Update(control::ScanView{s.pose, &s.angles_rad, &s.ranges_m, s.max_range_m}, grid, s.time_s);
        reported += tracker.tracks().size();
      }
      us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count() /
                   static_cast<double>(scans.size()));
    }
    std::sort(us.begin(), us.end());
    std::printf("%d walkers: %.1f us per scan (median of %d rounds; min %.1f, max %.1f), %.1f tracks per scan\n",
                walkers, us[us.size() / 2], rounds, us.front(), us.back(),
                static_cast<double>(reported) / (rounds * scans.size()));
  }
  return 0;
}
