#include "episode/world_builder.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "scenario/scenario_io.hpp"

namespace navbed::episode {
namespace {

const std::string kScenario =
    std::string(NAVBED_SOURCE_DIR) + "/scenarios/dynamic/moving_and_appearing.yaml";

// The example scenario's obstacles move as their keys say: the waypoint walker stays on its
// segment and moves, the linear box keeps its speed, the wanderer stays in its area, the
// timed one appears at 20 s; and the same seed gives the same world.
TEST(BuildWorld, TheExampleScenarioMovesAsWritten) {
  const scenario::LoadedScenario loaded = scenario::LoadScenario(kScenario);
  auto world = BuildWorld(loaded, 11);
  auto again = BuildWorld(loaded, 11);
  ASSERT_EQ(world->moving_bodies().size(), 5u);
  const Vec2 walker_start = world->moving_bodies()[0].position_m;
  for (int step = 1; step <= 240 * 25; ++step) {
    world->Step();
    again->Step();
    const auto bodies = world->moving_bodies();
    ASSERT_NEAR(bodies[0].position_m.y(), 8.5, 1e-9);
    ASSERT_GE(bodies[0].position_m.x(), 5.5 - 1e-9);
    ASSERT_LE(bodies[0].position_m.x(), 15.5 + 1e-9);
    const Vec2 p = bodies[2].position_m;
    ASSERT_TRUE(p.x() >= 14.0 - 1e-9 && p.x() <= 18.0 + 1e-9 && p.y() >= 12.0 - 1e-9 &&
                p.y() <= 16.0 + 1e-9);
    ASSERT_EQ(bodies[4].present, world->time_s() >= 20.0 - 1e-9) << world->time_s();
    ASSERT_NEAR(bodies[1].velocity_mps.norm(), std::hypot(0.3, 0.2), 1e-12);
  }
  EXPECT_GT((world->moving_bodies()[0].position_m - walker_start).norm(), 1.0);
  EXPECT_EQ(world->StateHash(), again->StateHash());
}

// A fixed unknown cell is part of the true static world (the mesh and the lidar's grid), not
// a body: a beam towards it stops at its face.
TEST(BuildWorld, UnknownCellsAreStaticWorldNotBodies) {
  const scenario::LoadedScenario loaded = scenario::LoadScenario(
      std::string(NAVBED_SOURCE_DIR) + "/scenarios/paper/fusion_unknown_obstacles.yaml",
      {{"start.x_m=10.5"}, {"start.y_m=9.5"}});  // cell (10, 9), two cells west of (12, 9)
  ASSERT_EQ(loaded.scenario.unknown_obstacles.cells.size(), 1u);
  ASSERT_FALSE(loaded.grid.IsBlocked(Cell{12, 9}));
  auto world = BuildWorld(loaded, 1);
  EXPECT_TRUE(world->moving_bodies().empty());
  sim::LidarConfig lidar;
  lidar.beams = 1;
  lidar.fov_rad = 1e-9;  // one beam straight ahead (+x)
  lidar.max_range_m = 6.0;
  Rng rng(1);
  const sim::LidarScan scan = world->ScanGrid(lidar, rng);
  ASSERT_EQ(scan.ranges_m.size(), 1u);
  EXPECT_NEAR(scan.ranges_m[0], 12.0 - 10.5, 1e-9);  // the cell's west face at x = 12
}

// The motors default to the robot's limits over the wheel radius; `motors` overrides them.
TEST(RobotSpecFor, MotorsDefaultToTheRobotsLimits) {
  const scenario::LoadedScenario loaded = scenario::LoadScenario(kScenario);
  const sim::RobotSpec spec = RobotSpecFor(loaded.scenario);
  EXPECT_DOUBLE_EQ(spec.motors.max_wheel_speed_radps, 1.0 / 0.05);
  EXPECT_DOUBLE_EQ(spec.motors.max_wheel_accel_radps2, 1.0 / 0.05);
  const scenario::LoadedScenario weak = scenario::LoadScenario(
      kScenario, {{"motors.max_wheel_accel_radps2=5"}, {"motors.latency_s=0.1"}});
  EXPECT_DOUBLE_EQ(RobotSpecFor(weak.scenario).motors.max_wheel_accel_radps2, 5.0);
  EXPECT_DOUBLE_EQ(RobotSpecFor(weak.scenario).motors.latency_s, 0.1);
}

}  // namespace
}  // namespace navbed::episode
