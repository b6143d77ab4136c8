// The sensor interface: a LidarSensor reads what World::ScanGrid reads with the same stream
// (Rng::ForStream(seed, "lidar")), records its reading in the world's snapshot (the last per
// sensor), loses scans at its scan_dropout_probability on its own stream, and reports its rate.

#include "sim/sensor.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace navbed::sim {
namespace {

TEST(LidarSensor, ReadsWhatTheWorldScansAndRecordsIt) {
  const map::OccupancyGrid grid(20, 20, 1.0);
  RobotSpec robot;
  robot.start = Pose2{Vec2(10.0, 10.0), 0.3};
  World a(grid, WorldConfig{}, robot), b(grid, WorldConfig{}, robot);
  LidarConfig config;
  config.beams = 90;
  config.noise_std_m = 0.02;
  config.rate_hz = 20.0;
  LidarSensor sensor(config, LidarSensor::Backend::kGrid, 0.0, 7);
  EXPECT_EQ(sensor.name(), "lidar");
  EXPECT_EQ(sensor.rate_hz(), 20.0);
  Rng noise = Rng::ForStream(7, "lidar");
  for (int k = 0; k < 3; ++k) {
    const SensorReading reading = sensor.Read(a);
    const LidarScan direct = b.ScanGrid(config, noise);
    ASSERT_TRUE(reading.scan.has_value());
    EXPECT_TRUE(reading.delivered);
    EXPECT_EQ(reading.scan->ranges_m, direct.ranges_m);
    a.Step(), b.Step();
  }
  const WorldSnapshot snapshot = a.Snapshot();
  ASSERT_EQ(snapshot.readings.size(), 1u);  // one sensor: its last reading only
  EXPECT_EQ(snapshot.readings[0].sensor, "lidar");
  EXPECT_EQ(snapshot.readings[0].scan->ranges_m, snapshot.last_scan->ranges_m);
}

// Lost scans: about the configured share over 2000 reads (binomial sd 1.1 %), the same ones
// for the same seed, none at 0 and all at 1.
TEST(LidarSensor, LosesScansAtItsRateOnItsOwnStream) {
  const map::OccupancyGrid grid(10, 10, 1.0);
  RobotSpec robot;
  robot.start = Pose2{Vec2(5.0, 5.0), 0.0};
  World world(grid, WorldConfig{}, robot);
  LidarConfig config;
  config.beams = 8;
  const auto lost = [&](double probability, std::uint64_t seed) {
    LidarSensor sensor(config, LidarSensor::Backend::kGrid, probability, seed);
    std::vector<bool> out;
    for (int k = 0; k < 2000; ++k) out.push_back(!sensor.Read(world).delivered);
    return out;
  };
  const std::vector<bool> quarter = lost(0.25, 3);
  EXPECT_NEAR(static_cast<double>(std::count(quarter.begin(), quarter.end(), true)) / 2000.0, 0.25, 0.035);
  EXPECT_EQ(quarter, lost(0.25, 3));
  const std::vector<bool> none = lost(0.0, 3), all = lost(1.0, 3);
  EXPECT_EQ(std::count(none.begin(), none.end(), true), 0);
  EXPECT_EQ(std::count(all.begin(), all.end(), true), 2000);
}

}  // namespace
}  // namespace navbed::sim
