// The lidar tracker against the ground truth on a recorded scene: pedestrians walking past a
// standing robot, scanned at 10 Hz with 1 cm of range noise; position and velocity errors of
// the confirmed tracks, identity switches, false tracks. (Measured: 134 of 136 walker-scans
// matched, 5.7 cm and 0.10 m/s mean errors, no switch, 2 false reports.)

#include "control/scan_tracker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "crowd/orca.hpp"
#include "sim/grid_lidar.hpp"
#include "sim/lidar.hpp"
#include "sim/world.hpp"

namespace navbed::control {
namespace {

TEST(ScanTracker, FollowsWalkersPastAStandingRobot) {
  const map::OccupancyGrid grid(120, 120, 0.1, Vec2(-6.0, -6.0));
  sim::RobotSpec robot;
  robot.radius_m = 0.3;
  sim::World world(grid, sim::WorldConfig{}, robot);
  std::vector<crowd::AgentSpec> agents(3);
  agents[0].route_m = {Vec2(-4.0, 2.0), Vec2(4.0, 2.0)};
  agents[1].route_m = {Vec2(3.0, -4.0), Vec2(3.0, 4.0)};
  agents[1].preferred_speed_mps = 0.7;
  agents[2].route_m = {Vec2(-2.0, -4.5), Vec2(2.0, -1.5)};
  agents[2].preferred_speed_mps = 1.2;
  world.SetCrowd(std::make_unique<crowd::Crowd>(agents, std::make_unique<crowd::OrcaModel>(),
                                                std::make_shared<const crowd::StaticObstacles>(grid)),
                 false);
  sim::LidarConfig lidar;
  lidar.beams = 360;
  lidar.max_range_m = 6.0;
  lidar.noise_std_m = 0.01;
  Rng noise(3);
  ScanTracker tracker;
  double position_error = 0.0, velocity_error = 0.0;
  int matched = 0, expected = 0, switches = 0, false_tracks = 0;
  std::map<int, int> last_id;  // agent -> its track's id
  for (int cycle = 0; cycle < 60; ++cycle) {
    for (int k = 0; k < 24; ++k) world.Step();
    const sim::LidarScan scan = world.ScanGrid(lidar, noise);
    tracker.Update(ScanView{scan.pose, &scan.angles_rad, &scan.ranges_m, scan.max_range_m}, grid,
                   world.time_s());
    if (world.time_s() < 1.0) continue;  // confirmation and the velocity's first estimates
    const std::vector<TrackedObstacle> tracks = tracker.tracks();
    for (std::size_t a = 0; a < agents.size(); ++a) {
      const crowd::Disc& truth = world.crowd()->agents()[a].disc;
      if (world.crowd()->agents()[a].arrived) continue;
      ++expected;
      for (std::size_t t = 0; t < tracks.size(); ++t) {
        if ((tracks[t].p_m - truth.p_m).norm() > 0.4) continue;
        ++matched;
        position_error += (tracks[t].p_m - truth.p_m).norm();
        velocity_error += (tracks[t].v_mps - truth.v_mps).norm();
        if (last_id.count(static_cast<int>(a)) && last_id[static_cast<int>(a)] != tracks[t].id) ++switches;
        last_id[static_cast<int>(a)] = tracks[t].id;
        break;
      }
    }
    // A track near no walker, arrived or not, is false.
    for (std::size_t t = 0; t < tracks.size(); ++t) {
      bool near = false;
      for (const crowd::AgentState& a : world.crowd()->agents())
        near = near || (tracks[t].p_m - a.disc.p_m).norm() <= 0.4;
      false_tracks += !near;
    }
  }
  std::printf("matched %d of %d, position error %.3f m, velocity error %.3f m/s, %d switches, %d false\n",
              matched, expected, position_error / matched, velocity_error / matched, switches,
              false_tracks);
  ASSERT_GT(matched, 0);
  EXPECT_GE(matched, expected * 9 / 10);
  EXPECT_LT(position_error / matched, 0.1);    // a third of the walker's radius
  EXPECT_LT(velocity_error / matched, 0.25);   // a quarter of its speed
  EXPECT_EQ(switches, 0);
  // A track near no walker (a cluster split by an occlusion, say): at most one report in 20.
  EXPECT_LE(false_tracks, matched / 20);
}

TEST(ScanTracker, TheKnownMapExplainsItsWalls) {
  map::OccupancyGrid grid(60, 60, 0.1);
  for (int i = 0; i < 60; ++i) grid.SetBlocked(Cell{i, 40}, true);  // a wall at y = 4
  sim::RobotSpec robot;
  robot.start = Pose2{Vec2(3.0, 2.0), 0.0};
  sim::World world(grid, sim::WorldConfig{}, robot);
  sim::LidarConfig lidar;
  Rng noise(1);
  ScanTracker tracker;
  for (int cycle = 0; cycle < 10; ++cycle) {
    const sim::LidarScan scan = world.ScanGrid(lidar, noise);
    tracker.Update(ScanView{scan.pose, &scan.angles_rad, &scan.ranges_m, scan.max_range_m}, grid,
                   0.1 * cycle);
  }
  EXPECT_TRUE(tracker.tracks().empty());
}

/// One scan of `truth` from `pose`: the grid lidar's rays, no noise.
ScanView ScanOf(const map::OccupancyGrid& truth, const Pose2& pose,
                const std::vector<double>& angles, std::vector<double>& ranges, double range_m) {
  ranges.clear();
  for (const double a : angles)
    ranges.push_back(sim::CastRay(truth, pose.p_m, pose.yaw_rad + a, range_m));
  return ScanView{pose, &angles, &ranges, range_m};
}

/// The scan, from a robot at rest at (4, 1.5), of a 0.25 m body walking from (2, 4) along +x at
/// 0.3 m/s, `t_s` after it set off (the body's disc rasterised onto `known`'s cells).
ScanView ScanOfSteadyWalker(const map::OccupancyGrid& known, double t_s,
                            const std::vector<double>& angles, std::vector<double>& ranges) {
  map::OccupancyGrid truth = known;
  const Vec2 body(2.0 + 0.3 * t_s, 4.0);
  for (int i = 0; i < known.width(); ++i)
    for (int j = 0; j < known.height(); ++j)
      if ((truth.CellCenter(Cell{i, j}) - body).norm() <= 0.25) truth.SetBlocked(Cell{i, j}, true);
  return ScanOf(truth, Pose2{Vec2(4.0, 1.5), 0.0}, angles, ranges, 6.0);
}

TEST(ScanTracker, AnObstacleTheMapLacksStandsWhileTheRobotDrivesPast) {
  // A 1 m box the known map lacks, passed by a robot driving at 0.8 m/s 1.5 m from it: its
  // visible faces change, its cluster's centroid drifts (the filter reads a velocity), yet it
  // has not moved: once it has kept within its radius for standing_s, it is reported standing.
  const map::OccupancyGrid known(100, 60, 0.1);
  map::OccupancyGrid truth = known;
  for (int i = 45; i < 55; ++i)
    for (int j = 35; j < 45; ++j) truth.SetBlocked(Cell{i, j}, true);  // x 4.5-5.5, y 3.5-4.5
  sim::LidarConfig lidar;
  const std::vector<double> angles = sim::BeamAngles(lidar);
  std::vector<double> ranges;
  ScanTracker tracker;
  double drift = 0.0;  // the largest speed reported while the box was young
  int standing_reports = 0;
  for (int cycle = 0; cycle <= 60; ++cycle) {
    const double t = 0.1 * cycle;
    tracker.Update(ScanOf(truth, Pose2{Vec2(2.5 + 0.8 * t, 2.0), 0.0}, angles, ranges, 6.0), known,
                   t);
    const std::vector<TrackedObstacle> tracks = tracker.tracks();
    ASSERT_LE(tracks.size(), 1u) << t;
    if (tracks.empty()) continue;
    EXPECT_LT((tracks[0].p_m - Vec2(5.0, 4.0)).norm(), 0.75) << t;  // on the box
    if (t < ScanTrackerConfig{}.standing_s) drift = std::max(drift, tracks[0].v_mps.norm());
    if (t >= ScanTrackerConfig{}.standing_s + 0.05) {
      EXPECT_EQ(tracks[0].v_mps, Vec2::Zero()) << t;
      ++standing_reports;
    }
  }
  EXPECT_GT(drift, 0.0);  // what the rule is for: the filter alone reads the box moving
  EXPECT_GT(standing_reports, 30);
}

TEST(ScanTracker, AWalkerIsNeverStanding) {
  // A 0.25 m body walking at 0.3 m/s past a robot at rest: it leaves its own disc every
  // 1.7 s, so it is never reported standing: its velocity stays the filter's.
  const map::OccupancyGrid known(100, 60, 0.1);
  sim::LidarConfig lidar;
  const std::vector<double> angles = sim::BeamAngles(lidar);
  std::vector<double> ranges;
  ScanTracker tracker;
  int reports = 0;
  for (int cycle = 0; cycle <= 80; ++cycle) {
    const double t = 0.1 * cycle;
    tracker.Update(ScanOfSteadyWalker(known, t, angles, ranges), known, t);
    for (const TrackedObstacle& track : tracker.tracks()) {
      ++reports;
      if (t > 1.0) {
        EXPECT_GT(track.v_mps.x(), 0.1) << t;  // moving on (a grid-rasterised body: a rough 0.3)
      }
    }
  }
  EXPECT_GT(reports, 60);
}

/// The steady-state velocity standard deviation of one axis of a constant-velocity Kalman
/// filter (white acceleration variance q, measurement sigma r, step dt), by iterating the
/// Riccati recursion: what the tracker's own filter must settle to.
double SteadyVelocityStd(double q, double r, double dt) {
  double p00 = 0.01, p01 = 0.0, p11 = 1.0;
  for (int k = 0; k < 2000; ++k) {
    // Predict: F P F' + Q.
    const double a = p00 + 2 * dt * p01 + dt * dt * p11 + q * dt * dt * dt * dt / 4;
    const double b = p01 + dt * p11 + q * dt * dt * dt / 2;
    const double c = p11 + q * dt * dt;
    // Correct with a position measurement.
    const double s = a + r * r;
    p00 = a - a * a / s;
    p01 = b - a * b / s;
    p11 = c - b * b / s;
  }
  return std::sqrt(p11);
}

TEST(ScanTracker, ASteadyWalkerEarnsASmallerVelocityUncertainty) {
  // A 0.25 m body walking at 0.3 m/s past a robot at rest for 8 s. Without covariance matching
  // the track's velocity sigma is the filter's steady state for its 2 m/s^2; with it, lower,
  // but not below the steady state for a quarter of that variance.
  const map::OccupancyGrid known(100, 60, 0.1);
  sim::LidarConfig lidar;
  const std::vector<double> angles = sim::BeamAngles(lidar);
  const auto final_std = [&](double rate) {
    ScanTrackerConfig config;
    config.noise_matching_rate = rate;
    ScanTracker tracker(config);
    std::vector<double> ranges;
    double std_mps = -1.0;
    for (int cycle = 0; cycle <= 80; ++cycle) {
      const double t = 0.1 * cycle;
      tracker.Update(ScanOfSteadyWalker(known, t, angles, ranges), known, t);
      const std::vector<TrackedObstacle> tracks = tracker.tracks();
      if (tracks.size() == 1) std_mps = tracks[0].velocity_std_mps;
    }
    return std_mps;
  };
  const ScanTrackerConfig d;
  const double q = d.accel_std_mps2 * d.accel_std_mps2;
  const double full = SteadyVelocityStd(q, d.measurement_std_m, 0.1);
  const double floor = SteadyVelocityStd(q * d.min_noise_scale, d.measurement_std_m, 0.1);
  EXPECT_NEAR(final_std(0.0), full, 1e-3);
  const double matched = final_std(d.noise_matching_rate);
  EXPECT_LT(matched, full - 0.02);
  EXPECT_GE(matched, floor - 1e-3);
}

TEST(ScanTracker, APartialScanHasNoSeam) {
  // A 270-degree scan with returns 0.2 m away on its first two and last two beams, behind the
  // robot on either side: 0.28 m apart across the blind sector, yet two bodies, not one.
  const map::OccupancyGrid grid(40, 40, 0.1, Vec2(-2.0, -2.0));
  sim::LidarConfig lidar;
  lidar.beams = 271;
  lidar.fov_rad = 1.5 * 3.14159265358979323846;
  const std::vector<double> angles = sim::BeamAngles(lidar);
  std::vector<double> ranges(angles.size(), lidar.max_range_m);
  for (std::size_t k : {std::size_t{0}, std::size_t{1}, angles.size() - 2, angles.size() - 1})
    ranges[k] = 0.2;
  const ScanTracker tracker;
  EXPECT_EQ(tracker.Detect(ScanView{Pose2{}, &angles, &ranges, lidar.max_range_m}, grid).size(),
            2u);
  // All round, the same two runs are one body seen across the seam.
  lidar.fov_rad = 2.0 * 3.14159265358979323846;
  lidar.beams = 360;
  const std::vector<double> round = sim::BeamAngles(lidar);
  std::vector<double> seam(round.size(), lidar.max_range_m);
  for (std::size_t k : {std::size_t{0}, std::size_t{1}, round.size() - 2, round.size() - 1})
    seam[k] = 0.5;
  EXPECT_EQ(tracker.Detect(ScanView{Pose2{}, &round, &seam, lidar.max_range_m}, grid).size(), 1u);
}

}  // namespace
}  // namespace navbed::control
