#pragma once
/// The sensor interface: a sensor is read from the world at its own rate; the episode loop
/// schedules every sensor by rate_hz (it must divide the physics rate: validation checks the
/// scenario's rates) and hands each reading to the planner; the world keeps the last reading
/// of each (WorldSnapshot::readings). A sensor owns its noise streams, so adding one changes
/// nothing else in a run. One exists today, the lidar; a second (a ground-truth tracker of
/// moving bodies filling SensorReading::tracks, TruthTracker below) is one more class here and
/// one line where the episode builds its sensors (docs/extending.md, "A sensor").

#include <memory>
#include <string>
#include <string_view>

#include "core/rng.hpp"
#include "sim/lidar.hpp"
#include "sim/sensor_reading.hpp"
#include "sim/world.hpp"

namespace navbed::sim {

class Sensor {
 public:
  virtual ~Sensor() = default;
  virtual std::string_view name() const = 0;
  virtual double rate_hz() const = 0;
  /// Reads the world now and records the reading in it (World::RecordReading).
  virtual SensorReading Read(World& world) = 0;
};

/// The 2-D lidar (sim/lidar.hpp) with its backend, its beam-noise stream and its lost-scan
/// stream (one draw per scan whatever the probability, so the streams stay aligned).
class LidarSensor : public Sensor {
 public:
  enum class Backend { kGrid, kBullet };

  LidarSensor(LidarConfig config, Backend backend, double scan_dropout_probability,
              std::uint64_t seed);
  std::string_view name() const override { return "lidar"; }
  double rate_hz() const override { return config_.rate_hz; }
  SensorReading Read(World& world) override;

 private:
  LidarConfig config_;
  Backend backend_;
  double scan_dropout_probability_;
  Rng noise_;
  Rng scan_dropout_;
};

/// The ground-truth tracker: every present moving body (scripted or a pedestrian) as a track
/// with its exact position, velocity and radius (a box's circumscribed), id its body index.
/// For studying planning apart from perception: no noise, no misses, no draws.
class TruthTracker : public Sensor {
 public:
  explicit TruthTracker(double rate_hz) : rate_hz_(rate_hz) {}
  std::string_view name() const override { return "tracker"; }
  double rate_hz() const override { return rate_hz_; }
  SensorReading Read(World& world) override;

 private:
  double rate_hz_;
};

}  // namespace navbed::sim
