// Prediction of tracked obstacles in the DWA's rollouts: the moving contact at the time the
// geometry gives, nothing changed without tracks, and the DWA leaving a walker's way.

#include "control/prediction.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "control/critics/time_to_collision_critic.hpp"
#include "control/dwa_planner.hpp"
#include "control/rollout.hpp"
#include "core/rng.hpp"

namespace navbed::control {
namespace {

ClearanceFunction FreeSpace() {
  return [](const Vec2&) { return 100.0; };
}

TEST(Prediction, HeadOnContactComesWhenTheGrownDiscsMeet) {
  // The robot (disc 0.25) drives along +x at 1 m/s; a walker (0.3, margin 0.05, growth 0.1 m per m)
  // comes from x = 4 at -1 m/s. The gap 4 - 2t - 0.25 - 0.35 - 0.1t closes at t = 3.4 / 2.1.
  const PredictionConfig config{0.1, 0.05, 0.2, 5.0};
  const Prediction prediction({TrackedObstacle{7, Vec2(4.0, 0.0), Vec2(-1.0, 0.0), 0.3}}, config);
  RolloutConfig rollout;
  rollout.horizon_s = 1.0;  // shorter than the contact: the arc is continued for the walker
  rollout.step_s = 0.05;
  rollout.radius_m = 0.25;
  const Rollout r = Simulate(Pose2{}, Twist2{1.0, 0.0}, rollout, FreeSpace(),
                             RolloutTrig{1.0, 0.0, 1.0, 0.0}, &prediction);
  const double contact = 3.4 / 2.1;
  EXPECT_NEAR(r.time_to_moving_contact_s, std::ceil(contact / 0.05 - 1e-9) * 0.05, 1e-9);
  // The conflict (gap under 0.2 m) comes 0.2 / 2.1 s before.
  EXPECT_NEAR(r.time_to_conflict_s, std::ceil((contact - 0.2 / 2.1) / 0.05 - 1e-9) * 0.05, 1e-9);
  EXPECT_EQ(r.poses.size(), 20u);  // the rollout's own horizon; the walker's check goes on
  EXPECT_TRUE(std::isinf(r.time_to_collision_s));  // nothing static
}

// FirstWithin, the rollouts' block-skipping search, finds exactly the first position Within()
// finds walking every position in turn: random tracks and random arcs, each gap.
TEST(Prediction, FirstWithinEqualsWithinAtEachPositionInTurn) {
  Rng rng(17);
  for (int trial = 0; trial < 400; ++trial) {
    std::vector<TrackedObstacle> tracks;
    const int n_tracks = static_cast<int>(rng.UniformInt(1, 8));
    for (int k = 0; k < n_tracks; ++k) {
      TrackedObstacle t{k, Vec2(rng.Uniform(-6, 6), rng.Uniform(-6, 6)),
                        Vec2(rng.Uniform(-1.5, 1.5), rng.Uniform(-1.5, 1.5)),
                        rng.Uniform(0.1, 0.4)};
      t.position_std_m = rng.Uniform(0.0, 0.1);
      t.velocity_std_mps = rng.Uniform(0.0, 0.1);
      tracks.push_back(t);
    }
    const Prediction prediction(tracks, PredictionConfig{rng.Uniform(0, 0.2), 0.05, 0.2, 5.0});
    const double v = rng.Uniform(-0.5, 1.0), w = rng.Uniform(-2.0, 2.0), step = 0.05;
    std::vector<Vec2> positions;
    for (int i = 1; i <= 100; ++i) {  // the exact arc, as Simulate computes it
      const double t = i * step;
      positions.push_back(std::abs(w) < 1e-9
                              ? Vec2(v * t, 0.0)
                              : (v / w) * Vec2(std::sin(w * t), 1.0 - std::cos(w * t)));
    }
    for (const double gap : {0.0, 0.2}) {
      const int from = static_cast<int>(rng.UniformInt(0, 20));
      int expected = 100;
      for (int i = from; i < 100 && expected == 100; ++i) {
        if (prediction.Within(positions[i], (i + 1) * step, 0.25, gap)) expected = i;
      }
      EXPECT_EQ(prediction.FirstWithin(positions.data(), 100, from, step, std::abs(v), 0.25, gap),
                expected)
          << "trial " << trial << " gap " << gap;
    }
  }
}

TEST(Prediction, WithoutTracksARolloutIsWhatItWas) {
  RolloutConfig rollout;
  const ClearanceFunction wall = [](const Vec2& p) { return std::max(0.0, 1.5 - p.x()); };
  const Prediction none({}, PredictionConfig{});
  for (const Twist2 command : {Twist2{0.8, 0.0}, Twist2{0.5, 1.0}, Twist2{0.0, 1.0}}) {
    const RolloutTrig trig{1.0, 0.0, std::cos(command.w_radps * rollout.step_s),
                           std::sin(command.w_radps * rollout.step_s)};
    const Rollout a = Simulate(Pose2{}, command, rollout, wall, trig);
    const Rollout b = Simulate(Pose2{}, command, rollout, wall, trig, &none);
    ASSERT_EQ(a.poses.size(), b.poses.size());
    for (std::size_t k = 0; k < a.poses.size(); ++k) EXPECT_EQ(a.poses[k].p_m, b.poses[k].p_m);
    EXPECT_EQ(a.min_clearance_m, b.min_clearance_m);
    EXPECT_EQ(a.distance_to_collision_m, b.distance_to_collision_m);
    EXPECT_TRUE(std::isinf(b.time_to_moving_contact_s));
  }
}

TEST(Prediction, TheDwaLeavesTheWayOfAWalkerComingTowardsIt) {
  // The robot at speed along +x; a walker 6 m ahead coming towards it along its line, 0.2 m to
  // the left (no growth or margin: the discs as they are).
  DwaConfig config;
  config.rollout.radius_m = 0.25;
  config.critics = {{"heading", 0.3, 0.1}, {"velocity", 0.2, 0.1}, {"time_to_collision", 0.5, 0.1}};
  DwaPlanner dwa(config);
  CriticContext context;
  context.guide_point_m = Vec2(10.0, 0.0);
  context.max_speed_mps = 1.0;
  const Prediction walker({TrackedObstacle{1, Vec2(6.0, 0.2), Vec2(-1.0, 0.0), 0.3}},
                          PredictionConfig{0.0, 0.0, 0.2, 5.0});
  const DwaResult blind = dwa.Plan(Pose2{}, Twist2{0.8, 0.0}, context, FreeSpace());
  const DwaResult seeing = dwa.Plan(Pose2{}, Twist2{0.8, 0.0}, context, FreeSpace(), 0.0, &walker);
  // Without the prediction it keeps straight on at speed; with it, the straight command meets
  // the walker and is dropped for one that meets no predicted disc within the 5 s.
  EXPECT_NEAR(blind.command.w_radps, 0.0, 1e-9);
  EXPECT_GE(blind.command.v_mps, 0.8);
  ASSERT_GE(seeing.chosen, 0);
  double straight_contact = 0.0;
  for (const Rollout& r : seeing.candidates) {
    if (r.command.w_radps == 0.0 && r.command.v_mps == blind.command.v_mps)
      straight_contact = r.time_to_moving_contact_s;
  }
  EXPECT_LT(straight_contact, 5.0);
  EXPECT_TRUE(std::isinf(seeing.candidates[seeing.chosen].time_to_moving_contact_s));
  EXPECT_GT(seeing.dropped.back().second, 0);
  EXPECT_EQ(seeing.dropped.back().first, "moving");
}

TEST(Prediction, TheRobotBrakesWhenContactIsUnavoidableAndSoonerThanItCouldStop) {
  // A walker 0.7 m ahead coming straight at the robot at 1.5 m/s: every command meets it within
  // half a second, sooner than the robot (0.8 m/s, 1 m/s^2) can stop.
  DwaConfig config;
  config.rollout.radius_m = 0.25;
  DwaPlanner dwa(config);
  CriticContext context;
  context.guide_point_m = Vec2(10.0, 0.0);
  context.max_speed_mps = 1.0;
  const Prediction walker({TrackedObstacle{1, Vec2(0.9, 0.0), Vec2(-1.5, 0.0), 0.3}}, PredictionConfig{});
  const DwaResult r = dwa.Plan(Pose2{}, Twist2{0.8, 0.0}, context, FreeSpace(), 0.0, &walker);
  EXPECT_TRUE(r.braking);
  EXPECT_LT(r.command.v_mps, 0.8);
}

TEST(TimeToCollisionCritic, SoonerConflictsCostMore) {
  TimeToCollisionCritic critic;
  Rollout never, late, soon;
  late.time_to_conflict_s = 3.0;
  soon.time_to_conflict_s = 0.5;
  const CriticContext context;
  EXPECT_EQ(*critic.Score(never, context), 0.0);
  EXPECT_NEAR(*critic.Score(late, context), 0.25, 1e-12);
  EXPECT_NEAR(*critic.Score(soon, context), 1.0 / 1.5, 1e-12);
}

}  // namespace
}  // namespace navbed::control
