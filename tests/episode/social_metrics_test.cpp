// The crowd-navigation metrics against geometry: a walker passing a standing robot, and the
// delay a robot in a walker's way causes (against the same walker without it).

#include "episode/social_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "crowd/orca.hpp"

namespace navbed::episode {
namespace {

std::unique_ptr<crowd::Crowd> Walker(Vec2 from, Vec2 to) {
  crowd::AgentSpec agent;
  agent.route_m = {from, to};
  return std::make_unique<crowd::Crowd>(std::vector<crowd::AgentSpec>{agent},
                                        std::make_unique<crowd::OrcaModel>(),
                                        std::make_shared<const crowd::StaticObstacles>());
}

TEST(SocialMetrics, AWalkerPassingAStandingRobotAtOneMetre) {
  // Robot (0.3) at the origin facing its goal on +x; a walker (0.3) along y = 1 at 1 m/s.
  const double dt = 1.0 / 240.0;
  auto crowd = Walker(Vec2(-5.0, 1.0), Vec2(5.0, 1.0));
  SocialMetrics metrics(0.3, Vec2(10.0, 0.0), dt, nullptr);
  const Pose2 robot{};
  double t = 0.0;
  for (int k = 0; k < 240 * 12; ++k) {
    crowd->Step(dt, std::nullopt);
    t += dt;
    metrics.OnPhysicsStep(t, robot, *crowd);
  }
  const SocialResult r = metrics.Finish(t, {{0, false}, {-1, true}});
  EXPECT_NEAR(r.min_person_distance_m, 0.4, 1e-3);
  // Under 0.5 m while x^2 + 1 < 1.1^2: |x| < sqrt(0.21), 2 sqrt(0.21) s at 1 m/s.
  EXPECT_NEAR(r.personal_space_s, 2.0 * std::sqrt(0.21), 2 * dt);
  EXPECT_EQ(r.personal_space_intrusions, 1);
  EXPECT_EQ(r.discomfort_s, 0.0);
  EXPECT_EQ(r.discomfort_intrusions, 0);
  EXPECT_EQ(r.path_irregularity_rad, 0.0);
  EXPECT_EQ(r.person_collisions, 1);  // the static hit is not a person's
  EXPECT_EQ(r.person_collisions_at_fault, 0);
  EXPECT_EQ(r.agent_delay_s, 0.0);  // no shadow: the walker does not see the robot
}

TEST(SocialMetrics, ARobotInAWalkersWayDelaysIt) {
  const double dt = 1.0 / 240.0;
  auto seeing = Walker(Vec2(-4.0, 0.0), Vec2(4.0, 0.0));
  SocialMetrics metrics(0.3, Vec2(10.0, 0.0), dt, Walker(Vec2(-4.0, 0.0), Vec2(4.0, 0.0)));
  const crowd::Disc robot{Vec2::Zero(), Vec2::Zero(), 0.3};
  double t = 0.0;
  for (int k = 0; k < 240 * 20; ++k) {
    seeing->Step(dt, robot);
    t += dt;
    metrics.OnPhysicsStep(t, Pose2{}, *seeing);
  }
  ASSERT_TRUE(seeing->agents()[0].arrived);
  const SocialResult r = metrics.Finish(t, {});
  // The detour around the robot costs time; never negative (the straight line is the fastest).
  EXPECT_GT(r.agent_delay_s, 0.1);
}

}  // namespace
}  // namespace navbed::episode
