#include "sim/sensor.hpp"

#include <cmath>

namespace navbed::sim {

LidarSensor::LidarSensor(LidarConfig config, Backend backend, double scan_dropout_probability,
                         std::uint64_t seed)
    : config_(config),
      backend_(backend),
      scan_dropout_probability_(scan_dropout_probability),
      noise_(Rng::ForStream(seed, "lidar")),
      scan_dropout_(Rng::ForStream(seed, "lidar/scan_dropout")) {}

SensorReading LidarSensor::Read(World& world) {
  SensorReading reading;
  reading.sensor = std::string(name());
  reading.time_s = world.time_s();
  reading.scan = backend_ == Backend::kBullet ? world.ScanBullet(config_, noise_)
                                              : world.ScanGrid(config_, noise_);
  reading.delivered = !(scan_dropout_.Uniform01() < scan_dropout_probability_);
  world.RecordReading(reading);
  return reading;
}

SensorReading TruthTracker::Read(World& world) {
  SensorReading reading;
  reading.sensor = std::string(name());
  reading.time_s = world.time_s();
  const std::vector<MovingBodyState> bodies = world.moving_bodies();
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    const MovingBodyState& b = bodies[k];
    if (!b.present) continue;
    const double radius = b.box ? b.radius_m * std::sqrt(2.0) : b.radius_m;
    reading.tracks.push_back(
        TrackedObstacle{static_cast<int>(k), b.position_m, b.velocity_mps, radius});
  }
  world.RecordReading(reading);
  return reading;
}

}  // namespace navbed::sim
