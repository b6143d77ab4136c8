#pragma once
/// Tracks of moving bodies from lidar scans alone (`tracker.source: lidar`): the returns the
/// known map does not explain (farther than `explained_m` from its blocked cells) are clustered
/// along the scan (neighbouring beams within `cluster_gap_m`), each cluster a disc whose centre
/// lies behind the returns' centroid (a disc seen from one side shows its near half: the mean
/// depth of that half is pi/4 of the radius), associated greedily to the tracks' predictions
/// within `gate_m`, and filtered by a constant-velocity Kalman filter (white acceleration of
/// `accel_std_mps2`, position measurements of `measurement_std_m`). A cluster no track takes
/// starts a tentative track, confirmed after `confirm_hits` updates; a track is dropped after
/// `max_misses` scans without a cluster (a tentative one after its first miss). Each track's
/// process noise follows how it moves (covariance matching, down to a quarter of the variance:
/// a body walking steadily is predicted with the smaller velocity uncertainty it earns). A track
/// that has kept within its own radius of where it is now for the last `standing_s` is reported
/// standing (velocity zero): the filter's velocity for it is then the drift of a wide object's
/// centroid as the robot's view of it changes (an obstacle the map lacks, seen from a moving
/// robot, reads 0.1-0.2 m/s), not a motion. A body walking slower than its radius over
/// `standing_s` counts as standing too. Ids count up from 1 and are never reused. Deterministic; no
/// Bullet, no clock: it can run on a robot.

#include <Eigen/Core>
#include <deque>
#include <utility>
#include <vector>

#include "control/rolling_window.hpp"
#include "core/tracked_obstacle.hpp"
#include "map/occupancy_grid.hpp"

namespace navbed::control {

struct ScanTrackerConfig {
  double explained_m = 0.15;
  double cluster_gap_m = 0.3;
  int min_points = 2;
  double max_extent_m = 1.5;  ///< wider clusters are not bodies (a wall the map lacks)
  double min_radius_m = 0.1, max_radius_m = 0.6;
  double gate_m = 0.8;
  int confirm_hits = 3;
  int max_misses = 5;
  double accel_std_mps2 = 2.0;
  double measurement_std_m = 0.05;
  /// How long a track must keep within its radius to be standing, s (0: never standing).
  double standing_s = 2.0;
  /// Covariance matching of each track's process noise: the running means (this weight for
  /// the newest) of its innovations' square and of their predicted variance (the trace of S);
  /// after `noise_matching_after` updates, each update scales the track's white acceleration
  /// variance by their ratio, within [min_noise_scale, 1] of accel_std_mps2's. 0: off.
  double noise_matching_rate = 0.1;
  int noise_matching_after = 10;
  double min_noise_scale = 0.25;
};

class ScanTracker {
 public:
  explicit ScanTracker(ScanTrackerConfig config = {}) : config_(config) {}
  /// One scan taken at `t_s`; `known`: the map that explains the static returns.
  void Update(const ScanView& scan, const map::OccupancyGrid& known, double t_s);
  /// The confirmed tracks as of the last scan.
  std::vector<TrackedObstacle> tracks() const;

  /// A cluster's disc: centre and radius (exposed for tests).
  struct Detection {
    Vec2 centre_m = Vec2::Zero();
    double radius_m = 0.0;
  };
  std::vector<Detection> Detect(const ScanView& scan, const map::OccupancyGrid& known) const;

 private:
  struct Track {
    int id = 0;
    Eigen::Vector4d x;  ///< position, velocity
    Eigen::Matrix4d p;
    double radius_m = 0.0;
    int hits = 0, misses = 0;
    double born_t_s = 0.0;
    double innovation_sq = 0.0, expected_sq = 0.0;  ///< running means (covariance matching)
    double noise_scale = 1.0;                       ///< of the process noise
    std::deque<std::pair<double, Vec2>> recent;     ///< corrected positions within standing_s
  };
  /// One step of the covariance matching (ScanTrackerConfig::noise_matching_rate).
  void MatchNoise(Track& track, double innovation_sq, double expected_sq) const;
  /// Whether `track` kept within its radius of its position for the last standing_s.
  bool Standing(const Track& track) const;
  void Predict(Track& track, double dt_s) const;
  void Correct(Track& track, const Detection& d) const;

  ScanTrackerConfig config_;
  std::vector<Track> tracks_;
  int next_id_ = 1;
  double last_t_s_ = 0.0;
  bool started_ = false;
};

}  // namespace navbed::control
