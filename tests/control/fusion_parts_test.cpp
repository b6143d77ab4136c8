// The small parts the fusion planner composes, each on its own: the path tracker (closest
// point, key points, guide), the progress checker and the oscillation detector, the recovery
// motions. Expected values from the geometry of hand-built paths and histories.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "control/path_tracker.hpp"
#include "control/progress.hpp"
#include "control/recovery.hpp"
#include "control/rolling_window.hpp"
#include "core/angles.hpp"

namespace navbed::control {
namespace {

/// A straight path along x from (0, 0) to (length, 0) every 0.1 m, with key points at x = 3
/// (a bend, say) and at the end.
PathTracker StraightPath(double length_m) {
  PathTracker tracker(PathTrackerConfig{0.1, 0.5, 1.5});
  std::vector<Vec2> points;
  for (int k = 0; k <= static_cast<int>(std::lround(length_m / 0.1)); ++k) points.emplace_back(0.1 * k, 0.0);
  tracker.SetPath(points, {planning::KeyPoint{Vec2(3.0, 0.0), 3.0}, planning::KeyPoint{Vec2(length_m, 0.0), length_m}});
  return tracker;
}

TEST(PathTracker, ClosestPointRemainingAndGuide) {
  PathTracker tracker = StraightPath(10.0);
  std::vector<std::size_t> reached;
  const auto on_key = [&](std::size_t k) { reached.push_back(k); };
  tracker.Update(Pose2{Vec2(1.02, 0.3), 0.0}, on_key);
  EXPECT_EQ(tracker.closest(), 10u);               // x = 1.0 is the nearest sample
  EXPECT_NEAR(tracker.remaining_m(), 9.0, 1e-12);  // 90 samples of 0.1 m left
  EXPECT_NEAR(tracker.RemainingFrom(Vec2(1.02, 0.3)), 9.0 + std::hypot(0.02, 0.3), 1e-12);
  // The key point at x = 3 is 2 m ahead, beyond the 1.5 m lookahead: the guide is the path
  // point 1.5 m on, at x = 2.5.
  EXPECT_TRUE(reached.empty());
  EXPECT_NEAR(tracker.guide_point_m().x(), 2.5, 1e-12);
  // Within the lookahead of the key point: the guide is the key point itself.
  tracker.Update(Pose2{Vec2(2.0, 0.0), 0.0}, on_key);
  EXPECT_NEAR(tracker.guide_point_m().x(), 3.0, 1e-12);
  // Within key_point_radius_m (0.5 m) of it: reached, and the next key point (the goal,
  // 7.4 m on) gives a guide 1.5 m ahead again.
  tracker.Update(Pose2{Vec2(2.6, 0.0), 0.0}, on_key);
  ASSERT_EQ(reached, std::vector<std::size_t>{0});
  EXPECT_EQ(tracker.next_key_point(), 1u);
  EXPECT_NEAR(tracker.guide_point_m().x(), 4.1, 1e-12);
}

// The path ahead the local planner sees: every second sample from the closest point, over the
// lookahead plus 20 samples (1.5 m + 2 m, give or take a sample), its last sample included.
TEST(PathTracker, PathAheadIsEverySecondSampleOfTheSpan) {
  PathTracker tracker = StraightPath(10.0);
  tracker.Update(Pose2{Vec2(0.0, 0.0), 0.0}, [](std::size_t) {});
  const std::vector<Vec2> ahead = tracker.PathAhead();
  ASSERT_FALSE(ahead.empty());
  EXPECT_NEAR(ahead.front().x(), 0.0, 1e-12);
  EXPECT_NEAR(ahead[1].x(), 0.2, 1e-12);
  EXPECT_GE(ahead.back().x(), 3.4 - 1e-12);
  EXPECT_LE(ahead.back().x(), 3.6 + 1e-12);
  for (std::size_t k = 1; k < ahead.size(); ++k) EXPECT_LE(ahead[k].x() - ahead[k - 1].x(), 0.2 + 1e-12);
}

/// Whether the segment a-b keeps more than `r` from the open box [lo, hi] (exact: the
/// segment clipped against the box grown by r, Liang-Barsky, then the rounded corners).
bool SegmentClearOfBox(const Vec2& a, const Vec2& b, const Vec2& lo, const Vec2& hi, double r) {
  const auto point_to_segment = [&](const Vec2& p) {
    const Vec2 d = b - a;
    const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
    return (a + t * d - p).norm();
  };
  // The segment meets the box grown by r on each axis (a cross of two slabs)?
  const auto meets_slabs = [&](const Vec2& l, const Vec2& h) {
    double t0 = 0.0, t1 = 1.0;
    for (int axis = 0; axis < 2; ++axis) {
      const double d = b[axis] - a[axis];
      if (std::abs(d) < 1e-15) {
        if (a[axis] <= l[axis] || a[axis] >= h[axis]) return false;
        continue;
      }
      double u = (l[axis] - a[axis]) / d, v = (h[axis] - a[axis]) / d;
      if (u > v) std::swap(u, v);
      t0 = std::max(t0, u), t1 = std::min(t1, v);
    }
    return t0 < t1;
  };
  if (meets_slabs(lo - Vec2(r, 0.0), hi + Vec2(r, 0.0)) ||
      meets_slabs(lo - Vec2(0.0, r), hi + Vec2(0.0, r)))
    return false;
  for (const Vec2& corner : {lo, hi, Vec2(lo.x(), hi.y()), Vec2(hi.x(), lo.y())}) {
    if (point_to_segment(corner) <= r) return false;
  }
  return true;
}

// An L-shaped path, east along y = 0 to x = 2.2 and then north, round a block [1.0, 1.9] x
// [0.3, 1.5] inside its bend; the key point (2.2, 1.0) is on the north leg. From (0.5, 0) a line
// to (2.2, y) passes the block's corner (1.9, 0.3) at y * 1.4 / 1.7 there, so with 5 cm to keep
// the farthest sample in sight is (2.2, 0.3) (0.052 m from the corner; (2.2, 0.4): inside).
TEST(PathTracker, AGuideBehindACornerGivesWayToTheFarthestPointInSight) {
  PathTracker tracker(PathTrackerConfig{0.1, 0.5, 5.0});
  std::vector<Vec2> points;
  for (int k = 0; k <= 22; ++k) points.emplace_back(0.1 * k, 0.0);
  for (int k = 1; k <= 20; ++k) points.emplace_back(2.2, 0.1 * k);
  const double key_s = 2.2 + 1.0;
  tracker.SetPath(points, {planning::KeyPoint{Vec2(2.2, 1.0), key_s},
                           planning::KeyPoint{points.back(), 2.2 + 2.0}});
  tracker.Update(Pose2{Vec2(0.5, 0.0), 0.0}, [](std::size_t) {});
  ASSERT_NEAR(tracker.guide_point_m().y(), 1.0, 1e-12);
  const Vec2 lo(1.0, 0.3), hi(1.9, 1.5);
  int tests = 0;
  const auto in_sight = [&](const Vec2& a, const Vec2& b) {
    ++tests;
    return SegmentClearOfBox(a, b, lo, hi, 0.05);
  };
  const Vec2 guide = tracker.GuideInSight(Vec2(0.5, 0.0), in_sight);
  EXPECT_NEAR(guide.x(), 2.2, 1e-12);
  EXPECT_NEAR(guide.y(), 0.3, 1e-12);
  EXPECT_EQ(tests, 1 + 8);  // the key point, then (2.2, 1.0) down to (2.2, 0.3)
  // The path within 0.2 m of the line as well: the corner (2.2, 0) is 1.7 y / |(1.7, y)| from
  // the line to (2.2, y): 0.199 m for y = 0.2, 0.295 m for y = 0.3.
  const Vec2 along =
      tracker.GuideInSight(Vec2(0.5, 0.0), in_sight, std::numeric_limits<double>::infinity(), 0.2);
  EXPECT_NEAR(along.x(), 2.2, 1e-12);
  EXPECT_NEAR(along.y(), 0.2, 1e-12);
  // No farther than 1 m along the path: the sample there, x = 1.5, which is in sight.
  const Vec2 near = tracker.GuideInSight(Vec2(0.5, 0.0), in_sight, 1.0);
  EXPECT_NEAR(near.x(), 1.5, 1e-12);
  EXPECT_NEAR(near.y(), 0.0, 1e-12);
  // In sight: the guide itself, at one test. Nothing in sight: the guide as it is.
  tests = 0;
  EXPECT_EQ(tracker.GuideInSight(Vec2(2.2, 0.0), in_sight), tracker.guide_point_m());
  EXPECT_EQ(tests, 1);
  const auto never = [](const Vec2&, const Vec2&) { return false; };
  EXPECT_EQ(tracker.GuideInSight(Vec2(0.5, 0.0), never), tracker.guide_point_m());
  // A guide set by hand is returned as it is until the next Update.
  tracker.set_guide_point_m(Vec2(9.0, 9.0));
  EXPECT_EQ(tracker.GuideInSight(Vec2(0.5, 0.0), never), Vec2(9.0, 9.0));
}

TEST(ProgressChecker, ProgressIsAStepBelowTheBestSoFar) {
  ProgressChecker progress(0.1, 6.0);
  progress.Restart(0.0);
  EXPECT_FALSE(progress.Update(10.0, 0.0));   // the baseline
  EXPECT_FALSE(progress.Update(9.95, 1.0));   // less than a step
  EXPECT_TRUE(progress.Update(9.85, 2.0));    // a step: the clock restarts at 2 s
  EXPECT_FALSE(progress.Stalled(8.0));        // 6 s since, not more
  EXPECT_TRUE(progress.Stalled(8.01));
  progress.Rebaseline();                      // a new path is not progress
  EXPECT_FALSE(progress.Update(3.0, 8.5));
  EXPECT_TRUE(progress.Stalled(8.5));         // ... and not a restart of the clock either
}

TEST(OscillationDetector, FlipsInPlaceOverTheWindow) {
  OscillationDetector detector(4.0, 8, 0.3);
  for (int k = 0; k <= 40; ++k) detector.Record(0.1 * k, Vec2(1.0, 1.0), k % 2 ? 0.5 : -0.5);
  EXPECT_TRUE(detector.Oscillating(4.0, Vec2(1.0, 1.0)));
  EXPECT_FALSE(detector.Oscillating(4.0, Vec2(1.5, 1.0)));  // it moved away meanwhile
  detector.Clear();
  EXPECT_FALSE(detector.Oscillating(4.0, Vec2(1.0, 1.0)));
}

TEST(RestDetector, RestingIsEveryCycleOfTheHoldAtRestByChoice) {
  RestDetector rest(1.0);
  for (int k = 0; k <= 9; ++k) rest.Record(2.0 + 0.1 * k, true);
  EXPECT_FALSE(rest.Resting(2.9));  // 0.9 s of it
  rest.Record(3.0, true);
  EXPECT_TRUE(rest.Resting(3.0));
  rest.Record(3.1, false);  // one cycle that drives (or had no choice) starts it over
  EXPECT_FALSE(rest.Resting(3.1));
  for (int k = 2; k <= 11; ++k) rest.Record(3.0 + 0.1 * k, true);
  EXPECT_FALSE(rest.Resting(4.1));  // from 3.2 s: 0.9 s
  EXPECT_TRUE(rest.Resting(4.2));
  rest.Clear();
  EXPECT_FALSE(rest.Resting(4.2));
}

TEST(AtRest, BothTheTwistAndTheCommandBelowTheSlowSpeeds) {
  EXPECT_TRUE(AtRest(Twist2{0.0, 0.0}, Twist2{0.0, 0.0}));
  EXPECT_TRUE(AtRest(Twist2{1e-17, 0.01}, Twist2{0.0, -0.03}));
  EXPECT_FALSE(AtRest(Twist2{0.0, 0.0}, Twist2{kSlowSpeedMps, 0.0}));    // it drives off
  EXPECT_FALSE(AtRest(Twist2{0.0, 0.0}, Twist2{0.0, -kSlowTurnRadps}));  // it turns
  EXPECT_FALSE(AtRest(Twist2{0.2, 0.0}, Twist2{0.0, 0.0}));              // it is braking
}

// Rotating towards the guide: the short way at the configured speed, over when facing it.
TEST(RecoveryMotion, RotatesTheShortWayUntilFacingTheGuide) {
  const map::OccupancyGrid known(10, 10, 1.0);
  RollingWindow window(known);
  RecoveryMotion recovery(RecoveryConfig{3.0, 0.3, 0.2, 1.0, 0.2});
  const Pose2 pose{Vec2(5.0, 5.0), 0.0};
  recovery.Begin(RecoveryMotion::Kind::kRotate, pose, 0.0, window);
  const std::optional<Twist2> left = recovery.Drive(pose, 0.1, Vec2(5.0, 8.0), window);  // guide at +90 degrees
  ASSERT_TRUE(left.has_value());
  EXPECT_EQ(left->v_mps, 0.0);
  EXPECT_EQ(left->w_radps, 1.0);
  EXPECT_FALSE(recovery.Drive(Pose2{Vec2(5.0, 5.0), 1.5}, 0.2, Vec2(5.0, 8.0), window).has_value());
  EXPECT_FALSE(recovery.active());
}

// The Jackal's rectangle 3 cm in front of a wall, the guide to its left: turning where it
// stands would swing its front corner (0.267 m from the centre) through the wall (0.24 m
// ahead), so it first backs straight away from the wall, then turns to face the guide. Checked
// against the wall itself: every corner stays off it along the way, sampled finely.
TEST(RecoveryMotion, APolygonThatCannotTurnBacksOffUntilItCanThenTurns) {
  map::OccupancyGrid known(100, 100, 0.05);  // 5 m; a wall along x = 3.0 .. 3.05
  for (int j = 0; j < 100; ++j) known.SetBlocked(Cell{60, j}, true);
  const RollingWindow window(known, RollingWindowConfig{6.0, 0.05, 1.0});
  const auto jackal = std::make_shared<const ConvexFootprint>(std::vector<Vec2>{
      Vec2(-0.21, -0.165), Vec2(0.21, -0.165), Vec2(0.21, 0.165), Vec2(-0.21, 0.165)});
  RecoveryConfig config{3.0, 0.3, 0.2, 1.0, jackal->circumscribed_m(), jackal};
  RecoveryMotion recovery(config);
  Pose2 pose{Vec2(3.0 - 0.24, 2.5), 0.0};
  const Vec2 guide(2.76, 4.5);
  const auto max_corner_x = [&](const Pose2& at) {
    double x = -1e9;
    for (const Vec2& v : jackal->vertices())
      x = std::max(x, at.p_m.x() + std::cos(at.yaw_rad) * v.x() - std::sin(at.yaw_rad) * v.y());
    return x;
  };
  recovery.Begin(RecoveryMotion::Kind::kRotate, pose, 0.0, window);
  bool backed = false;
  int cycles = 0;
  for (double t = 0.1; cycles < 200; t += 0.1, ++cycles) {
    const std::optional<Twist2> command = recovery.Drive(pose, t, guide, window);
    if (!command) break;
    if (cycles == 0) {  // first away from the wall, straight
      EXPECT_LT(command->v_mps, 0.0);
      EXPECT_EQ(command->w_radps, 0.0);
    }
    backed = backed || command->v_mps < 0.0;
    for (int sub = 0; sub < 10; ++sub) {  // the motion, exactly (a line or a turn on the spot)
      pose.p_m += 0.01 * command->v_mps * Vec2(std::cos(pose.yaw_rad), std::sin(pose.yaw_rad));
      pose.yaw_rad += 0.01 * command->w_radps;
      ASSERT_LT(max_corner_x(pose), 3.0) << "t " << t;
    }
  }
  EXPECT_TRUE(backed);
  EXPECT_LT(cycles, 200);
  const Vec2 to_guide = guide - pose.p_m;
  EXPECT_LT(
      std::abs(std::remainder(std::atan2(to_guide.y(), to_guide.x()) - pose.yaw_rad, 2 * kPi)),
      0.2 + 0.1);  // faces the guide, within the recovery's tolerance plus a period's turn
  EXPECT_LT(pose.p_m.x(), 3.0 - 0.267);  // it had to back off at least this far to turn at all
}

}  // namespace
}  // namespace navbed::control
