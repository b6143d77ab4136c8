// The local planner conformance suite: every planner in LocalPlannerTable() (one line in
// control/local_planner_registry.cpp adds one here too) is held to what the interface promises,
// on hand-built rooms whose geometry gives the expected answers; then Regulated Pure Pursuit's
// own geometry (the carrot, the curvature, rotating to heading, braking before a wall).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "control/local_planner.hpp"
#include "control/rolling_window.hpp"
#include "control/rpp_planner.hpp"
#include "core/angles.hpp"

namespace navbed::control {
namespace {

/// A 20 m x 20 m known map of 1 m cells, free but for its border and the cells given.
map::OccupancyGrid Room(const std::vector<Cell>& blocked = {}) {
  map::OccupancyGrid grid(20, 20, 1.0);
  for (int k = 0; k < 20; ++k) {
    grid.SetBlocked({k, 0}, true), grid.SetBlocked({k, 19}, true);
    grid.SetBlocked({0, k}, true), grid.SetBlocked({19, k}, true);
  }
  for (const Cell& c : blocked) grid.SetBlocked(c, true);
  return grid;
}

LocalPlannerSettings Settings() {
  LocalPlannerSettings s;  // 1 m/s, 2 rad/s, 1 m/s^2, 3 rad/s^2; 0.1 s
  s.rollout = RolloutConfig{1.5, 0.05, 0.25};
  s.robot_radius_m = 0.2;
  s.clearance_horizon_m = 0.05;
  return s;
}

/// A window over `known` built from an empty scan at `pose` (only the known map in it).
RollingWindow WindowAt(const map::OccupancyGrid& known, const Pose2& pose, double reach_m = 1.0) {
  RollingWindow window(known, RollingWindowConfig{6.0, 0.05, reach_m});
  static const std::vector<double> angles{0.0}, ranges{6.0};
  window.Update(ScanView{pose, &angles, &ranges, 6.0});
  return window;
}

/// A straight path from `from` to `to`, sampled every 0.1 m.
std::vector<Vec2> Line(const Vec2& from, const Vec2& to) {
  std::vector<Vec2> points;
  const int n = static_cast<int>(std::ceil((to - from).norm() / 0.1));
  for (int k = 0; k <= n; ++k) points.push_back(from + (to - from) * (static_cast<double>(k) / n));
  return points;
}

LocalPlanInput Input(const Pose2& pose, const Twist2& twist, const RollingWindow& window,
                     const Vec2& goal) {
  LocalPlanInput in;
  in.pose = pose;
  in.twist = twist;
  in.window = &window;
  in.path_m = Line(pose.p_m, goal);
  in.path_spacing_m = 0.1;
  in.guide_point_m = in.path_m[std::min<std::size_t>(15, in.path_m.size() - 1)];
  in.goal_m = goal;
  return in;
}

class EveryLocalPlanner : public testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<LocalPlanner> Make() const { return MakeLocalPlanner(GetParam(), Settings()); }
};

TEST_P(EveryLocalPlanner, IsRegisteredUnderItsName) {
  const auto planner = Make();
  ASSERT_NE(planner, nullptr);
  EXPECT_EQ(planner->name(), GetParam());
  EXPECT_GE(planner->clearance_reach_m(), 0.0);
}

// A previous plan's arcs handed back (LocalPlanInput::spare_arcs, whose memory a planner may
// reuse) change nothing: the same command, costs and arcs, pose for pose, as a plan without.
TEST_P(EveryLocalPlanner, SpareArcsChangeNothing) {
  const map::OccupancyGrid known = Room({{9, 11}, {10, 9}});
  auto planner = Make();
  const Pose2 poses[3] = {{Vec2(4.5, 10.5), 0.0}, {Vec2(8.2, 10.1), 0.3}, {Vec2(6.0, 7.5), 1.2}};
  const Twist2 twists[3] = {{0.0, 0.0}, {0.6, -0.4}, {0.3, 0.9}};
  std::vector<Rollout> spare;
  for (int k = 0; k < 3; ++k) {
    const RollingWindow window = WindowAt(known, poses[k]);
    const LocalPlan fresh = planner->Compute(Input(poses[k], twists[k], window, Vec2(14.5, 10.5)));
    LocalPlanInput in = Input(poses[k], twists[k], window, Vec2(14.5, 10.5));
    in.spare_arcs = &spare;  // the arcs of the plan before, at another pose
    const LocalPlan reused = planner->Compute(in);
    EXPECT_EQ(reused.command.v_mps, fresh.command.v_mps);
    EXPECT_EQ(reused.command.w_radps, fresh.command.w_radps);
    EXPECT_EQ(reused.chosen, fresh.chosen);
    EXPECT_EQ(reused.arc_costs, fresh.arc_costs);
    ASSERT_EQ(reused.arcs.size(), fresh.arcs.size());
    for (std::size_t a = 0; a < fresh.arcs.size(); ++a) {
      const Rollout &x = reused.arcs[a], &y = fresh.arcs[a];
      EXPECT_EQ(x.min_clearance_m, y.min_clearance_m);
      EXPECT_EQ(x.distance_to_collision_m, y.distance_to_collision_m);
      ASSERT_EQ(x.poses.size(), y.poses.size()) << k << ", arc " << a;
      for (std::size_t q = 0; q < y.poses.size(); ++q) {
        EXPECT_EQ(x.poses[q].p_m, y.poses[q].p_m);
        EXPECT_EQ(x.poses[q].yaw_rad, y.poses[q].yaw_rad);
      }
    }
    spare = reused.arcs;
  }
}

// From rest in an open room facing the goal 8 m ahead: it sets off within a second, every
// command within the speed and yaw-rate limits and one period's acceleration of the last
// (integrating the commands as a perfect robot would), and the diagnostic is consistent.
TEST_P(EveryLocalPlanner, DrivesTowardsAGoalAheadWithinItsLimits) {
  const map::OccupancyGrid known = Room();
  const LocalPlannerSettings s = Settings();
  auto planner = Make();
  Pose2 pose{Vec2(4.5, 10.5), 0.0};
  Twist2 twist{0.0, 0.0};
  const Vec2 goal(12.5, 10.5);
  for (int cycle = 0; cycle < 30; ++cycle) {
    const RollingWindow window = WindowAt(known, pose);
    const LocalPlan plan = planner->Compute(Input(pose, twist, window, goal));
    const Twist2& c = plan.command;
    ASSERT_TRUE(std::isfinite(c.v_mps) && std::isfinite(c.w_radps));
    EXPECT_LE(std::abs(c.v_mps), s.limits.max_speed_mps + 1e-9);
    EXPECT_LE(std::abs(c.w_radps), s.limits.max_yaw_rate_radps + 1e-9);
    EXPECT_LE(c.v_mps - twist.v_mps, s.limits.max_accel_mps2 * s.period_s + 1e-9);
    EXPECT_FALSE(plan.braking);
    EXPECT_TRUE(plan.stoppable);
    ASSERT_EQ(plan.arcs.size(), plan.arc_costs.size());
    ASSERT_GE(plan.chosen, 0);
    EXPECT_TRUE(std::isfinite(plan.arc_costs[static_cast<std::size_t>(plan.chosen)]));
    // A perfect robot: the command for one period, exact arc.
    const double yaw = pose.yaw_rad + c.w_radps * s.period_s;
    if (std::abs(c.w_radps) < 1e-9) {
      pose.p_m += c.v_mps * s.period_s * Vec2(std::cos(pose.yaw_rad), std::sin(pose.yaw_rad));
    } else {
      const double r = c.v_mps / c.w_radps;
      pose.p_m +=
          r * Vec2(std::sin(yaw) - std::sin(pose.yaw_rad), std::cos(pose.yaw_rad) - std::cos(yaw));
    }
    pose.yaw_rad = WrapToPi(yaw);
    twist = c;
  }
  EXPECT_GT(pose.p_m.x(), 4.5 + 1.0) << "3 s from rest should cover more than a metre";
  EXPECT_NEAR(pose.p_m.y(), 10.5, 0.1) << "the goal is straight ahead";
}

// Driving at 0.5 m/s at a wall whose face is 0.3 m from the footprint: no planner drives on
// into it at that speed; each brakes or turns so that its command can still stop.
TEST_P(EveryLocalPlanner, NeverDrivesOnIntoAWall) {
  const map::OccupancyGrid known = Room({{10, 9}, {10, 10}, {10, 11}, {10, 12}, {10, 8}});
  auto planner = Make();
  const Pose2 pose{Vec2(10.0 - 0.25 - 0.3, 10.5), 0.0};
  const Twist2 twist{0.5, 0.0};
  const RollingWindow window = WindowAt(known, pose);
  const LocalPlan plan = planner->Compute(Input(pose, twist, window, Vec2(15.5, 10.5)));
  EXPECT_TRUE(plan.stoppable);
  const Rollout arc = Simulate(pose, plan.command, Settings().rollout,
                               [&window](const Vec2& p) { return window.Clearance(p); });
  EXPECT_TRUE(plan.braking ||
              Admissible(plan.command, arc.distance_to_collision_m, Settings().limits))
      << "v " << plan.command.v_mps << " w " << plan.command.w_radps;
}

// A cycle's speed cap (LocalPlanInput::max_speed_mps): from rest the command keeps under it;
// from above it the robot brakes towards it at its braking limit.
TEST_P(EveryLocalPlanner, KeepsToThisCyclesSpeedCap) {
  const map::OccupancyGrid known = Room();
  const LocalPlannerSettings s = Settings();
  auto planner = Make();
  const Pose2 pose{Vec2(4.5, 10.5), 0.0};
  const RollingWindow window = WindowAt(known, pose);
  Twist2 twist{0.0, 0.0};
  for (int cycle = 0; cycle < 20; ++cycle) {
    LocalPlanInput in = Input(pose, twist, window, Vec2(12.5, 10.5));
    in.max_speed_mps = 0.25;
    twist = planner->Compute(in).command;
    EXPECT_LE(twist.v_mps, 0.25 + 1e-9) << cycle;
  }
  EXPECT_GT(twist.v_mps, 0.0);
  LocalPlanInput fast = Input(pose, Twist2{0.8, 0.0}, window, Vec2(12.5, 10.5));
  fast.max_speed_mps = 0.25;
  // Braking as hard as it may: one period's worth below 0.8 m/s.
  EXPECT_NEAR(planner->Compute(fast).command.v_mps, 0.8 - s.limits.max_brake_mps2 * s.period_s,
              1e-9);
}

// Same input, same output, bit for bit.
TEST_P(EveryLocalPlanner, IsDeterministic) {
  const map::OccupancyGrid known = Room({{9, 9}});
  const Pose2 pose{Vec2(6.3, 8.7), 0.4};
  const RollingWindow window = WindowAt(known, pose);
  const LocalPlanInput in = Input(pose, Twist2{0.3, 0.2}, window, Vec2(14.5, 12.5));
  const LocalPlan a = Make()->Compute(in), b = Make()->Compute(in);
  EXPECT_EQ(a.command.v_mps, b.command.v_mps);
  EXPECT_EQ(a.command.w_radps, b.command.w_radps);
  EXPECT_EQ(a.chosen, b.chosen);
}

INSTANTIATE_TEST_SUITE_P(Registered, EveryLocalPlanner, testing::ValuesIn(LocalPlannerNames()),
                         [](const testing::TestParamInfo<std::string>& p) { return p.param; });

// The carrot: where the path leaves the lookahead circle, on the path, at distance L.
// The settings' sample grid is the DWA's: in an open room at a cruise the window lies inside
// every limit, so each of the linear x angular samples is one arc, with that many distinct
// speeds of each kind.
TEST(DwaFromSettings, RollsOutTheSampleGridAsked) {
  for (const auto& [linear, angular] : {std::pair{11, 21}, std::pair{3, 5}, std::pair{1, 7}}) {
    LocalPlannerSettings s = Settings();
    s.linear_samples = linear;
    s.angular_samples = angular;
    const auto dwa = MakeLocalPlanner("dwa", s);
    const Pose2 pose{Vec2(5.0, 10.0), 0.0};
    const RollingWindow window = WindowAt(Room(), pose);
    const LocalPlan plan = dwa->Compute(Input(pose, Twist2{0.5, 0.0}, window, Vec2(15.0, 10.0)));
    ASSERT_EQ(plan.arcs.size(), static_cast<std::size_t>(linear * angular))
        << linear << "x" << angular;
    std::vector<double> v, w;
    for (const Rollout& arc : plan.arcs) {
      v.push_back(arc.command.v_mps);
      w.push_back(arc.command.w_radps);
    }
    std::sort(v.begin(), v.end());
    std::sort(w.begin(), w.end());
    EXPECT_EQ(std::unique(v.begin(), v.end()) - v.begin(), linear);
    EXPECT_EQ(std::unique(w.begin(), w.end()) - w.begin(), angular);
  }
}

TEST(RppPlanner, CarrotIsWhereThePathLeavesTheCircle) {
  const Vec2 p(1.0, 1.0);
  // An L-shaped path: 0.4 m east, then north. With L = 0.5 the carrot is on the second leg at
  // (1.4, 1 + sqrt(0.5^2 - 0.4^2)) = (1.4, 1.3).
  const std::vector<Vec2> path{p, Vec2(1.4, 1.0), Vec2(1.4, 3.0)};
  const Vec2 carrot = RppPlanner::Carrot(path, p, 0.5);
  EXPECT_NEAR(carrot.x(), 1.4, 1e-12);
  EXPECT_NEAR(carrot.y(), 1.3, 1e-12);
  EXPECT_NEAR((carrot - p).norm(), 0.5, 1e-12);
  // All of the path within the circle: its end.
  EXPECT_EQ(RppPlanner::Carrot({p, Vec2(1.2, 1.0)}, p, 0.5), Vec2(1.2, 1.0));
}

// Pure pursuit: in free space, moving, with the carrot off to the left within the rotate
// angle, the command's curvature w / v is 2 y / (x^2 + y^2) of the carrot in the robot frame.
TEST(RppPlanner, CurvatureIsPurePursuits) {
  const map::OccupancyGrid known = Room();
  RppPlanner rpp(Settings());
  const Pose2 pose{Vec2(8.0, 8.0), 0.3};
  const RollingWindow window = WindowAt(known, pose, 2.0);
  LocalPlanInput in = Input(pose, Twist2{0.5, 0.0}, window, Vec2(14.0, 14.0));
  // Path: straight north-east at 45 degrees from the robot (0.485 rad off its heading).
  const double lookahead = 0.75;  // 0.5 m/s x 1.5 s, within [0.3, 0.9]
  const Vec2 carrot = RppPlanner::Carrot(in.path_m, pose.p_m, lookahead);
  const double dx = carrot.x() - pose.p_m.x(), dy = carrot.y() - pose.p_m.y();
  const double x = std::cos(0.3) * dx + std::sin(0.3) * dy,
               y = -std::sin(0.3) * dx + std::cos(0.3) * dy;
  const LocalPlan plan = rpp.Compute(in);
  ASSERT_FALSE(plan.braking);
  ASSERT_GT(plan.command.v_mps, 0.0);
  EXPECT_NEAR(plan.command.w_radps / plan.command.v_mps, 2.0 * y / (x * x + y * y), 1e-9);
}

// A carrot behind the robot: it turns on the spot towards it (from rest), the short way.
TEST(RppPlanner, RotatesToHeadingFirst) {
  const map::OccupancyGrid known = Room();
  RppPlanner rpp(Settings());
  const Pose2 pose{Vec2(10.0, 10.0), 0.0};
  const RollingWindow window = WindowAt(known, pose);
  const LocalPlan plan =
      rpp.Compute(Input(pose, Twist2{0.0, 0.0}, window, Vec2(8.0, 12.0)));  // behind, left
  EXPECT_EQ(plan.command.v_mps, 0.0);
  EXPECT_GT(plan.command.w_radps, 0.0);
  EXPECT_LE(plan.command.w_radps, Settings().limits.max_yaw_accel_radps2 * 0.1 + 1e-12);
}

// A wall across the path 0.3 m ahead of the footprint: the arc touches within the collision
// time, so it brakes, says why, and can still stop.
TEST(RppPlanner, BrakesBeforeAWallOnItsArc) {
  const map::OccupancyGrid known = Room({{10, 8}, {10, 9}, {10, 10}, {10, 11}, {10, 12}});
  RppPlanner rpp(Settings());
  const Pose2 pose{Vec2(10.0 - 0.25 - 0.3, 10.5), 0.0};
  const RollingWindow window = WindowAt(known, pose);
  const LocalPlan plan = rpp.Compute(Input(pose, Twist2{0.5, 0.0}, window, Vec2(15.5, 10.5)));
  EXPECT_TRUE(plan.braking);
  EXPECT_FALSE(plan.brake_reason.empty());
  EXPECT_NEAR(plan.command.v_mps, 0.4, 1e-12);  // 0.5 less a period at 1 m/s^2
  EXPECT_TRUE(plan.stoppable);
  EXPECT_FALSE(plan.can_translate);
}

// With a track: a walker 1 m ahead and 1 m to the right walking left across the robot's line
// at 1 m/s meets the arc to the carrot within the second (the robot at 0.5 m/s covers under
// 0.6 m of it; the discs, 0.25 + 0.3 + 0.05 m with 0.1 m growth, touch well before the walker
// is on the line): RPP brakes. The same walker walking away (right) is no reason to.
TEST(RppPlanner, BrakesForAPredictedWalkerCrossingItsArcNotForOneWalkingAway) {
  const map::OccupancyGrid known = Room();
  RppPlanner rpp(Settings());
  const Pose2 pose{Vec2(5.0, 10.5), 0.0};
  const RollingWindow window = WindowAt(known, pose);
  LocalPlanInput in = Input(pose, Twist2{0.5, 0.0}, window, Vec2(15.5, 10.5));
  in.obstacles = {TrackedObstacle{1, Vec2(6.0, 9.5), Vec2(0.0, 1.0), 0.3}};
  const LocalPlan crossing = rpp.Compute(in);
  EXPECT_TRUE(crossing.braking);
  EXPECT_NEAR(crossing.command.v_mps, 0.4, 1e-12);
  ASSERT_EQ(crossing.rejected.size(), 1u);
  EXPECT_EQ(crossing.rejected[0].first, "moving");
  in.obstacles = {TrackedObstacle{1, Vec2(6.0, 9.5), Vec2(0.0, -1.0), 0.3}};
  const LocalPlan away = rpp.Compute(in);
  EXPECT_FALSE(away.braking);
  EXPECT_GE(away.command.v_mps, 0.5);
}

// Proximity regulation: beside a wall (footprint clearance 0.3 m < 0.6 m) the speed it asks
// for is lower than in the open; both moving at full speed on a straight path.
TEST(RppPlanner, SlowsDownNearObstacles) {
  RppPlanner rpp(Settings());
  const Pose2 pose{Vec2(5.0, 10.4), 0.0};
  const map::OccupancyGrid open = Room();
  const map::OccupancyGrid walled =
      Room({{3, 11}, {4, 11}, {5, 11}, {6, 11}, {7, 11}, {8, 11}, {9, 11}});
  const RollingWindow open_window = WindowAt(open, pose, 2.0),
                      walled_window = WindowAt(walled, pose, 2.0);
  // Wall face at y = 11, 0.6 m away: the footprint (0.25 m) keeps 0.35 m, so the speed is
  // regulated to 0.35 / 0.6 of 1 m/s. The window's clearance is a lower bound: the centre's
  // distance less the offset from the centre, so up to a whole fine-cell diagonal short
  // (0.0707 m at 0.05 m cells; here, at a corner, 0.060), 0.118 of the ratio.
  // Moving at 0.5 m/s, one period reaches 0.4-0.6.
  const Pose2 beside{Vec2(5.0, 10.4), 0.0};
  const double v_open =
      rpp.Compute(Input(beside, Twist2{0.5, 0.0}, open_window, Vec2(15.5, 10.4))).command.v_mps;
  const double v_walled =
      rpp.Compute(Input(beside, Twist2{0.5, 0.0}, walled_window, Vec2(15.5, 10.4))).command.v_mps;
  EXPECT_NEAR(v_open, 0.6, 1e-12);
  EXPECT_LE(v_walled, 0.35 / 0.6 + 1e-12);
  EXPECT_GE(v_walled, (0.35 - 0.05 * std::sqrt(2.0)) / 0.6);
}

}  // namespace
}  // namespace navbed::control
