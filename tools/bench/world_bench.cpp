// Physics-world and lidar speed (issue "Physics world"), in one run:
//  - world build time and memory from each map (the static mesh of merged rectangles);
//  - physics steps per second with the robot driving arcs among 5 moving bodies;
//  - grid-lidar rays per second from random free poses (360-beam scans, 6 m range).
//
//   build/release/tools/bench/world_bench

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

#include "core/angles.hpp"
#include "core/rng.hpp"
#include "map/distance_field.hpp"
#include "map/map_io.hpp"
#include "scenario/scenario_io.hpp"
#include "sim/grid_lidar.hpp"
#include "sim/world.hpp"

using namespace navbed;
using Clock = std::chrono::steady_clock;

namespace {

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// Resident memory of this process, MiB (Linux).
double ResidentMiB() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  }
  return 0.0;
}

void Measure(const std::string& label, const map::OccupancyGrid& grid) {
  // A free start with room around it.
  Rng rng(1);
  Vec2 start;
  do {
    start = grid.origin_m() + Vec2(rng.Uniform(0, grid.width() * grid.resolution_m()),
                                   rng.Uniform(0, grid.height() * grid.resolution_m()));
  } while (map::PointClearance(grid, start, 0.4) < 0.4);  // a maze corridor has 0.5 m
  sim::RobotSpec robot;
  robot.start = Pose2{start, 0.0};
  const double memory_before = ResidentMiB();
  const auto build_started = Clock::now();
  sim::World world(grid, sim::WorldConfig{}, robot);
  const double build_s = Seconds(build_started);
  const double memory_mib = ResidentMiB() - memory_before;
  // Five moving bodies crossing near the robot (the benchmark setting).
  for (int k = 0; k < 5; ++k) {
    const Vec2 a = start + Vec2(-2.0, -1.0 + 0.5 * k), b = start + Vec2(2.0, -1.0 + 0.5 * k);
    world.AddMovingBody(sim::MovingBodySpec{
        k % 2 == 1, 0.2, 0.5, sim::WaypointMotion({a, b}, 0.3 + 0.1 * k, sim::WaypointMotion::Loop::kPingPong),
        {}, {}});
  }
  world.CommandWheels(8.0, 12.0);  // a slow arc
  const int steps = 200000;
  const auto step_started = Clock::now();
  for (int k = 0; k < steps; ++k) world.Step();
  const double steps_per_s = steps / Seconds(step_started);

  const int scans = 2000, beams = 360;
  double sink = 0.0;
  std::vector<Vec2> origins;
  while (static_cast<int>(origins.size()) < scans) {
    const Vec2 p = grid.origin_m() + Vec2(rng.Uniform(0, grid.width() * grid.resolution_m()),
                                          rng.Uniform(0, grid.height() * grid.resolution_m()));
    if (grid.IsFree(*grid.CellContaining(p))) origins.push_back(p);
  }
  const auto lidar_started = Clock::now();
  for (const Vec2& origin : origins) {
    for (int b = 0; b < beams; ++b) sink += sim::CastRay(grid, origin, -kPi + 2 * kPi * b / beams, 6.0);
  }
  const double rays_per_s = scans * beams / Seconds(lidar_started);
  // The Bullet backend, from the robot's pose (200 scans of 360 beams).
  sim::LidarConfig lidar;
  Rng noise(2);
  const auto bullet_started = Clock::now();
  for (int k = 0; k < 200; ++k) sink += world.ScanBullet(lidar, noise).ranges_m[0];
  const double bullet_rays_per_s = 200.0 * lidar.beams / Seconds(bullet_started);
  std::printf("| %s | %zu | %.3f | %.1f | %.0f | %.2f | %.3f |\n", label.c_str(),
              world.static_rectangles(), build_s, memory_mib, steps_per_s, rays_per_s / 1e6,
              bullet_rays_per_s / 1e6 + 0 * sink);
}

}  // namespace

int main() {
  std::printf("| map | mesh rectangles | world build s | build MiB | physics steps/s (robot + 5 bodies) | "
              "grid lidar M rays/s | bullet lidar M rays/s |\n|---|---|---|---|---|---|---|\n");
  const std::string maps = std::string(NAVBED_SOURCE_DIR) + "/assets/maps/";
  Measure("paper 20x20", scenario::LoadScenario(std::string(NAVBED_SOURCE_DIR) +
                                                "/scenarios/paper/static_20x20.yaml")
                            .grid);
  for (const char* name : {"random512-10-0", "maze512-1-0", "8room_000"}) {
    Measure(name, map::LoadMovingAiMap(maps + "movingai/" + name + ".map"));
  }
  Measure("warehouse (ROS, 1006x1674)", map::LoadRosMap(maps + "rosmaps/warehouse.yaml"));
  return 0;
}
