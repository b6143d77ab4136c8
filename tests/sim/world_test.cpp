#include "sim/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "core/angles.hpp"
#include "core/footprint.hpp"
#include "core/rng.hpp"
#include "map/distance_field.hpp"
#include "scenario/scenario_io.hpp"  // kMaxStepTravelRadii

namespace navbed::sim {
namespace {

constexpr double kHz = 240.0, kDt = 1.0 / kHz;

RobotSpec Robot(Pose2 start) {
  RobotSpec spec;
  spec.radius_m = 0.2;
  spec.geometry = DiffDriveGeometry{0.05, 0.3};
  spec.motors = WheelMotorConfig{20.0, 20.0, 0.0, 0.0};  // 1 m/s, 1 m/s^2 at r = 0.05 m
  spec.start = start;
  return spec;
}

// From rest with targets for 1 m/s, the speed ramps at exactly the limit and the position
// matches the integral of that piecewise-constant speed (computed here from the motor rule,
// not by the world) within 1 mm after 5 s; the heading does not drift.
TEST(World, StraightDriveFollowsTheKinematicIntegral) {
  const map::OccupancyGrid grid(20, 20, 1.0);
  World world(grid, WorldConfig{kHz, 0.5}, Robot(Pose2{Vec2(2.0, 10.0), 0.0}));
  world.CommandWheels(20.0, 20.0);
  double expected_x = 2.0;
  for (int step = 1; step <= 5 * 240; ++step) {
    world.Step();
    const double v = std::min(1.0, step * kDt * 1.0);
    expected_x += v * kDt;
    ASSERT_NEAR(world.robot_twist().v_mps, v, 1e-5) << step;
  }
  EXPECT_NEAR(world.robot_pose().p_m.x(), expected_x, 1e-3);
  EXPECT_NEAR(world.robot_pose().p_m.y(), 10.0, 1e-4);
  EXPECT_NEAR(world.robot_pose().yaw_rad, 0.0, 1e-4);
  EXPECT_TRUE(world.collisions().empty());
  // Free driving: odometry and ground truth agree (to Bullet's single precision).
  EXPECT_NEAR((world.odometry_pose().p_m - world.robot_pose().p_m).norm(), 0.0, 1e-3);
}

// An arc and a turn in place: the yaw matches the integral of the wheels' yaw rate within
// 1e-3 rad, and the position that of the unicycle model within 1 mm.
TEST(World, ArcsAndTurnsInPlaceFollowTheKinematics) {
  const map::OccupancyGrid grid(20, 20, 1.0);
  for (const auto& [left, right] : {std::pair{6.0, 10.0}, std::pair{-5.0, 5.0}}) {
    World world(grid, WorldConfig{kHz, 0.5}, Robot(Pose2{Vec2(10.0, 10.0), 0.3}));
    world.CommandWheels(left, right);
    WheelMotors reference(WheelMotorConfig{20.0, 20.0, 0.0, 0.0});
    reference.Command(0.0, left, right);
    Vec2 p(10.0, 10.0);
    double yaw = 0.3;
    for (int step = 1; step <= 3 * 240; ++step) {
      world.Step();
      reference.Step(step * kDt, kDt);
      const Twist2 twist = TwistFromWheels(DiffDriveGeometry{0.05, 0.3}, reference.left_radps(),
                                           reference.right_radps());
      p += twist.v_mps * kDt * Vec2(std::cos(yaw), std::sin(yaw));
      yaw += twist.w_radps * kDt;
    }
    EXPECT_NEAR(AngleDifference(world.robot_pose().yaw_rad, yaw), 0.0, 1e-3) << left;
    EXPECT_NEAR((world.robot_pose().p_m - p).norm(), 0.0, 1e-3) << left;
  }
}

// Driving into a wall at 0.5 m/s: a collision within two physics steps of geometric contact,
// penetration under 5 mm, the robot stops at the wall, and the robot is at fault.
TEST(World, DrivingIntoAWallIsRecordedAndStops) {
  map::OccupancyGrid grid(20, 20, 1.0);
  for (int j = 0; j < 20; ++j) grid.SetBlocked(Cell{10, j}, true);  // wall face at x = 10 m
  World world(grid, WorldConfig{kHz, 0.5}, Robot(Pose2{Vec2(8.0, 10.5), 0.0}));
  world.CommandWheels(10.0, 10.0);  // 0.5 m/s
  double contact_time = -1.0;
  for (int step = 1; step <= 10 * 240; ++step) {
    world.Step();
    if (contact_time < 0 && world.robot_pose().p_m.x() + 0.2 >= 10.0) contact_time = world.time_s();
    ASSERT_LT(world.robot_pose().p_m.x() + 0.2, 10.0 + 0.005) << "passed into the wall";
  }
  ASSERT_FALSE(world.collisions().empty());
  const CollisionEvent& event = world.collisions().front();
  // Within two physics steps of geometric contact (robot surface reaching x = 10 m).
  EXPECT_GE(event.time_s, contact_time - 1e-9);
  EXPECT_LE(event.time_s, contact_time + 2 * kDt + 1e-9);
  EXPECT_TRUE(event.static_obstacle);
  EXPECT_LT(event.penetration_m, 0.005);
  EXPECT_TRUE(event.robot_at_fault);
  EXPECT_GT(event.approach_speed_mps, 0.4);
  EXPECT_NEAR(world.robot_pose().p_m.x(), 9.8, 0.005);
  EXPECT_EQ(world.collisions().size(), 1u);  // one contact, held: one event
  // The wheels kept turning against the wall: odometry believes the robot went on.
  EXPECT_GT(world.odometry_pose().p_m.x(), 12.0);
  double turned = 0.0;  // the ramped wheel speed integrated step by step
  for (int step = 1; step <= 10 * 240; ++step) turned += std::min(10.0, 20.0 * step * kDt) * kDt;
  EXPECT_NEAR(world.wheel_angles_rad().first, turned, 1e-9);
}

// Tunnelling. A robot at the fastest speed scenario validation allows (it covers
// scenario::kMaxStepTravelRadii radii per physics step; here 0.1 m at 240 Hz, 24 m/s) drives
// from the middle of a one-cell-thick square ring (0.05 m cells) in 36 directions, 10 degrees
// apart, meeting the wall head-on, obliquely and at the corners, and keeps pushing for a
// second: every run records a collision and none ends beyond the ring. At three times that
// speed Bullet pushes the robot through in some directions, so the check can fail.
struct RingRun {
  bool collided = false;
  bool passed = false;  // the centre got beyond the ring's outer face
};

RingRun DriveThroughRing(double step_travel_m, double heading_rad) {
  map::OccupancyGrid grid(200, 200, 0.05);
  for (int i = 70; i <= 130; ++i) {
    for (const int j : {70, 130}) {
      grid.SetBlocked(Cell{i, j}, true);
      grid.SetBlocked(Cell{j, i}, true);
    }
  }
  const Vec2 centre(5.025, 5.025);  // of cell (100, 100); the ring is 30 cells out
  const double outer_half_m = 30.5 * 0.05;
  const double speed_mps = step_travel_m * kHz;
  RobotSpec spec = Robot(Pose2{centre, heading_rad});
  spec.motors = WheelMotorConfig{speed_mps / 0.05, 1e7, 0.0, 0.0};  // full speed in one step
  World world(grid, WorldConfig{kHz, 0.5}, spec);
  world.CommandWheels(speed_mps / 0.05, speed_mps / 0.05);
  RingRun run;
  for (int step = 0; step < 240; ++step) {
    world.Step();
    const Vec2 d = (world.robot_pose().p_m - centre).cwiseAbs();
    run.passed = run.passed || std::max(d.x(), d.y()) > outer_half_m;
    if (!world.collisions().empty()) run.collided = true;
  }
  return run;
}

// A footprint robot (the Jackal's 0.42 m x 0.33 m, Bullet's box) meets the wall with its
// front face, 0.21 m ahead of its centre, not with its circumscribed disc (0.267 m); turned by
// 90 degrees, with its side, 0.165 m; a pentagon (a convex hull, 1 mm margin) with its nose.
// Its clearance reads the face's distance (a lower bound within a cell diagonal and 1 cm).
TEST(World, AFootprintRobotMeetsTheWallWithItsOutline) {
  map::OccupancyGrid grid(40, 40, 0.5);
  for (int j = 0; j < 40; ++j) grid.SetBlocked(Cell{20, j}, true);  // wall face at x = 10 m
  const std::vector<Vec2> jackal{{-0.21, -0.165}, {0.21, -0.165}, {0.21, 0.165}, {-0.21, 0.165}};
  const std::vector<Vec2> pentagon{
      {0.3, 0.0}, {0.0, 0.2}, {-0.2, 0.15}, {-0.2, -0.15}, {0.0, -0.2}};
  const struct {
    std::vector<Vec2> footprint;
    double yaw, reach;  // reach: how far the outline extends towards +x
    double wheels;      // the wheel speed that drives +x
  } cases[] = {{jackal, 0.0, 0.21, 10.0},
               {jackal, 1.5707963267948966, 0.165, 0.0},
               {pentagon, 0.0, 0.3, 10.0}};
  for (const auto& c : cases) {
    RobotSpec spec = Robot(Pose2{Vec2(8.0, 10.0), c.yaw});
    spec.footprint_m = c.footprint;
    spec.radius_m = ConvexFootprint(c.footprint).circumscribed_m();
    World world(grid, WorldConfig{kHz, 0.5}, spec);
    if (c.wheels == 0.0) {  // turned: push it sideways by placing it nearer each step
      for (double x = 8.0; world.collisions().empty() && x < 10.0; x += 0.001) {
        world.SetRobotPose(Pose2{Vec2(x, 10.0), c.yaw});
        world.Step();
      }
    } else {
      world.CommandWheels(c.wheels, c.wheels);
      for (int step = 0; step < 10 * 240 && world.collisions().empty(); ++step) world.Step();
    }
    ASSERT_FALSE(world.collisions().empty()) << c.reach;
    EXPECT_NEAR(world.robot_pose().p_m.x() + c.reach, 10.0, 0.006) << c.reach;
  }
  RobotSpec spec = Robot(Pose2{Vec2(9.0, 10.0), 0.0});
  spec.footprint_m = jackal;
  spec.radius_m = ConvexFootprint(jackal).circumscribed_m();
  const World world(grid, WorldConfig{kHz, 0.5}, spec);
  const double face = 10.0 - (9.0 + 0.21);
  EXPECT_LE(world.robot_clearance_m(), face + 1e-9);
  EXPECT_GE(world.robot_clearance_m(), face - 0.5 * std::sqrt(2.0) * 0.5 - 0.01);
}

TEST(World, NoTunnellingThroughAThinWallAtTheFastestAllowedSpeed) {
  const double allowed_m = scenario::kMaxStepTravelRadii * 0.2;
  for (int k = 0; k < 36; ++k) {
    const double heading = k * 10.0 * kPi / 180.0;
    const RingRun run = DriveThroughRing(allowed_m, heading);
    EXPECT_TRUE(run.collided) << k * 10 << " deg";
    EXPECT_FALSE(run.passed) << k * 10 << " deg";
  }
  // Three times as fast, the robot ends beyond the wall in most directions (22 of 36 when
  // this was written; from six times on, some contacts are not even seen).
  int passed = 0;
  for (int k = 0; k < 36; ++k) passed += DriveThroughRing(3.0 * allowed_m, k * 10.0 * kPi / 180.0).passed;
  EXPECT_GT(passed, 0) << "three times the allowed speed should pass through somewhere";
}

// Wheel slip s: each wheel's ground speed is its turning speed times (1 - s u), u uniform, so
// driving straight at 1 m/s for 4 s covers on average (1 - s/2) of the 4 m less the ramp,
// while the encoders (odometry) see the full turning; with s = 0 nothing changes.
TEST(World, WheelSlipShortensTheGroundTravelButNotTheOdometry) {
  const map::OccupancyGrid grid(20, 20, 1.0);
  double turned_m = 0.0;  // the wheel rims' travel, from the motor ramp rule
  for (int step = 1; step <= 4 * 240; ++step) turned_m += std::min(1.0, step * kDt) * kDt;
  for (const double slip : {0.0, 0.4}) {
    RobotSpec spec = Robot(Pose2{Vec2(2.0, 10.0), 0.0});
    spec.wheel_slip = slip;
    spec.slip_rng = Rng(11);
    World world(grid, WorldConfig{kHz, 0.5}, spec);
    world.CommandWheels(20.0, 20.0);
    double ground_m = 0.0;
    Vec2 previous = world.robot_pose().p_m;
    for (int step = 1; step <= 4 * 240; ++step) {
      world.Step();
      ground_m += (world.robot_pose().p_m - previous).norm();
      previous = world.robot_pose().p_m;
    }
    // Mean of 1 - s u is 1 - s/2; over 960 steps its standard error is ~0.4 %.
    EXPECT_NEAR(ground_m / turned_m, 1.0 - slip / 2.0, 0.02) << slip;
    EXPECT_NEAR((world.odometry_pose().p_m - Vec2(2.0, 10.0)).norm(), turned_m, 1e-3) << slip;
  }
}

// A static mesh past Bullet's per-part limit (its quantized BVH keeps a triangle's index in 21
// bits: 2,097,152 triangles): a checkerboard of 204,800 single-cell boxes, 2.46 M triangles,
// goes in three parts. Driving into the last rows (the last part) is a collision at the
// surface, as anywhere else. (The bug this guards against is undefined behaviour: one part of
// 2.46 M triangles happened to work here, one of ~10 M crashed in tools/bench/large_map.)
TEST(World, MeshesBeyondOneBvhPartStillCollide) {
  map::OccupancyGrid grid(640, 640, 0.1);
  for (int j = 0; j < 600; ++j) {
    for (int i = j % 2; i < 640; i += 2) grid.SetBlocked(Cell{i, j}, true);
  }
  // Above free cell (320, 599): the nearest obstacles are the corners of its blocked
  // neighbours at (32.0, 60.0) and (32.1, 60.0), 0.05 m to either side, so the 0.2 m disc
  // touches them with its centre at y = 60 + sqrt(0.2^2 - 0.05^2).
  const double contact_y = 60.0 + std::sqrt(0.2 * 0.2 - 0.05 * 0.05);
  World world(grid, WorldConfig{kHz, 0.5}, Robot(Pose2{Vec2(32.05, 62.0), -kPi / 2}));
  world.CommandWheels(10.0, 10.0);  // 0.5 m/s towards the checkerboard's top
  for (int step = 0; step < 5 * 240; ++step) {
    world.Step();
    ASSERT_GT(world.robot_pose().p_m.y(), contact_y - 0.005) << "passed into the boxes";
  }
  ASSERT_FALSE(world.collisions().empty());
  EXPECT_TRUE(world.collisions().front().static_obstacle);
  EXPECT_NEAR(world.robot_pose().p_m.y(), contact_y, 0.005);
}

// Near a wall the clearance is the distance to it less the radius, exactly; far from every
// wall it is a lower bound within one cell diagonal.
TEST(World, ClearanceIsTheDistanceToTheNearestWallLessTheRadius) {
  map::OccupancyGrid grid(20, 20, 1.0);
  grid.SetBlocked(Cell{12, 10}, true);  // its face at x = 12 m
  const World near(grid, WorldConfig{kHz, 0.5}, Robot(Pose2{Vec2(11.3, 10.5), 0.0}));
  EXPECT_NEAR(near.robot_clearance_m(), 0.7 - 0.2, 1e-6);  // Bullet keeps poses in float
  const World far(grid, WorldConfig{kHz, 0.5}, Robot(Pose2{Vec2(10.0, 10.5), 0.0}));
  EXPECT_LE(far.robot_clearance_m(), 2.0 - 0.2 + 1e-9);
  EXPECT_GE(far.robot_clearance_m(), 2.0 - 0.2 - std::sqrt(2.0));
  EXPECT_GT(near.static_rectangles(), 0u);
}

// The clearance's static part is searched only when asked (robot_clearance_m) or when its bound
// does not tell: two worlds driven alike, one asked every step and one every sixtieth, take the
// same path to the bit, give the same clearance when both are asked, and the lazy one's bound never
// exceeds the eager one's clearance. Near obstacles a disc's clearance is the brute-force
// distance (no field) less its radius. Random clutter, a disc and the Jackal's box, a mover.
TEST(World, TheLazyClearanceIsTheEagerOneAndItsBoundHolds) {
  const std::vector<Vec2> jackal{{-0.21, -0.165}, {0.21, -0.165}, {0.21, 0.165}, {-0.21, 0.165}};
  int steps[2] = {0, 0}, near_steps = 0;
  for (int run = 0; run < 12; ++run) {
    const bool box = run % 2 == 1;
    Rng rng(static_cast<std::uint64_t>(run + 1));
    map::OccupancyGrid grid(80, 80, 0.05);  // 4 m x 4 m
    for (int k = 0; k < 120; ++k) {
      const Cell c{static_cast<int>(rng.Uniform(0.0, 80.0)),
                   static_cast<int>(rng.Uniform(0.0, 80.0))};
      if ((grid.CellCenter(c) - Vec2(2.0, 2.0)).norm() > 0.5) grid.SetBlocked(c, true);
    }
    RobotSpec spec = Robot(Pose2{Vec2(2.0, 2.0), rng.Uniform(-kPi, kPi)});
    if (box) {
      spec.footprint_m = jackal;
      spec.radius_m = ConvexFootprint(jackal).circumscribed_m();
    }
    World lazy(grid, WorldConfig{kHz, 0.5}, spec), eager(grid, WorldConfig{kHz, 0.5}, spec);
    const MovingBodySpec mover{false, 0.15, 0.5, LinearMotion(Vec2(0.5, 3.5), Vec2(0.4, -0.4)),
                               {},    {}};
    lazy.AddMovingBody(mover);
    eager.AddMovingBody(mover);
    for (int step = 1; step <= 10 * 240 && lazy.collisions().empty(); ++step) {
      if (step % 24 == 1) {  // a new command every tenth of a second, both worlds alike
        const double left = rng.Uniform(-20.0, 20.0), right = rng.Uniform(-20.0, 20.0);
        lazy.CommandWheels(left, right);
        eager.CommandWheels(left, right);
      }
      lazy.Step();
      eager.Step();
      ++steps[box];
      const Pose2 pose = lazy.robot_pose();
      ASSERT_EQ(pose.p_m, eager.robot_pose().p_m) << run << " " << step;
      ASSERT_EQ(pose.yaw_rad, eager.robot_pose().yaw_rad) << run << " " << step;
      const double exact = eager.robot_clearance_m();
      ASSERT_LE(lazy.robot_clearance_lower_bound_m(), exact) << run << " " << step;
      if (step % 60 == 0) {
        ASSERT_EQ(lazy.robot_clearance_m(), exact) << run << " " << step;
      }
      if (box || !grid.CellContaining(pose.p_m) || exact > 0.4) continue;
      const Vec2 mover_at = eager.moving_bodies()[0].position_m;
      const double brute =
          std::min(map::PointClearance(grid, pose.p_m, 2.0), (pose.p_m - mover_at).norm() - 0.15);
      ASSERT_NEAR(exact, brute - 0.2, 1e-12) << run << " " << step;
      ++near_steps;
    }
  }
  EXPECT_GT(steps[0], 5000);
  EXPECT_GT(steps[1], 5000);
  EXPECT_GT(near_steps, 1000);
}

// A long footprint turning on the spot: its centre stays, its tip sweeps towards a wall. The
// bound must fall with the turn (not only with the centre's travel) until the tip meets the wall.
TEST(World, TheClearanceBoundFallsWithATurningFootprint) {
  map::OccupancyGrid grid(40, 40, 0.05);
  for (int j = 0; j < 40; ++j) grid.SetBlocked(Cell{30, j}, true);  // a wall at x = 1.5 m
  RobotSpec spec = Robot(Pose2{Vec2(1.05, 1.0), kPi / 2});  // turned to 0, the tip would be in it
  spec.footprint_m = {{-0.5, -0.05}, {0.5, -0.05}, {0.5, 0.05}, {-0.5, 0.05}};
  spec.radius_m = ConvexFootprint(spec.footprint_m).circumscribed_m();
  World lazy(grid, WorldConfig{kHz, 0.5}, spec), eager(grid, WorldConfig{kHz, 0.5}, spec);
  lazy.CommandWheels(10.0, -10.0);  // turning clockwise: the tip towards the wall
  eager.CommandWheels(10.0, -10.0);
  int steps = 0;
  for (; steps < 2 * 240 && eager.collisions().empty(); ++steps) {
    lazy.Step();
    eager.Step();
    ASSERT_LE(lazy.robot_clearance_lower_bound_m(), eager.robot_clearance_m()) << steps;
  }
  EXPECT_FALSE(eager.collisions().empty());
  EXPECT_EQ(lazy.collisions().size(), eager.collisions().size());
  EXPECT_EQ(lazy.robot_pose().yaw_rad, eager.robot_pose().yaw_rad);
}

// The snapshot carries the robot, the moving bodies and the static rectangles as plain data.
TEST(World, SnapshotHoldsTheStateAsPlainData) {
  map::OccupancyGrid grid(10, 10, 0.5);
  grid.SetBlocked(Cell{2, 2}, true);
  grid.SetBlocked(Cell{3, 2}, true);
  World world(grid, WorldConfig{kHz, 0.5}, Robot(Pose2{Vec2(4.0, 4.0), 1.0}));
  world.AddMovingBody(MovingBodySpec{true, 0.2, 0.5, StillMotion(Vec2(1.0, 4.0)), {}, {}});
  world.AddMovingBody(MovingBodySpec{false, 0.2, 0.5, StillMotion(Vec2(4.0, 1.0)), 5.0, {}});
  const WorldSnapshot snapshot = world.Snapshot();
  EXPECT_EQ(snapshot.time_s, 0.0);
  EXPECT_NEAR(snapshot.robot_pose.yaw_rad, 1.0, 1e-6);
  EXPECT_EQ(snapshot.robot_radius_m, 0.2);
  ASSERT_EQ(snapshot.moving_bodies.size(), 2u);
  EXPECT_TRUE(snapshot.moving_bodies[0].box && snapshot.moving_bodies[0].present);
  EXPECT_FALSE(snapshot.moving_bodies[1].present);
  ASSERT_EQ(snapshot.static_rectangles->size(), 1u);  // the two cells merge
  EXPECT_EQ(snapshot.static_rectangles->front().area(), 2);
  EXPECT_FALSE(snapshot.last_scan.has_value());  // no scan taken yet
}

// The same commands give the same state bit for bit (robot and a moving body that crosses
// its way), with or without other worlds stepping in other threads at the same time.
TEST(World, DeterministicAcrossRunsAndThreads) {
  map::OccupancyGrid grid(30, 30, 0.5);
  for (int k = 5; k < 25; ++k) grid.SetBlocked(Cell{k, 15}, true);
  auto run = [&grid] {
    World world(grid, WorldConfig{kHz, 0.5}, Robot(Pose2{Vec2(3.0, 3.0), 0.7}));
    world.AddMovingBody(MovingBodySpec{false, 0.3, 0.5,
                                       WaypointMotion({Vec2(2.0, 5.0), Vec2(12.0, 5.0)}, 0.7,
                                                      WaypointMotion::Loop::kPingPong),
                                       {}, {}});
    for (int step = 0; step < 10 * 240; ++step) {
      if (step % 24 == 0) world.CommandWheels(10.0 + (step / 24) % 7, 12.0 - (step / 24) % 5);
      world.Step();
    }
    return world.StateHash();
  };
  const std::uint64_t alone = run();
  EXPECT_EQ(run(), alone);
  std::uint64_t in_threads[2] = {0, 0};
  std::thread a([&] { in_threads[0] = run(); }), b([&] { in_threads[1] = run(); });
  a.join();
  b.join();
  EXPECT_EQ(in_threads[0], alone);
  EXPECT_EQ(in_threads[1], alone);
}

}  // namespace
}  // namespace navbed::sim

namespace navbed::sim {
namespace {

// Waypoints are visited in order at the set speed; pingpong turns back at the end.
TEST(WaypointMotion, VisitsPointsInOrderAtTheSpeed) {
  const MotionContext free_space;
  WaypointMotion motion({Vec2(0, 0), Vec2(2, 0), Vec2(2, 1)}, 0.5, WaypointMotion::Loop::kPingPong);
  for (int step = 1; step <= 240 * 4; ++step) motion.Advance(kDt, free_space);  // the second point
  EXPECT_NEAR((motion.position_m() - Vec2(2, 0)).norm(), 0.0, 1e-9);
  for (int step = 1; step <= 240 * 2; ++step) motion.Advance(kDt, free_space);  // the third
  EXPECT_NEAR((motion.position_m() - Vec2(2, 1)).norm(), 0.0, 1e-9);
  motion.Advance(kDt, free_space);  // and back towards the second
  EXPECT_NEAR(motion.velocity_mps().y(), -0.5, 1e-9);
  WaypointMotion once({Vec2(0, 0), Vec2(1, 0)}, 1.0, WaypointMotion::Loop::kOnce);
  for (int step = 0; step < 480; ++step) once.Advance(kDt, free_space);
  EXPECT_EQ(once.position_m(), Vec2(1, 0));
  EXPECT_EQ(once.velocity_mps(), Vec2(0, 0));
}

// A moving obstacle that drives into a stopped robot: the collision names the body and the
// robot is not at fault.
TEST(World, MovingBodyHittingAStoppedRobotIsNotTheRobotsFault) {
  const map::OccupancyGrid grid(20, 20, 1.0);
  World world(grid, WorldConfig{kHz, 0.5}, Robot(Pose2{Vec2(10.0, 10.0), 0.0}));
  const int index = world.AddMovingBody(
      MovingBodySpec{false, 0.3, 0.5,
                     WaypointMotion({Vec2(6.0, 10.0), Vec2(14.0, 10.0)}, 0.5,
                                    WaypointMotion::Loop::kOnce),
                     {}, {}});
  for (int step = 0; step < 240 * 10 && world.collisions().empty(); ++step) world.Step();
  ASSERT_FALSE(world.collisions().empty());
  const CollisionEvent& event = world.collisions().front();
  EXPECT_FALSE(event.static_obstacle);
  EXPECT_EQ(event.other_index, index);
  EXPECT_FALSE(event.robot_at_fault);
  // Contact when the centres are 0.5 m apart: the body has moved 3.5 m at 0.5 m/s.
  EXPECT_NEAR(event.time_s, 7.0, 3 * kDt);
}

}  // namespace
}  // namespace navbed::sim

namespace navbed::sim {
namespace {

// Linear motion reflects at the border and at a static obstacle, keeping its speed.
TEST(LinearMotion, ReflectsAtTheBorderAndAtObstacles) {
  map::OccupancyGrid grid(10, 10, 1.0);
  for (int j = 0; j < 10; ++j) grid.SetBlocked(Cell{7, j}, true);  // a wall with face x = 7
  LinearMotion motion(Vec2(3.0, 5.0), Vec2(1.0, 0.0));
  const MotionContext context{&grid, 0.3};
  double max_x = 0.0, min_x = 10.0;
  for (int step = 0; step < 240 * 12; ++step) {
    motion.Advance(kDt, context);
    max_x = std::max(max_x, motion.position_m().x());
    min_x = std::min(min_x, motion.position_m().x());
    ASSERT_NEAR(motion.velocity_mps().norm(), 1.0, 1e-12);
  }
  EXPECT_LE(max_x, 7.0 - 0.3 + 1e-9);
  EXPECT_GT(max_x, 7.0 - 0.3 - 1.0 / 240 - 1e-9);  // it did reach the wall
  EXPECT_GE(min_x, 0.3 - 1e-9);
  EXPECT_LT(min_x, 0.3 + 1.0 / 240 + 1e-9);  // and the border
}

// A random walk stays inside its area, and the same stream gives the same walk.
TEST(RandomWalkMotion, StaysInsideItsAreaAndIsReproducible) {
  const map::OccupancyGrid grid(20, 20, 1.0);
  const MotionContext context{&grid, 0.3};
  RandomWalkMotion a(Vec2(10, 10), Vec2(8, 8), Vec2(12, 13), 0.8, 1.0, Rng::ForStream(5, "obstacle/0"));
  RandomWalkMotion b(Vec2(10, 10), Vec2(8, 8), Vec2(12, 13), 0.8, 1.0, Rng::ForStream(5, "obstacle/0"));
  for (int step = 0; step < 240 * 60; ++step) {
    a.Advance(kDt, context);
    b.Advance(kDt, context);
    const Vec2 p = a.position_m();
    ASSERT_TRUE(p.x() >= 8 - 1e-9 && p.x() <= 12 + 1e-9 && p.y() >= 8 - 1e-9 && p.y() <= 13 + 1e-9)
        << step << " " << p.transpose();
    ASSERT_EQ(a.position_m(), b.position_m());
  }
}

// `appear` obstacles: absent until their time, or until the robot comes within the distance.
TEST(World, AppearTriggersAtItsTimeOrDistance) {
  const map::OccupancyGrid grid(20, 20, 1.0);
  World world(grid, WorldConfig{kHz, 0.5}, Robot(Pose2{Vec2(2.0, 10.0), 0.0}));
  MovingBodySpec at_time{true, 0.5, 0.5, StillMotion(Vec2(5.0, 15.0)), 2.0, {}};
  MovingBodySpec near{false, 0.5, 0.5, StillMotion(Vec2(8.0, 10.0)), {}, 3.0};
  world.AddMovingBody(at_time);
  world.AddMovingBody(near);
  world.CommandWheels(10.0, 10.0);  // 0.5 m/s towards (8, 10)
  double appeared_at = -1.0, came_near_at = -1.0;
  for (int step = 1; step <= 240 * 12; ++step) {
    world.Step();
    const auto bodies = world.moving_bodies();
    if (appeared_at < 0 && bodies[0].present) appeared_at = world.time_s();
    if (came_near_at < 0 && bodies[1].present) {
      came_near_at = world.time_s();
      EXPECT_LE((world.robot_pose().p_m - Vec2(8.0, 10.0)).norm(), 3.0 + 0.5 / 240 + 1e-6);
    }
  }
  EXPECT_NEAR(appeared_at, 2.0, 1e-9);
  // 3 m short of it means x = 5 m: 0.125 m during the 0.5 s ramp, then 2.875 m at 0.5 m/s.
  EXPECT_NEAR(came_near_at, 0.5 + 2.875 / 0.5, 2.0 / 240);
}

}  // namespace
}  // namespace navbed::sim

namespace navbed::sim {
namespace {

// The contact-free path (WorldConfig::skip_contact_free_steps) against Bullet stepping every
// time: a robot weaving between a wall, a crossing body and a body that drives into it gives
// the same state to the bit after every step and the same collisions, and both paths ran.
TEST(World, ContactFreeStepsAreBulletsStepsToTheBit) {
  map::OccupancyGrid grid(40, 40, 0.25);
  for (int j = 0; j < 40; ++j) grid.SetBlocked(Cell{30, j}, true);  // wall face at x = 7.5 m
  struct Run {
    std::vector<std::uint64_t> hashes;
    std::vector<CollisionEvent> collisions;
    std::int64_t free_steps = 0;
  };
  const auto run = [&grid](bool skip) {
    // Forward at 0.5 m/s: the first body crosses the robot's line as it passes (t = 4 s), the
    // robot reaches the wall (t = 10.6 s), turns against it, then weaves back and forth.
    World world(grid, WorldConfig{kHz, 0.5, skip}, Robot(Pose2{Vec2(2.0, 5.0), 0.0}));
    world.AddMovingBody(MovingBodySpec{
        false,
        0.3,
        0.5,
        WaypointMotion({Vec2(4.0, 2.6), Vec2(4.0, 9.0)}, 0.6, WaypointMotion::Loop::kPingPong),
        {},
        {}});
    world.AddMovingBody(
        MovingBodySpec{true, 0.25, 0.5, LinearMotion(Vec2(6.5, 0.5), Vec2(0.0, 0.4)), {}, {}});
    Run out;
    for (int step = 0; step < 40 * 240; ++step) {
      const int t = step / 240;
      if (t < 12)
        world.CommandWheels(10.0, 10.0);
      else if (t < 16)
        world.CommandWheels(8.0, -8.0);
      else if (step % 24 == 0)
        world.CommandWheels(12.0 + (step / 24) % 9, 14.0 - (step / 24) % 7);
      world.Step();
      out.hashes.push_back(world.StateHash());
    }
    out.collisions = world.collisions();
    out.free_steps = world.contact_free_steps();
    return out;
  };
  const Run bullet = run(false), skipping = run(true);
  EXPECT_EQ(bullet.free_steps, 0);
  EXPECT_GT(skipping.free_steps, 240);                           // the open stretches
  EXPECT_LT(skipping.free_steps, std::int64_t{40 * 240 - 240});  // near the bodies, Bullet
  ASSERT_FALSE(bullet.collisions.empty());
  ASSERT_EQ(skipping.hashes.size(), bullet.hashes.size());
  for (std::size_t k = 0; k < bullet.hashes.size(); ++k) {
    ASSERT_EQ(skipping.hashes[k], bullet.hashes[k]) << "step " << k + 1;
  }
  ASSERT_EQ(skipping.collisions.size(), bullet.collisions.size());
  for (std::size_t k = 0; k < bullet.collisions.size(); ++k) {
    EXPECT_EQ(skipping.collisions[k].time_s, bullet.collisions[k].time_s);
    EXPECT_EQ(skipping.collisions[k].other_index, bullet.collisions[k].other_index);
    EXPECT_EQ(skipping.collisions[k].point_m, bullet.collisions[k].point_m);
    EXPECT_EQ(skipping.collisions[k].penetration_m, bullet.collisions[k].penetration_m);
  }
}

}  // namespace
}  // namespace navbed::sim
