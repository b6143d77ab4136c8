#include "control/fusion_planner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <set>

#include "core/rng.hpp"
#include "map/grid_traversal.hpp"

namespace navbed::control {
namespace {

// A 20 m x 10 m room of 1 m cells, start on the left, goal on the right, nothing in between.
struct Room {
  map::OccupancyGrid known{20, 10, 1.0};
  Pose2 start{Vec2(1.5, 5.5), 0.0};
  Vec2 goal{18.5, 5.5};
  FusionConfig config;
  Room() {
    config.local.rollout = RolloutConfig{1.5, 0.05, 0.25};
    config.local.robot_radius_m = 0.2;
  }
};

// Distance from p to the square of cell c (1 m cells from the origin).
double ToCell(const Vec2& p, Cell c) {
  const Vec2 q = p.cwiseMax(Vec2(c.i, c.j)).cwiseMin(Vec2(c.i + 1, c.j + 1));
  return (p - q).norm();
}

std::size_t Count(const std::vector<FusionEvent>& events, const std::string& kind) {
  return static_cast<std::size_t>(std::count_if(events.begin(), events.end(), [&](const FusionEvent& e) { return e.kind == kind; }));
}

// A scan that finds an obstacle on the path makes the planner mark it and replan around it:
// the new path keeps the footprint's radius from the sensed cell. A later scan whose beam
// passes through the cell clears it again.
TEST(FusionPlanner, ReplansAroundASensedCellAndClearsItWhenSeenFree) {
  Room room;
  FusionPlanner fusion(room.known, room.goal, room.config);
  ASSERT_TRUE(fusion.Start(room.start, 0.0));
  const Cell blocker{8, 5};
  EXPECT_LT(std::min_element(fusion.path_m().begin(), fusion.path_m().end(),
                             [&](const Vec2& a, const Vec2& b) { return ToCell(a, blocker) < ToCell(b, blocker); })
                ->y(), 6.0);  // the first path runs through the cell's row
  // Two returns inside the cell's face, from (3.5, 5.5).
  const Pose2 sensor{Vec2(3.5, 5.5), 0.0};
  const std::vector<double> angles{std::atan2(0.2, 4.6), std::atan2(-0.2, 4.6)};
  const std::vector<double> ranges{std::hypot(4.6, 0.2), std::hypot(4.6, 0.2)};
  fusion.OnScan(ScanView{sensor, &angles, &ranges, 6.0}, 1.0);
  EXPECT_TRUE(fusion.planning_map().IsBlocked(blocker));
  EXPECT_EQ(fusion.replans(), 1);
  EXPECT_EQ(Count(fusion.events(), "replan"), 1u);
  for (const Vec2& p : fusion.path_m()) EXPECT_GE(ToCell(p, blocker), 0.25 - 1e-9) << p.transpose();
  // Seen free: the beams now run to their maximum range through the cell.
  const std::vector<double> far{6.0, 6.0};
  fusion.OnScan(ScanView{sensor, &angles, &far, 6.0}, 1.1);
  EXPECT_FALSE(fusion.planning_map().IsBlocked(blocker));
}

// A body that covers part of a cell (a mover, say) is hit by one beam and passed by another
// in the same scan: the cell stays blocked from scan to scan, and the planner tries to replan
// once, not on every scan (the beam that passes would clear it and the return mark it fresh
// again). The cell is the only way through a wall, so every try finds no other path.
TEST(FusionPlanner, ACellHitAndPassedInOneScanStaysAndIsReplannedForOnce) {
  Room room;
  const Cell blocker{8, 5};
  for (int j = 0; j < room.known.height(); ++j) {
    if (j != blocker.j) room.known.SetBlocked(Cell{blocker.i, j}, true);
  }
  FusionPlanner fusion(room.known, room.goal, room.config);
  ASSERT_TRUE(fusion.Start(room.start, 0.0));
  const Pose2 sensor{Vec2(3.5, 5.5), 0.0};
  // Through the cell's upper part to the maximum range (leaving it at x = 9, y = 5.86), and a
  // return from its lower part at (8.5, 5.3).
  const std::vector<double> angles{std::atan2(0.3, 5.0), std::atan2(-0.2, 5.0)};
  const std::vector<double> ranges{6.0, std::hypot(5.0, 0.2)};
  for (int k = 0; k < 5; ++k) {
    fusion.OnScan(ScanView{sensor, &angles, &ranges, 6.0}, 1.0 + 0.1 * k);
    EXPECT_TRUE(fusion.planning_map().IsBlocked(blocker)) << k;
  }
  EXPECT_EQ(fusion.replans(), 0);
  EXPECT_EQ(Count(fusion.events(), "replan"), 1u);  // "no other path, keeping it"
}

// With the robot held still the progress checker starts a recovery every progress_timeout_s,
// taking its two behaviours in turn, and gives up after max_recoveries in a row.
TEST(FusionPlanner, RecoversThenGivesUpWithoutProgress) {
  Room room;
  room.config.progress_timeout_s = 2.0;
  room.config.max_recoveries = 4;
  FusionPlanner fusion(room.known, room.goal, room.config);
  ASSERT_TRUE(fusion.Start(room.start, 0.0));
  const std::vector<double> angles{0.0}, ranges{6.0};
  double t = 0.0;
  for (; t < 30.0 && !fusion.stuck(); t += 0.1) {
    fusion.OnScan(ScanView{room.start, &angles, &ranges, 6.0}, t);
    fusion.Control(room.start, Twist2{0.0, 0.0}, t);
  }
  ASSERT_TRUE(fusion.stuck());
  EXPECT_EQ(fusion.recoveries(), 5);  // four, and the fifth that finds the limit passed
  std::vector<std::string> details;
  for (const FusionEvent& e : fusion.events()) {
    if (e.kind == "recovery") details.push_back(e.detail);
  }
  ASSERT_EQ(details.size(), 4u);
  for (const std::size_t k : {0u, 2u}) {  // replanning and turning to the guide, ...
    EXPECT_NE(details[k].find("cleared the sensed cells"), std::string::npos) << details[k];
    EXPECT_NE(details[k].find("rotating towards the guide"), std::string::npos) << details[k];
  }
  for (const std::size_t k : {1u, 3u})  // ... in turn with backing off
    EXPECT_NE(details[k].find("moving away"), std::string::npos) << details[k];
  EXPECT_EQ(Count(fusion.events(), "stuck"), 1u);
  // The first came once progress_timeout_s had passed without progress.
  const auto first = std::find_if(fusion.events().begin(), fusion.events().end(),
                                  [](const FusionEvent& e) { return e.kind == "recovery"; });
  EXPECT_GT(first->t_s, 2.0);
  EXPECT_LE(first->t_s, 2.0 + 0.1 + 1e-9);
  const Twist2 after = fusion.Control(room.start, Twist2{0.0, 0.0}, t);
  EXPECT_EQ(after.v_mps, 0.0);
  EXPECT_EQ(after.w_radps, 0.0);
}

// A local planner that keeps the robot where it is although it could drive (can_translate): a
// minimum of its costs it will not leave, when it is memoryless.
class RestingPlanner : public LocalPlanner {
 public:
  explicit RestingPlanner(bool memoryless) : memoryless_(memoryless) {}
  std::string_view name() const override { return "resting"; }
  bool memoryless() const override { return memoryless_; }
  LocalPlan Compute(const LocalPlanInput&) override {
    LocalPlan plan;
    plan.can_translate = true;
    return plan;
  }
  double clearance_reach_m() const override { return 0.05; }

 private:
  bool memoryless_;
};

// Resting by choice starts a recovery after rest_timeout_s, not progress_timeout_s, once
// between two progresses; never with rest_timeout_s 0, with a mover tracked (it may be waited
// for), or for a planner that may mean to wait (not memoryless).
TEST(FusionPlanner, RestingByChoiceStartsARecoveryOnceBeforeTheProgressTimeout) {
  const auto recovery_times = [](double rest_timeout_s, bool tracked, bool memoryless = true) {
    Room room;
    room.config.rest_timeout_s = rest_timeout_s;
    room.config.rotate_max_s = 0.5;
    FusionPlanner fusion(room.known, room.goal, room.config,
                         std::make_unique<RestingPlanner>(memoryless));
    EXPECT_TRUE(fusion.Start(room.start, 0.0));
    if (tracked) fusion.OnTracks({TrackedObstacle{1, Vec2(15.0, 2.0), Vec2::Zero(), 0.3}}, 0.0);
    std::vector<double> times;
    for (double t = 0.0; t < 14.0; t += 0.1) {
      fusion.Control(room.start, Twist2{0.0, 0.0}, t);
      for (const FusionEvent& e : fusion.events()) {
        if (e.kind == "recovery" && (times.empty() || e.t_s > times.back())) times.push_back(e.t_s);
      }
    }
    return times;
  };
  const std::vector<double> resting = recovery_times(1.0, false);
  ASSERT_GE(resting.size(), 2u);
  EXPECT_GE(resting[0], 1.0);  // ten cycles at rest, then the recovery
  EXPECT_LE(resting[0], 1.0 + 0.1 + 1e-9);
  // The next waits for the progress timeout (6 s) from the first.
  EXPECT_GT(resting[1], resting[0] + 6.0);
  EXPECT_LE(resting[1], resting[0] + 6.0 + 0.1 + 1e-9);
  for (const std::vector<double>& none :
       {recovery_times(0.0, false), recovery_times(1.0, true), recovery_times(1.0, false, false)}) {
    ASSERT_FALSE(none.empty());
    EXPECT_GT(none[0], 6.0);  // the progress timeout alone
  }
}

// Driving along the path is progress: no recovery.
TEST(FusionPlanner, ProgressAlongThePathStartsNoRecovery) {
  Room room;
  room.config.progress_timeout_s = 2.0;
  FusionPlanner fusion(room.known, room.goal, room.config);
  ASSERT_TRUE(fusion.Start(room.start, 0.0));
  for (double t = 0.0; t < 15.0; t += 0.1) {
    fusion.Control(Pose2{Vec2(1.5 + 1.0 * t, 5.5), 0.0}, Twist2{1.0, 0.0}, t);
  }
  EXPECT_EQ(fusion.recoveries(), 0);
  EXPECT_FALSE(fusion.stuck());
}

// The oscillation detector on hand-made histories: left-right-left in place is oscillation;
// the same turns while driving a metre, too few flips, or too short a history are not.
TEST(Oscillating, FlipsInPlaceWithinTheWindow) {
  std::deque<CommandSample> in_place, driving, few;
  for (int k = 0; k < 40; ++k) {
    const double t = 0.1 * k, w = (k / 4) % 2 == 0 ? 0.5 : -0.5;  // flips every 0.4 s: 9 flips
    in_place.push_back({t, Vec2(1.0, 1.0), w});
    driving.push_back({t, Vec2(1.0 + 0.025 * k, 1.0), w});
    few.push_back({t, Vec2(1.0, 1.0), k < 20 ? 0.5 : -0.5});
  }
  EXPECT_TRUE(Oscillating(in_place, 4.0, Vec2(1.0, 1.0), 4.0, 8, 0.3));
  EXPECT_FALSE(Oscillating(driving, 4.0, Vec2(2.0, 1.0), 4.0, 8, 0.3));
  EXPECT_FALSE(Oscillating(few, 4.0, Vec2(1.0, 1.0), 4.0, 8, 0.3));
  EXPECT_FALSE(Oscillating({in_place.begin() + 20, in_place.end()}, 4.0, Vec2(1.0, 1.0), 4.0, 4, 0.3));
}

// global_planner "none" is pure DWA: the path is the goal alone and the guide is the goal.
TEST(FusionPlanner, NoneDrivesStraightAtTheGoal) {
  Room room;
  room.config.global_planner = "none";
  FusionPlanner fusion(room.known, room.goal, room.config);
  ASSERT_TRUE(fusion.Start(room.start, 0.0));
  ASSERT_EQ(fusion.path_m().size(), 1u);
  fusion.Control(room.start, Twist2{0.0, 0.0}, 0.0);
  EXPECT_EQ(fusion.guide_point_m(), room.goal);
  EXPECT_GT(fusion.last_local().command.v_mps, 0.0);  // sets off towards it
}

// No path on the known map: Start fails and says so.
TEST(FusionPlanner, WallBetweenStartAndGoalIsNoPath) {
  Room room;
  for (int j = 0; j < 10; ++j) room.known.SetBlocked(Cell{10, j}, true);
  FusionPlanner fusion(room.known, room.goal, room.config);
  EXPECT_FALSE(fusion.Start(room.start, 0.0));
  EXPECT_EQ(Count(fusion.events(), "no_path"), 1u);
}

// A scan clears the sensed cells its beams pass through before their returns. The planner
// walks only where along a beam a sensed cell can be (and from far out when no known wall lies
// before that): what it clears must be what walking every beam whole from the sensor clears,
// the rule written out here (a known wall or the map's edge ends a beam, a return's cell and a
// cell another beam of the scan ends in stay), over scans from random poses in a room with
// walls, with evenly spaced beams and with uneven ones.
TEST(FusionPlanner, ClearsWhatWalkingEveryBeamWholeClears) {
  for (const bool even : {true, false}) {
    SCOPED_TRACE(even ? "even beams" : "uneven beams");
    map::OccupancyGrid known(40, 40, 0.25);
    for (int j = 4; j <= 14; ++j) known.SetBlocked(Cell{20, j}, true);
    for (int i = 8; i <= 16; ++i) known.SetBlocked(Cell{i, 30}, true);
    for (int j = 20; j <= 36; ++j) known.SetBlocked(Cell{30, j}, true);
    FusionConfig config;
    config.local.rollout = RolloutConfig{1.5, 0.05, 0.25};
    config.local.robot_radius_m = 0.2;
    FusionPlanner fusion(known, Vec2(8.6, 8.6), config);
    ASSERT_TRUE(fusion.Start(Pose2{Vec2(1.1, 1.1), 0.0}, 0.0));
    const auto sensed = [&] {
      std::set<Cell> cells;
      for (int j = 0; j < known.height(); ++j) {
        for (int i = 0; i < known.width(); ++i) {
          if (fusion.planning_map().IsBlocked(Cell{i, j}) && !known.IsBlocked(Cell{i, j}))
            cells.insert(Cell{i, j});
        }
      }
      return cells;
    };
    constexpr double kMaxRange = 6.0;
    Rng rng(7);
    std::vector<double> angles(180);
    for (std::size_t b = 0; b < angles.size(); ++b) {
      angles[b] = -kPi + 2.0 * kPi * (b + (even ? 0.0 : rng.Uniform(0.0, 0.9))) / angles.size();
    }
    std::size_t cleared_total = 0;
    for (int scan = 0; scan < 60; ++scan) {
      Pose2 pose;
      do {
        pose = Pose2{Vec2(rng.Uniform(0.3, 9.7), rng.Uniform(0.3, 9.7)), rng.Uniform(-kPi, kPi)};
      } while (known.IsBlocked(*known.CellContaining(pose.p_m)));
      std::vector<double> ranges(angles.size());
      for (double& r : ranges) r = rng.Bernoulli(0.3) ? kMaxRange : rng.Uniform(0.3, kMaxRange);
      const std::set<Cell> before = sensed();
      fusion.OnScan(ScanView{pose, &angles, &ranges, kMaxRange}, 1.0 + 0.1 * scan);
      const std::vector<Cell>& hit = fusion.window().unknown_cells();
      const std::set<Cell> hit_set(hit.begin(), hit.end());
      std::set<Cell> expected = before;
      for (std::size_t b = 0; b < angles.size(); ++b) {
        const Vec2& direction = fusion.window().beam_directions()[b];
        const auto end_cell = known.CellContaining(pose.p_m + ranges[b] * direction);
        map::TraverseRay(known, pose.p_m, direction, ranges[b], [&](Cell c, double) {
          if (ranges[b] < kMaxRange && end_cell && c == *end_cell) return false;
          if (!known.InBounds(c) || known.IsBlocked(c)) return false;
          if (!hit_set.count(c)) expected.erase(c);
          return true;
        });
      }
      cleared_total += before.size() - expected.size();
      expected.insert(hit.begin(), hit.end());
      EXPECT_EQ(sensed(), expected) << "scan " << scan;
    }
    EXPECT_GT(cleared_total, 50u);  // the scans did clear (a test of something)
  }
}

}  // namespace
}  // namespace navbed::control
