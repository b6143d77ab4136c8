#include "sim/lidar.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"
#include "map/distance_field.hpp"
#include "map/map_io.hpp"
#include "sim/world.hpp"

namespace navbed::sim {
namespace {

RobotSpec RobotAt(Pose2 start) {
  RobotSpec spec;
  spec.start = start;
  return spec;
}

// The grid and Bullet backends agree within 1 cm on at least 99% of beams over random free
// poses on a Moving AI map (Bullet is single precision, so grazing beams may differ more).
TEST(Lidar, GridAndBulletBackendsAgree) {
  const map::OccupancyGrid grid =
      map::LoadMovingAiMap(std::string(NAVBED_SOURCE_DIR) + "/assets/maps/movingai/den312d.map");
  Rng poses(9), noise_a(1), noise_b(1);
  LidarConfig config;  // no noise
  int beams = 0, agree = 0;
  for (int k = 0; k < 40; ++k) {
    Vec2 p;
    do {
      p = Vec2(poses.Uniform(0, grid.width()), poses.Uniform(0, grid.height()));
    } while (map::PointClearance(grid, p, 0.3) < 0.3);
    World world(grid, WorldConfig{}, RobotAt(Pose2{p, poses.Uniform(-3, 3)}));
    const LidarScan a = world.ScanGrid(config, noise_a), b = world.ScanBullet(config, noise_b);
    ASSERT_EQ(a.ranges_m.size(), b.ranges_m.size());
    for (std::size_t n = 0; n < a.ranges_m.size(); ++n) {
      ++beams;
      agree += std::abs(a.ranges_m[n] - b.ranges_m[n]) <= 0.01;
    }
  }
  EXPECT_GE(agree, 0.99 * beams) << agree << " of " << beams;
}

// Range noise has the configured standard deviation over 10,000 beams (within 3%), zero mean.
TEST(Lidar, NoiseHasTheConfiguredStandardDeviation) {
  map::OccupancyGrid grid(40, 40, 0.25);  // 10 m square, robot in the middle: all beams hit
  LidarConfig config;
  config.beams = 1000;
  config.max_range_m = 20.0;
  config.noise_std_m = 0.05;
  World world(grid, WorldConfig{}, RobotAt(Pose2{Vec2(5.0, 5.0), 0.0}));
  Rng rng = Rng::ForStream(3, "lidar");
  LidarConfig exact = config;
  exact.noise_std_m = 0.0;
  Rng unused(0);
  const LidarScan truth = world.ScanGrid(exact, unused);
  double sum = 0, sum_sq = 0;
  for (int scan = 0; scan < 10; ++scan) {
    const LidarScan noisy = world.ScanGrid(config, rng);
    for (std::size_t n = 0; n < noisy.ranges_m.size(); ++n) {
      const double error = noisy.ranges_m[n] - truth.ranges_m[n];
      sum += error;
      sum_sq += error * error;
    }
  }
  const double mean = sum / 10000, sd = std::sqrt(sum_sq / 10000 - mean * mean);
  EXPECT_NEAR(sd, 0.05, 0.05 * 0.03);
  EXPECT_NEAR(mean, 0.0, 5 * 0.05 / 100);
}

// The robot never sees itself: an empty map gives the walls' distances, not its own radius;
// a moving body in front is seen; dropouts read max range.
TEST(Lidar, SeesMovingBodiesButNeverTheRobot) {
  const map::OccupancyGrid grid(20, 20, 1.0);
  World world(grid, WorldConfig{}, RobotAt(Pose2{Vec2(10.0, 10.0), 0.0}));
  world.AddMovingBody(MovingBodySpec{false, 0.5, 0.5, StillMotion(Vec2(13.0, 10.0)), {}, {}});
  LidarConfig config;
  config.beams = 4;  // 0, 90, 180, 270 degrees relative to the heading... from -180
  config.max_range_m = 20.0;
  Rng rng(0);
  for (const LidarScan& scan : {world.ScanGrid(config, rng), world.ScanBullet(config, rng)}) {
    ASSERT_EQ(scan.angles_rad.size(), 4u);
    EXPECT_NEAR(scan.angles_rad[0], -kPi, 1e-12);
    EXPECT_NEAR(scan.ranges_m[0], 10.0, 1e-3);  // behind: the border wall at x = 0
    EXPECT_NEAR(scan.ranges_m[1], 10.0, 1e-3);  // right: y = 0
    EXPECT_NEAR(scan.ranges_m[2], 2.5, 1e-3);   // ahead: the body's surface at x = 12.5
    EXPECT_NEAR(scan.ranges_m[3], 10.0, 1e-3);  // left: y = 20
  }
  config.dropout_probability = 1.0;
  const LidarScan dropped = world.ScanGrid(config, rng);
  for (double range : dropped.ranges_m) EXPECT_EQ(range, 20.0);
  // The snapshot keeps the latest scan.
  const WorldSnapshot snapshot = world.Snapshot();
  ASSERT_TRUE(snapshot.last_scan.has_value());
  EXPECT_EQ(snapshot.last_scan->ranges_m, dropped.ranges_m);
}

// A blinded sector: beams within half its width of its centre (relative to the heading, and
// wrapping through +-pi) read max range; every other beam reads what it reads without it,
// noise included (the blind sector draws no random numbers).
TEST(Lidar, BlindSectorReadsMaxRangeAndLeavesTheRestAlone) {
  const map::OccupancyGrid grid(20, 20, 1.0);
  const World world(grid, WorldConfig{}, RobotAt(Pose2{Vec2(10.0, 10.0), 0.7}));
  LidarConfig config;
  config.beams = 72;  // 5 degrees apart, from -180
  config.noise_std_m = 0.05;
  LidarConfig blind = config;
  blind.blind_center_rad = 3.0;       // behind, a little to the left
  blind.blind_width_rad = kPi / 2.0;  // 90 degrees: 2.2146 .. 3.7854, i.e. through -pi
  Rng rng_a(5), rng_b(5);
  const LidarScan open = ScanGrid(config, grid, world.robot_pose(), 0.0, {}, {}, rng_a);
  const LidarScan blinded = ScanGrid(blind, grid, world.robot_pose(), 0.0, {}, {}, rng_b);
  int inside = 0;
  for (std::size_t b = 0; b < open.ranges_m.size(); ++b) {
    const double off = std::abs(AngleDifference(open.angles_rad[b], 3.0));
    if (off <= kPi / 4.0) {
      ++inside;
      EXPECT_EQ(blinded.ranges_m[b], config.max_range_m) << b;
    } else {
      EXPECT_EQ(blinded.ranges_m[b], open.ranges_m[b]) << b;
    }
  }
  EXPECT_EQ(inside, 18);  // 130..175 and -180..-145 degrees: no beam on an edge
}

// A world keeps the beams of the lidar config it was asked for last (sim::BeamPattern): asked
// for another field of view, then another beam count, each scan has that config's angles, and
// each range is the distance along heading + angle to the walls of a square room (the faces
// at 1 m and 19 m), from geometry.
TEST(Lidar, AWorldAskedForAnotherConfigScansWithThatConfigsBeams) {
  map::OccupancyGrid grid(20, 20, 1.0);
  for (int k = 0; k < 20; ++k) {
    for (const Cell c : {Cell{k, 0}, Cell{k, 19}, Cell{0, k}, Cell{19, k}})
      grid.SetBlocked(c, true);
  }
  World world(grid, WorldConfig{}, RobotAt(Pose2{Vec2(7.3, 11.1), 0.3}));
  const Pose2 pose = world.robot_pose();  // as Bullet holds it (single precision)
  LidarConfig wide;
  wide.beams = 90;
  wide.max_range_m = 30.0;
  LidarConfig narrow = wide;
  narrow.fov_rad = kPi / 2.0;
  LidarConfig fewer = narrow;
  fewer.beams = 13;
  Rng rng(1);
  for (const LidarConfig& config : {wide, narrow, fewer, wide}) {
    const LidarScan scan = world.ScanGrid(config, rng);
    ASSERT_EQ(scan.angles_rad, BeamAngles(config));
    ASSERT_EQ(scan.ranges_m.size(), static_cast<std::size_t>(config.beams));
    for (std::size_t b = 0; b < scan.ranges_m.size(); ++b) {
      const double a = pose.yaw_rad + scan.angles_rad[b];
      const double dx = std::cos(a), dy = std::sin(a);
      const double to_x = dx > 0 ? (19.0 - pose.p_m.x()) / dx : (1.0 - pose.p_m.x()) / dx;
      const double to_y = dy > 0 ? (19.0 - pose.p_m.y()) / dy : (1.0 - pose.p_m.y()) / dy;
      EXPECT_NEAR(scan.ranges_m[b], std::min(to_x, to_y), 1e-9) << config.beams << " " << b;
    }
  }
}

}  // namespace
}  // namespace navbed::sim
