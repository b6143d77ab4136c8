// The manoeuvre planner (control/manoeuvre.hpp) for the Jackal's rectangle, checked against
// the geometry of hand-built walls: every pose along the planned motions, sampled finely, is
// tested for overlap with every blocked cell by the separating-axis theorem (the rectangle
// grown by 1 cm against each cell's square), independently of the clearance the planner read.

#include "control/manoeuvre.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "control/rolling_window.hpp"
#include "core/angles.hpp"

namespace navbed::control {
namespace {

constexpr double kHalfLength = 0.21, kHalfWidth = 0.165;  // the Jackal, m

std::shared_ptr<const ConvexFootprint> Jackal() {
  return std::make_shared<const ConvexFootprint>(
      std::vector<Vec2>{Vec2(-kHalfLength, -kHalfWidth), Vec2(kHalfLength, -kHalfWidth),
                        Vec2(kHalfLength, kHalfWidth), Vec2(-kHalfLength, kHalfWidth)});
}

ManoeuvreConfig JackalConfig() {
  ManoeuvreConfig config;
  config.polygon = Jackal();
  config.robot_radius_m = config.polygon->circumscribed_m();
  config.margin_radius_m = config.robot_radius_m + 0.05;
  return config;
}

/// Whether the rectangle at `pose`, grown by `grow_m`, overlaps the axis-aligned square
/// [lo, hi]: two convex polygons are apart iff one of their edge normals separates them.
bool Overlaps(const Pose2& pose, double grow_m, const Vec2& lo, const Vec2& hi) {
  const Vec2 u(std::cos(pose.yaw_rad), std::sin(pose.yaw_rad)), v(-u.y(), u.x());
  const double a = kHalfLength + grow_m, b = kHalfWidth + grow_m;
  std::array<Vec2, 4> robot{pose.p_m + a * u + b * v, pose.p_m - a * u + b * v,
                            pose.p_m - a * u - b * v, pose.p_m + a * u - b * v};
  const std::array<Vec2, 4> square{lo, Vec2(hi.x(), lo.y()), hi, Vec2(lo.x(), hi.y())};
  for (const Vec2& axis : {u, v, Vec2(1.0, 0.0), Vec2(0.0, 1.0)}) {
    double r_lo = 1e9, r_hi = -1e9, s_lo = 1e9, s_hi = -1e9;
    for (const Vec2& p : robot)
      r_lo = std::min(r_lo, p.dot(axis)), r_hi = std::max(r_hi, p.dot(axis));
    for (const Vec2& p : square)
      s_lo = std::min(s_lo, p.dot(axis)), s_hi = std::max(s_hi, p.dot(axis));
    if (r_hi <= s_lo || s_hi <= r_lo) return false;
  }
  return true;
}

bool HitsAnyCell(const map::OccupancyGrid& grid, const Pose2& pose, double grow_m) {
  for (int j = 0; j < grid.height(); ++j) {
    for (int i = 0; i < grid.width(); ++i) {
      if (!grid.IsBlocked(Cell{i, j})) continue;
      const double r = grid.resolution_m();
      if (Overlaps(pose, grow_m, Vec2(i * r, j * r), Vec2((i + 1) * r, (j + 1) * r))) return true;
    }
  }
  return false;
}

// A pocket open to the south: a wall 5.5 cm ahead of the robot (facing north), walls 6 cm
// beside it, its back 11 cm out of the pocket; the guide to the east. Turning where it stands
// would swing a corner through a wall; the manoeuvre backs out, turns and faces the guide, and
// no pose along it touches a wall.
TEST(PlanManoeuvre, BacksARectangleOutOfAPocketToFaceTheGuide) {
  map::OccupancyGrid grid(200, 200, 0.025);
  for (int i = 90; i <= 109; ++i) grid.SetBlocked(Cell{i, 110}, true);  // y 2.75 .. 2.775
  for (int j = 96; j <= 110; ++j) {                                     // y 2.40 .. 2.775
    grid.SetBlocked(Cell{90, j}, true);                                 // x 2.25 .. 2.275
    grid.SetBlocked(Cell{109, j}, true);                                // x 2.725 .. 2.75
  }
  const RollingWindow window(grid, RollingWindowConfig{6.0, 0.01, 1.0});
  const auto clearance = [&window](const Vec2& p) { return window.Clearance(p); };
  const Pose2 start{Vec2(2.5, 2.5), 0.5 * kPi};
  const Vec2 guide(4.5, 2.5);
  ASSERT_FALSE(HitsAnyCell(grid, start, 0.0));
  const ManoeuvreConfig config = JackalConfig();
  const std::optional<std::vector<ManoeuvreStep>> steps =
      PlanManoeuvre(start, guide, config, clearance);
  ASSERT_TRUE(steps.has_value());
  ASSERT_FALSE(steps->empty());
  // First straight back: 5.5 cm ahead is less than a step and the slack, and a turn of a
  // lattice step either way swings a front corner 6.8 cm sideways, into a wall 6 cm away.
  EXPECT_FALSE(steps->front().turn);
  EXPECT_EQ(steps->front().sign, -1.0);
  Pose2 pose = start;
  for (const ManoeuvreStep& step : *steps) {
    for (int k = 1; k <= 100; ++k) {
      const double part = step.sign * step.amount / 100.0;
      if (step.turn) {
        pose.yaw_rad += part;
      } else {
        pose.p_m += part * Vec2(std::cos(pose.yaw_rad), std::sin(pose.yaw_rad));
      }
      ASSERT_FALSE(HitsAnyCell(grid, pose, 0.01)) << pose.p_m.transpose() << " " << pose.yaw_rad;
    }
  }
  const Vec2 to_guide = guide - pose.p_m;
  EXPECT_LE(std::abs(AngleDifference(std::atan2(to_guide.y(), to_guide.x()), pose.yaw_rad)),
            config.facing_rad + 1e-9);
  // From there the robot with its 5 cm margin drives 0.3 m on without touching a wall.
  for (int k = 0; k <= 30; ++k) {
    const Pose2 ahead{pose.p_m + 0.01 * k * Vec2(std::cos(pose.yaw_rad), std::sin(pose.yaw_rad)),
                      pose.yaw_rad};
    ASSERT_FALSE(HitsAnyCell(grid, ahead, 0.05)) << k;
  }
}

TEST(PlanManoeuvre, NothingToDoWhenTheRobotFacesTheGuideInTheOpen) {
  const map::OccupancyGrid grid(100, 100, 0.05);
  const RollingWindow window(grid, RollingWindowConfig{6.0, 0.01, 1.0});
  const auto steps = PlanManoeuvre(Pose2{Vec2(2.5, 2.5), 0.0}, Vec2(4.5, 2.6), JackalConfig(),
                                   [&window](const Vec2& p) { return window.Clearance(p); });
  ASSERT_TRUE(steps.has_value());
  EXPECT_TRUE(steps->empty());
}

// Walled in on every side: no motion of the lattice is clear, so no manoeuvre.
TEST(PlanManoeuvre, NoneForARobotWalledInOnEverySide) {
  map::OccupancyGrid grid(100, 100, 0.05);
  for (int i = 44; i <= 55; ++i)
    grid.SetBlocked(Cell{i, 54}, true), grid.SetBlocked(Cell{i, 45}, true);
  for (int j = 45; j <= 54; ++j)
    grid.SetBlocked(Cell{44, j}, true), grid.SetBlocked(Cell{55, j}, true);
  // The room inside: x 2.25 .. 2.75, y 2.30 .. 2.70; the robot, east-facing, 0.42 x 0.33:
  // 4 cm ahead and behind, 3.5 cm beside it: less than a step and the 2 cm slack.
  const RollingWindow window(grid, RollingWindowConfig{6.0, 0.01, 1.0});
  const Pose2 start{Vec2(2.5, 2.5), 0.0};
  ASSERT_FALSE(HitsAnyCell(grid, start, 0.0));
  const auto steps = PlanManoeuvre(start, Vec2(4.5, 4.5), JackalConfig(),
                                   [&window](const Vec2& p) { return window.Clearance(p); });
  EXPECT_FALSE(steps.has_value());
}

}  // namespace
}  // namespace navbed::control
