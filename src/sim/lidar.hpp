#pragma once
/// A planar 2-D lidar: `beams` rays evenly over `fov_rad` centred on the robot's heading, at
/// `rate_hz`, with Gaussian range noise and dropouts drawn from the lidar's own seeded stream
/// (so adding noise changes nothing else in the episode). It sees the static grid and the
/// moving bodies, never the robot itself (the robot is not among the shapes it is given).
///
/// Backends: `grid` (exact ray marching plus analytic circles and boxes, sim/grid_lidar.hpp;
/// the default) and `bullet` (rays through the collision world, World::CastRayBullet, for
/// arbitrary shapes). Both take the same noise.

#include <vector>

#include "core/defaults.hpp"
#include "core/geometry.hpp"
#include "core/rng.hpp"
#include "map/occupancy_grid.hpp"
#include "sim/grid_lidar.hpp"

namespace navbed::sim {

struct LidarConfig {
  int beams = defaults::kLidarBeams;        ///< rays per scan, >= 1
  double fov_rad = defaults::kLidarFovRad;  ///< field of view, (0, 2 pi]; 2 pi: all around
  double min_range_m = 0.0;     ///< returns closer than this read as max range, >= 0
  double max_range_m = defaults::kLidarRangeM;  ///< > min_range
  double rate_hz = defaults::kLidarRateHz;      ///< scans per second, > 0
  double noise_std_m = 0.0;     ///< Gaussian range noise, >= 0
  double dropout_probability = 0.0;  ///< chance a beam returns max range, in [0, 1]
  /// A blinded sector: beams within blind_width_rad / 2 of blind_center_rad (relative to the
  /// heading) return max range; width 0 turns it off.
  double blind_center_rad = 0.0;
  double blind_width_rad = 0.0;
};

struct LidarScan {
  double time_s = 0.0;
  Pose2 pose;                       ///< sensor pose in the world frame when taken
  std::vector<double> angles_rad;   ///< beam angles relative to the heading
  std::vector<double> ranges_m;     ///< max_range_m when nothing was hit (or dropped out)
  double max_range_m = 0.0;
};

/// The beam angles of a config, relative to the heading: evenly spaced, the first at
/// -fov/2; a full circle does not repeat its first beam at +pi.
std::vector<double> BeamAngles(const LidarConfig& config);

/// A config's beams, made once: their angles (BeamAngles) and their unit vectors in the
/// sensor frame. A scan's world-frame directions are those turned by the heading (Rotated): a
/// sine and cosine per scan, not per beam. (Before 2026-12-25 each beam took the cosine and
/// sine of heading + angle; the directions differ in their last bits.)
struct BeamPattern {
  explicit BeamPattern(const LidarConfig& config);
  /// Whether this is `config`'s pattern (its beam count and field of view).
  bool Fits(const LidarConfig& config) const {
    return beams == config.beams && fov_rad == config.fov_rad;
  }
  int beams = 0;
  double fov_rad = 0.0;
  std::vector<double> angles_rad;
  std::vector<Vec2> units;
};

/// One scan with the grid backend: true ranges, then noise and dropouts from `rng`. `blocks`:
/// the grid's map::BlockGrid, to cross empty blocks in one step (CastRay), or null. `pattern`
/// must be config's (BeamPattern::Fits). `clear_m`: a lower bound of the distance from the pose
/// to the grid's nearest blocked cell, where every beam's walk may start (CastRayAlong).
LidarScan ScanGrid(const LidarConfig& config, const BeamPattern& pattern,
                   const map::OccupancyGrid& grid, const Pose2& pose, double time_s,
                   const std::vector<CircleShape>& circles, const std::vector<BoxShape>& boxes,
                   Rng& rng, const map::BlockGrid* blocks = nullptr, double clear_m = 0.0);
/// The same, the pattern made for this scan.
LidarScan ScanGrid(const LidarConfig& config, const map::OccupancyGrid& grid, const Pose2& pose,
                   double time_s, const std::vector<CircleShape>& circles,
                   const std::vector<BoxShape>& boxes, Rng& rng,
                   const map::BlockGrid* blocks = nullptr);

/// Applies the config's noise, dropout, blind sector and minimum range to the true ranges of
/// the beams at `angles_rad` (in place).
void ApplySensorModel(const LidarConfig& config, const std::vector<double>& angles_rad,
                      std::vector<double>& ranges_m, Rng& rng);

}  // namespace navbed::sim
