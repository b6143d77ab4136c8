#include "sim/lidar.hpp"

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"
#include "core/check.hpp"

namespace navbed::sim {

std::vector<double> BeamAngles(const LidarConfig& config) {
  std::vector<double> angles(static_cast<std::size_t>(config.beams));
  const bool full_circle = config.fov_rad >= 2 * kPi - 1e-12;
  const double step = config.beams == 1 ? 0.0
                      : full_circle    ? config.fov_rad / config.beams
                                       : config.fov_rad / (config.beams - 1);
  for (int b = 0; b < config.beams; ++b) {
    angles[static_cast<std::size_t>(b)] = config.beams == 1 ? 0.0 : -config.fov_rad / 2 + b * step;
  }
  return angles;
}

void ApplySensorModel(const LidarConfig& config, const std::vector<double>& angles_rad,
                      std::vector<double>& ranges_m, Rng& rng) {
  // A perfect lidar draws nothing: the draws could change no range (noise times 0, dropout
  // with probability 0), and the stream is this lidar's own, so skipping them changes nothing
  // else either. The blind sector below needs no draw.
  const bool perfect = config.noise_std_m == 0.0 && config.dropout_probability == 0.0;
  for (std::size_t b = 0; b < ranges_m.size(); ++b) {
    double& range = ranges_m[b];
    // Draw in a fixed order per beam whatever the settings, so turning one fault on does
    // not shift the random numbers another fault sees.
    const double noise = perfect ? 0.0 : rng.Normal(0.0, 1.0);
    const bool dropped = perfect ? false : rng.Uniform01() < config.dropout_probability;
    if (config.blind_width_rad > 0.0 &&
        std::abs(WrapToPi(angles_rad[b] - config.blind_center_rad)) <= 0.5 * config.blind_width_rad) {
      range = config.max_range_m;
    }
    if (range >= config.max_range_m) continue;  // nothing hit: no noise on "no return"
    range += config.noise_std_m * noise;
    if (dropped || range < config.min_range_m) range = config.max_range_m;
    range = std::clamp(range, 0.0, config.max_range_m);
  }
}

BeamPattern::BeamPattern(const LidarConfig& config)
    : beams(config.beams),
      fov_rad(config.fov_rad),
      angles_rad(BeamAngles(config)),
      units(UnitVectors(angles_rad)) {}

LidarScan ScanGrid(const LidarConfig& config, const BeamPattern& pattern,
                   const map::OccupancyGrid& grid, const Pose2& pose, double time_s,
                   const std::vector<CircleShape>& circles, const std::vector<BoxShape>& boxes,
                   Rng& rng, const map::BlockGrid* blocks, double clear_m) {
  NAVBED_CHECK(pattern.Fits(config), pattern.beams, config.beams);
  LidarScan scan;
  scan.time_s = time_s;
  scan.pose = pose;
  scan.max_range_m = config.max_range_m;
  scan.angles_rad = pattern.angles_rad;
  scan.ranges_m.reserve(scan.angles_rad.size());
  const double cos_yaw = std::cos(pose.yaw_rad), sin_yaw = std::sin(pose.yaw_rad);
  for (const Vec2& unit : pattern.units) {
    scan.ranges_m.push_back(CastRayAlong(grid, pose.p_m, Rotated(unit, cos_yaw, sin_yaw),
                                         config.max_range_m, circles, boxes, blocks, clear_m));
  }
  ApplySensorModel(config, scan.angles_rad, scan.ranges_m, rng);
  return scan;
}

LidarScan ScanGrid(const LidarConfig& config, const map::OccupancyGrid& grid, const Pose2& pose,
                   double time_s, const std::vector<CircleShape>& circles,
                   const std::vector<BoxShape>& boxes, Rng& rng, const map::BlockGrid* blocks) {
  return ScanGrid(config, BeamPattern(config), grid, pose, time_s, circles, boxes, rng, blocks);
}

}  // namespace navbed::sim
