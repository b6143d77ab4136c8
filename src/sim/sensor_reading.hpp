#pragma once
/// What a sensor read (sim/sensor.hpp): plain data, kept by the World as the last reading of
/// each sensor (WorldSnapshot::readings) and passed to the planner by the episode loop.

#include <optional>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "core/tracked_obstacle.hpp"
#include "sim/lidar.hpp"

namespace navbed::sim {

struct SensorReading {
  std::string sensor;  ///< the sensor's name ("lidar", ...)
  double time_s = 0.0;
  /// False when the reading was taken but lost on its way to the planner (a lost scan:
  /// lidar.scan_dropout_probability); the world still records it.
  bool delivered = true;
  std::optional<LidarScan> scan;    ///< a lidar's reading
  std::vector<TrackedObstacle> tracks;  ///< a tracker's reading (none registered yet)
};

}  // namespace navbed::sim
