#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "control/critics/clearance_critic.hpp"
#include "control/critics/heading_critic.hpp"
#include "control/critics/path_critic.hpp"
#include "control/critics/velocity_critic.hpp"
#include "control/dwa_planner.hpp"
#include "core/angles.hpp"
#include "core/rng.hpp"

namespace navbed::control {
namespace {

// The paper's four critics with these weights (heading, velocity, path, clearance).
std::vector<CriticEntry> Weights(double heading, double velocity, double path, double clearance) {
  std::vector<CriticEntry> critics = PaperCritics();
  const double weights[] = {heading, velocity, path, clearance};
  for (std::size_t c = 0; c < critics.size(); ++c) critics[c].weight = weights[c];
  return critics;
}

// Free space, and a wall whose face is the line x = wall_x.
ClearanceFunction FreeSpace() {
  return [](const Vec2&) { return 100.0; };
}
ClearanceFunction WallAt(double wall_x) {
  return [wall_x](const Vec2& p) { return std::max(0.0, wall_x - p.x()); };
}

// Vt and Vs: the window is the reachable box clamped to the limits (hand-computed values).
TEST(ReachableWindow, IsTheReachableBoxClampedToTheLimits) {
  RobotLimits limits;  // 1 m/s, 2 rad/s, 1 m/s^2, brake 1 m/s^2, 3 rad/s^2
  const VelocityWindow w = ReachableWindow(limits, Twist2{0.95, 1.9}, 0.1);
  EXPECT_NEAR(w.v_min, 0.85, 1e-12);
  EXPECT_NEAR(w.v_max, 1.0, 1e-12);   // clamped at max speed
  EXPECT_NEAR(w.w_min, 1.6, 1e-12);
  EXPECT_NEAR(w.w_max, 2.0, 1e-12);   // clamped at max yaw rate
  const VelocityWindow rest = ReachableWindow(limits, Twist2{0.0, 0.0}, 0.1);
  EXPECT_NEAR(rest.v_min, 0.0, 1e-12);  // no driving backwards
  EXPECT_NEAR(rest.v_max, 0.1, 1e-12);
  DynamicWindowConfig grid;
  grid.linear_samples = 11;
  grid.angular_samples = 21;
  const std::vector<Twist2> samples = SampleWindow(rest, grid);
  ASSERT_EQ(samples.size(), 11u * 21u);
  EXPECT_EQ(samples.front().v_mps, 0.0);
  EXPECT_NEAR(samples.back().w_radps, 0.3, 1e-12);
  EXPECT_NEAR(samples[10].w_radps, 0.0, 1e-12);  // the middle of an odd count is w = 0
}

// The whole window against the brute force: with a wall 0.8 m ahead and the wheels' own limits,
// a sample survives exactly when it is in Vt and Vs (the grid over the reachable box), its
// rim speeds are within the wheel speed and within a period's ramp of the current ones
// (computed here from v -+ w b / 2), and its footprint stays off the wall over the horizon.
// Of the rest, those that cannot stop before the wall are dropped as Vd ("admissible"), the
// others by the clearance critic's contact veto.
TEST(DwaPlanner, SurvivorsAreTheBruteForceIntersectionOfVtVsVdAndTheWheels) {
  DwaConfig config;
  config.limits.wheel_base_m = 0.3;
  config.limits.max_wheel_speed_mps = 1.0;
  config.limits.max_wheel_accel_mps2 = 1.0;
  config.rollout = RolloutConfig{1.5, 0.05, 0.2};
  config.critics = Weights(0.0, 1.0, 0.0, 0.0);  // no critic vetoes apart from contact
  CriticContext context;
  context.pose = Pose2{Vec2(0, 0), 0.0};
  context.guide_point_m = Vec2(5, 0);
  int all_admissible = 0, all_contact = 0;
  for (const Twist2 current : {Twist2{0.9, 0.0}, Twist2{0.5, 0.8}, Twist2{0.2, -1.5}}) {
    const DwaResult r = DwaPlanner(config).Plan(context.pose, current, context, WallAt(0.8));
    int wheels = 0, admissible = 0, contact = 0;
    for (std::size_t k = 0; k < r.candidates.size(); ++k) {
      const Twist2 s = r.candidates[k].command;
      const double left = s.v_mps - 0.15 * s.w_radps, right = s.v_mps + 0.15 * s.w_radps;
      const double left_now = current.v_mps - 0.15 * current.w_radps, right_now = current.v_mps + 0.15 * current.w_radps;
      const bool feasible = std::abs(left) <= 1.0 + 1e-9 && std::abs(right) <= 1.0 + 1e-9 &&
                            std::abs(left - left_now) <= 0.1 + 1e-9 && std::abs(right - right_now) <= 0.1 + 1e-9;
      if (!feasible) {
        ++wheels;
        EXPECT_TRUE(std::isinf(r.totals[k]));
        EXPECT_TRUE(r.candidates[k].poses.empty());
        continue;
      }
      // Vd by brute force: the arc travelled before the footprint (0.2 m) touches x = 0.8,
      // sampled as the rollout samples it, against holding 0.1 s then braking along the arc.
      double free_travel = std::numeric_limits<double>::infinity();
      for (int step = 1; step <= 30; ++step) {
        const double t = 0.05 * step, yaw = s.w_radps * t;
        const double x = std::abs(s.w_radps) < 1e-9 ? s.v_mps * t : s.v_mps / s.w_radps * std::sin(yaw);
        if (0.8 - x - 0.2 <= 0.0) {
          free_travel = s.v_mps * 0.05 * (step - 1);
          break;
        }
      }
      const double stop = std::max(s.v_mps / 1.0, std::abs(s.w_radps) / 3.0);
      const bool vd = std::isinf(free_travel) || s.v_mps * (0.1 + 0.5 * stop) <= free_travel + 1e-12;
      admissible += !vd;
      contact += vd && !std::isinf(free_travel);
      EXPECT_EQ(std::isfinite(r.totals[k]), std::isinf(free_travel)) << s.v_mps << " " << s.w_radps;
    }
    EXPECT_EQ(r.dropped[0].first, "wheels");
    EXPECT_EQ(r.dropped[0].second, wheels);
    EXPECT_EQ(r.dropped[1].second, admissible);
    EXPECT_EQ(r.dropped[5].first, "clearance");
    EXPECT_EQ(r.dropped[5].second, contact);
    EXPECT_GT(wheels, 0);
    all_admissible += admissible;
    all_contact += contact;
  }
  EXPECT_GT(all_admissible, 0);  // every reason is exercised
  EXPECT_GT(all_contact, 0);
}

// Vd against the brute force: on straight rollouts towards a wall 1 m ahead, a sample is
// admissible exactly when holding it for the 0.1 s period and then braking at 0.5 m/s^2 ends
// within d, the analytic free travel (the wall less the radius, down to the last clear step):
// v T + v^2 / (2 a) <= d. Without the period it is Fox's v <= sqrt(2 d a).
TEST(Admissible, MatchesTheBruteForceOnStraightRollouts) {
  RobotLimits limits;
  limits.max_speed_mps = 3.0;
  limits.max_brake_mps2 = 0.5;
  const RolloutConfig config{3.0, 0.01, 0.2};
  const Pose2 start{Vec2(0.0, 0.0), 0.0};
  for (double v = 0.05; v <= 3.0; v += 0.05) {
    const Rollout rollout = Simulate(start, Twist2{v, 0.0}, config, WallAt(1.0));
    // Brute force: the last step whose footprint is clear, as arc length.
    double free_travel = std::numeric_limits<double>::infinity();
    for (int k = 1; k <= 300; ++k) {
      if (1.0 - v * k * 0.01 - 0.2 <= 0.0) {
        free_travel = v * (k - 1) * 0.01;
        break;
      }
    }
    const bool fox = std::isinf(free_travel) || v <= std::sqrt(2.0 * free_travel * 0.5);
    const bool held = std::isinf(free_travel) || v * 0.1 + v * v / (2.0 * 0.5) <= free_travel;
    EXPECT_EQ(Admissible(Twist2{v, 0.0}, rollout.distance_to_collision_m, limits), fox) << v;
    EXPECT_EQ(Admissible(Twist2{v, 0.0}, rollout.distance_to_collision_m, limits, 0.1), held) << v;
  }
}

// On an arc the stop takes the longer of the linear and angular braking times: simulate the
// proportional braking in small steps and compare the travel with the distance.
TEST(Admissible, AngularBrakingLengthensTheStopOnArcs) {
  RobotLimits limits;
  limits.max_brake_mps2 = 1.0;
  limits.max_yaw_accel_radps2 = 0.5;
  for (double v : {0.2, 0.5, 1.0}) {
    for (double w : {0.0, 0.3, 1.0, 2.0}) {
      // Brute force: integrate the stop with both speeds falling in proportion, each at most
      // at its limit.
      double vv = v, travel = 0.0;
      const double dt = 1e-5;
      while (vv > 0.0) {
        const double dv = std::min(limits.max_brake_mps2, w > 0 ? limits.max_yaw_accel_radps2 * v / w : 1e9) * dt;
        travel += std::max(0.0, vv - 0.5 * dv) * dt;
        vv -= dv;
      }
      EXPECT_TRUE(Admissible(Twist2{v, w}, travel * 1.001, limits)) << v << " " << w;
      EXPECT_FALSE(Admissible(Twist2{v, w}, travel * 0.999, limits)) << v << " " << w;
    }
  }
}

// The true distance to a few random points: a 1-Lipschitz field, counting its queries.
struct PointField {
  std::vector<Vec2> points;
  int* queries = nullptr;
  double operator()(const Vec2& p) const {
    if (queries) ++*queries;
    double d = std::numeric_limits<double>::infinity();
    for (const Vec2& q : points) d = std::min(d, (p - q).norm());
    return d;
  }
};
PointField RandomPoints(Rng& rng, int n, double half_side) {
  PointField field;
  for (int k = 0; k < n; ++k)
    field.points.emplace_back(rng.Uniform(-half_side, half_side),
                              rng.Uniform(-half_side, half_side));
  return field;
}

// Skipping queries changes nothing a caller reads: against the true distance to random point
// obstacles, every command gives the distance to collision and the lowest clearance (capped at
// the saturation) that the same field read at every pose of the rollout gives, with fewer
// queries where a saturation is set. (A polygon's floor: APolygonsRolloutIsSafeBetweenItsPoses.)
TEST(Simulate, SkipsOnlyQueriesThatCannotMatter) {
  Rng rng(7);
  int poses = 0, queries = 0, saturated_queries = 0;
  for (int trial = 0; trial < 500; ++trial) {
    PointField field = RandomPoints(rng, 5, 2.0);
    const Pose2 start{Vec2::Zero(), rng.Uniform(-kPi, kPi)};
    const Twist2 command{rng.Uniform(0.0, 1.0), rng.Uniform(-2.0, 2.0)};
    for (const double saturation : {std::numeric_limits<double>::infinity(), 0.1}) {
      RolloutConfig config{1.5, 0.05, 0.2};
      config.saturation_m = saturation;
      field.queries = std::isinf(saturation) ? &queries : &saturated_queries;
      const Rollout r = Simulate(start, command, config, ClearanceFunction(field));
      field.queries = nullptr;
      // Every pose read, in order, to the first that touches.
      double lowest = std::numeric_limits<double>::infinity();
      double to_collision = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < r.poses.size(); ++k) {
        const double surface = field(r.poses[k].p_m) - config.radius_m;
        lowest = std::min(lowest, surface);
        if (surface <= 0.0) {
          to_collision = command.v_mps * static_cast<double>(k) * config.step_s;
          EXPECT_EQ(k + 1, r.poses.size()) << trial;
          break;
        }
      }
      if (std::isinf(saturation)) poses += static_cast<int>(r.poses.size());
      // (The same to rounding: a skipped pose's clearance is above the floor, not at it.)
      const auto near = [](double a, double b) { return a == b || std::abs(a - b) <= 1e-12; };
      EXPECT_PRED2(near, r.distance_to_collision_m, to_collision) << trial;
      EXPECT_PRED2(near, std::min(r.min_clearance_m, saturation), std::min(lowest, saturation))
          << trial;
    }
  }
  EXPECT_EQ(queries, poses);  // a disc without a saturation is read at every pose
  EXPECT_LT(saturated_queries, queries / 2);
}

// Where the unicycle is after t seconds of `command` from `start` (the exact arc).
Pose2 ArcPose(const Pose2& start, const Twist2& command, double t) {
  const double yaw = start.yaw_rad + command.w_radps * t;
  if (std::abs(command.w_radps) < 1e-9)
    return Pose2{start.p_m + command.v_mps * t * Vec2(std::cos(yaw), std::sin(yaw)), yaw};
  const double r = command.v_mps / command.w_radps;
  return Pose2{start.p_m + r * Vec2(std::sin(yaw) - std::sin(start.yaw_rad),
                                    std::cos(start.yaw_rad) - std::cos(yaw)),
               yaw};
}

// A polygon's rollout never claims more than its motion allows: at every instant up to its
// time of collision (sampled 8 times a step, from half a step on), the Jackal's rectangle
// grown by the margin keeps clear of random point obstacles it starts clear of, by the exact
// point-to-rectangle distance. With and without a saturation, whose skips and early
// returns must cover the motion between the checked poses too.
TEST(Simulate, APolygonsRolloutIsSafeBetweenItsPoses) {
  const double half_length = 0.21, half_width = 0.165;
  const auto jackal = std::make_shared<const ConvexFootprint>(
      std::vector<Vec2>{Vec2(-half_length, -half_width), Vec2(half_length, -half_width),
                        Vec2(half_length, half_width), Vec2(-half_length, half_width)});
  const double margin = 0.05;
  // Distance from q to the rectangle at `pose` (0 inside): in its frame, the box's distance.
  const auto rectangle_distance = [&](const Pose2& pose, const Vec2& q) {
    const Vec2 d = q - pose.p_m;
    const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
    const double x = std::abs(c * d.x() + s * d.y()) - half_length;
    const double y = std::abs(-s * d.x() + c * d.y()) - half_width;
    return std::hypot(std::max(x, 0.0), std::max(y, 0.0));
  };
  Rng rng(11);
  int checked = 0;
  for (int trial = 0; trial < 30000; ++trial) {
    const PointField field = RandomPoints(rng, 3, 0.7);
    const Pose2 start{Vec2::Zero(), rng.Uniform(-kPi, kPi)};
    const Twist2 command{rng.Uniform(0.0, 2.0), rng.Uniform(-2.0, 2.0)};
    // The robot starts clear (the outline is what is checked: a point inside stays unseen).
    if (std::any_of(field.points.begin(), field.points.end(),
                    [&](const Vec2& q) { return rectangle_distance(start, q) <= margin; }))
      continue;
    for (const double saturation : {std::numeric_limits<double>::infinity(), 0.05}) {
      RolloutConfig config{1.5, 0.05, jackal->circumscribed_m() + margin};
      config.polygon = jackal;
      config.saturation_m = saturation;
      const Rollout r = Simulate(start, command, config, ClearanceFunction(field));
      const double until_s = std::min(r.time_to_collision_s, config.horizon_s);
      for (double t = 0.5 * config.step_s; t <= until_s; t += config.step_s / 8.0) {
        const Pose2 at = ArcPose(start, command, t);
        for (const Vec2& q : field.points) {
          ASSERT_GT(rectangle_distance(at, q), margin)
              << "trial " << trial << ", saturation " << saturation << ", t " << t;
        }
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 100000);
}

// Rollouts follow the exact arc: a quarter turn of radius 1 ends at (1, 1) facing +y.
TEST(Simulate, FollowsTheExactArc) {
  const Rollout r = Simulate(Pose2{Vec2(0, 0), 0.0}, Twist2{kPi / 2, kPi / 2},
                             RolloutConfig{1.0, 0.01, 0.2}, FreeSpace());
  EXPECT_NEAR((r.poses.back().p_m - Vec2(1.0, 1.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(r.poses.back().yaw_rad, kPi / 2, 1e-9);
  EXPECT_TRUE(std::isinf(r.distance_to_collision_m));
}

// Each critic on hand-built rollouts.
TEST(Critics, ValuesOnHandBuiltRollouts) {
  CriticContext context;
  context.pose = Pose2{Vec2(0, 0), 0.0};
  context.guide_point_m = Vec2(5, 0);
  context.path_m = {Vec2(0, 1), Vec2(10, 1)};
  context.max_speed_mps = 1.0;
  context.clearance_horizon_m = 2.0;
  Rollout facing_away;
  facing_away.command = Twist2{0.4, 0.0};
  facing_away.poses = {Pose2{Vec2(2, 0), kPi}};
  facing_away.min_clearance_m = 0.5;
  EXPECT_NEAR(*HeadingCritic().Score(facing_away, context), kPi, 1e-12);
  EXPECT_NEAR(*VelocityCritic().Score(facing_away, context), 0.6, 1e-12);
  EXPECT_NEAR(*PathCritic().Score(facing_away, context), 1.0, 1e-12);
  EXPECT_NEAR(*ClearanceCritic().Score(facing_away, context), 1.5, 1e-12);
  facing_away.min_clearance_m = 0.0;
  EXPECT_FALSE(ClearanceCritic().Score(facing_away, context).has_value());
}

// The path critic reads the segments nearest the robot first and stops where no farther one
// can be nearer: its cost is the brute-force minimum over every segment, to the bit, on winding
// paths (hundreds of points, doubling back near the robot) and rollout ends up to 4 m away.
TEST(Critics, PathCostIsTheMinimumOverEverySegment) {
  Rng rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    CriticContext context;
    context.pose = Pose2{Vec2(rng.Uniform(-2, 2), rng.Uniform(-2, 2)), 0.0};
    Vec2 p(rng.Uniform(-6, 6), rng.Uniform(-6, 6));
    double heading = rng.Uniform(-kPi, kPi);
    const int n = 1 + static_cast<int>(rng.Uniform(0.0, 400.0));
    for (int k = 0; k < n; ++k) {
      context.path_m.push_back(p);
      heading += rng.Uniform(-0.6, 0.6);
      p += rng.Uniform(0.0, 0.2) * Vec2(std::cos(heading), std::sin(heading));
    }
    PathCritic critic;
    critic.Prepare(context);
    for (int k = 0; k < 50; ++k) {
      Rollout rollout;
      const double r = rng.Uniform(0.0, 4.0), a = rng.Uniform(-kPi, kPi);
      rollout.poses = {Pose2{context.pose.p_m + r * Vec2(std::cos(a), std::sin(a)), 0.0}};
      const Vec2& end = rollout.poses.back().p_m;
      double brute = (end - context.path_m[0]).norm();
      for (std::size_t s = 1; s < context.path_m.size(); ++s) {
        brute = s == 1 ? PointSegmentDistance(end, context.path_m[0], context.path_m[1])
                       : std::min(brute, PointSegmentDistance(end, context.path_m[s - 1],
                                                              context.path_m[s]));
      }
      ASSERT_EQ(*critic.Score(rollout, context), brute) << "trial " << trial << ", end " << k;
    }
  }
}

// Normalisation on hand-built costs: min-max over the live candidates, the dead ones ignored
// and +inf; a spread below the floor is scaled by the floor instead.
TEST(NormaliseCosts, MinMaxOverTheLiveCandidatesWithAFloor) {
  const std::vector<double> costs{3.0, 1.0, 100.0, 2.0};
  const std::vector<bool> alive{true, true, false, true};
  const std::vector<double> wide = NormaliseCosts(costs, alive, 0.0);
  EXPECT_DOUBLE_EQ(wide[0], 1.0);
  EXPECT_DOUBLE_EQ(wide[1], 0.0);
  EXPECT_TRUE(std::isinf(wide[2]));
  EXPECT_DOUBLE_EQ(wide[3], 0.5);
  const std::vector<double> floored = NormaliseCosts(costs, alive, 4.0);
  EXPECT_DOUBLE_EQ(floored[0], 0.5);
  EXPECT_DOUBLE_EQ(floored[3], 0.25);
  const std::vector<double> flat = NormaliseCosts({2.0, 2.0}, {true, true}, 0.0);
  EXPECT_DOUBLE_EQ(flat[0], 0.0);  // no spread: every candidate is as good
}

// Normalisation makes the weights mean what they say: heading alone turns towards a guide
// point on the left; velocity alone takes the fastest sample; the paper's weights drive
// towards a guide straight ahead at the window's top speed.
TEST(DwaPlanner, WeightsSelectWhatTheySay) {
  DwaConfig config;
  config.rollout = RolloutConfig{2.0, 0.05, 0.2};
  CriticContext context;
  context.pose = Pose2{Vec2(0, 0), 0.0};
  context.guide_point_m = Vec2(0, 5);  // to the left
  const Twist2 moving{0.5, 0.0};
  config.critics = Weights(1, 0, 0, 0);
  const DwaResult heading = DwaPlanner(config).Plan(context.pose, moving, context, FreeSpace());
  EXPECT_GT(heading.command.w_radps, 0.25);  // turns left
  config.critics = Weights(0, 1, 0, 0);
  const DwaResult fast = DwaPlanner(config).Plan(context.pose, moving, context, FreeSpace());
  EXPECT_NEAR(fast.command.v_mps, 0.6, 1e-12);
  config.critics = PaperCritics();
  context.guide_point_m = Vec2(5, 0);
  context.path_m = {Vec2(0, 0), Vec2(5, 0)};
  const DwaResult paper = DwaPlanner(config).Plan(context.pose, moving, context, FreeSpace());
  EXPECT_NEAR(paper.command.v_mps, 0.6, 1e-12);
  EXPECT_NEAR(paper.command.w_radps, 0.0, 1e-12);
  EXPECT_FALSE(paper.braking);
}

// With a wall just ahead nothing fast is admissible; when every sample is dropped the robot
// brakes along its arc and never speeds up, and the drops are counted by reason.
TEST(DwaPlanner, BrakesWhenEverythingIsVetoed) {
  DwaConfig config;
  config.rollout = RolloutConfig{2.0, 0.05, 0.2};
  CriticContext context;
  context.pose = Pose2{Vec2(0, 0), 0.0};
  context.guide_point_m = Vec2(5, 0);
  const DwaResult result =
      DwaPlanner(config).Plan(context.pose, Twist2{1.0, 0.5}, context, WallAt(0.3));
  EXPECT_TRUE(result.braking);
  EXPECT_EQ(result.chosen, -1);
  EXPECT_NEAR(result.command.v_mps, 0.9, 1e-12);
  EXPECT_NEAR(result.command.w_radps, 0.45, 1e-12);  // same curvature
  int dropped = 0;
  for (const auto& [reason, count] : result.dropped) dropped += count;
  EXPECT_EQ(dropped, config.window.linear_samples * config.window.angular_samples);
  EXPECT_FALSE(result.stoppable);  // 0.1 m of room at 0.9 m/s cannot be braked in
}

}  // namespace
}  // namespace navbed::control
