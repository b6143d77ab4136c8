// Pedestrians in the physics world: bodies that follow the crowd, seen by the lidar and the
// truth tracker, attributed by the contact monitor; a visible robot is avoided, an invisible
// one walked into.

#include <gtest/gtest.h>

#include <cmath>

#include "crowd/orca.hpp"
#include "sim/sensor.hpp"
#include "sim/world.hpp"

namespace navbed::sim {
namespace {

std::unique_ptr<crowd::Crowd> OneWalker(Vec2 from, Vec2 to, const map::OccupancyGrid& grid) {
  crowd::AgentSpec agent;
  agent.route_m = {from, to};
  return std::make_unique<crowd::Crowd>(std::vector<crowd::AgentSpec>{agent},
                                        std::make_unique<crowd::OrcaModel>(),
                                        std::make_shared<const crowd::StaticObstacles>(grid));
}

RobotSpec RobotAt(Vec2 p) {
  RobotSpec robot;
  robot.radius_m = 0.3;
  robot.start = Pose2{p, 0.0};
  return robot;
}

TEST(CrowdWorld, AgentBodiesFollowTheCrowdAndTheTrackerAndLidarSeeThem) {
  const map::OccupancyGrid grid(100, 100, 0.1);
  World world(grid, WorldConfig{}, RobotAt(Vec2(1.0, 5.0)));
  world.SetCrowd(OneWalker(Vec2(5.0, 2.0), Vec2(5.0, 8.0), grid), false);
  for (int k = 0; k < 240; ++k) world.Step();
  const crowd::AgentState& agent = world.crowd()->agents()[0];
  const std::vector<MovingBodyState> bodies = world.moving_bodies();
  ASSERT_EQ(bodies.size(), 1u);
  EXPECT_EQ(bodies[0].agent, 0);
  EXPECT_EQ(bodies[0].position_m, agent.disc.p_m);
  EXPECT_NEAR(agent.disc.p_m.y(), 3.0, 0.02);  // 1 m/s for 1 s
  TruthTracker tracker(10.0);
  const SensorReading tracks = tracker.Read(world);
  ASSERT_EQ(tracks.tracks.size(), 1u);
  EXPECT_EQ(tracks.tracks[0].p_m, agent.disc.p_m);
  EXPECT_EQ(tracks.tracks[0].v_mps, agent.disc.v_mps);
  EXPECT_EQ(tracks.tracks[0].radius_m, 0.3);
  // The beam straight at the walker returns its near surface.
  LidarConfig lidar;
  lidar.beams = 1;
  lidar.fov_rad = 0.0;
  lidar.max_range_m = 8.0;
  const Vec2 to = agent.disc.p_m - world.robot_pose().p_m;
  world.SetRobotPose(Pose2{world.robot_pose().p_m, std::atan2(to.y(), to.x())});
  Rng rng(1);
  const LidarScan scan = world.ScanGrid(lidar, rng);
  EXPECT_NEAR(scan.ranges_m[0], to.norm() - 0.3, 1e-6);
}

TEST(CrowdWorld, AnInvisibleRobotIsWalkedIntoAVisibleOneIsAvoided) {
  const map::OccupancyGrid grid(100, 100, 0.1);
  for (const bool visible : {false, true}) {
    World world(grid, WorldConfig{}, RobotAt(Vec2(5.0, 5.0)));  // standing in the walker's way
    world.SetCrowd(OneWalker(Vec2(2.0, 5.0), Vec2(8.0, 5.0), grid), visible);
    for (int k = 0; k < 240 * 8; ++k) world.Step();
    if (visible) {
      EXPECT_TRUE(world.collisions().empty());
      EXPECT_TRUE(world.crowd()->agents()[0].arrived) << world.crowd()->agents()[0].disc.p_m.transpose();
    } else {
      ASSERT_FALSE(world.collisions().empty());
      EXPECT_FALSE(world.collisions()[0].static_obstacle);
      EXPECT_FALSE(world.collisions()[0].robot_at_fault);  // the robot stood still
    }
  }
}

}  // namespace
}  // namespace navbed::sim
