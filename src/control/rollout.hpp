#pragma once
/// Rollouts of the unicycle model (Fox et al.): from a pose, a constant command (v, w) for a
/// horizon, with the robot's circular footprint checked at every step against a clearance
/// function (the rolling window's distance field, or any other). Pure; SI units.

#include <functional>
#include <limits>
#include <vector>

#include "core/geometry.hpp"

namespace navbed::control {

/// Distance from a point to the nearest obstacle, m (>= 0).
using ClearanceFunction = std::function<double(const Vec2&)>;

struct RolloutConfig {
  double horizon_s = 2.0;  ///< >= the braking time at top speed (checked by callers), > 0
  double step_s = 0.05;    ///< integration and footprint-check step, > 0
  double radius_m = 0.2;   ///< the footprint's radius
};

struct Rollout {
  Twist2 command;
  /// Start excluded, one per step until the horizon or the first pose whose footprint touches
  /// an obstacle (a colliding rollout is vetoed, so its rest is not simulated).
  std::vector<Pose2> poses;
  /// Arc length travelled before the footprint first touches an obstacle, m (infinity if it
  /// never does within the horizon). Used for Vd.
  double distance_to_collision_m = std::numeric_limits<double>::infinity();
  double min_clearance_m = std::numeric_limits<double>::infinity();  ///< footprint surface, m
};

/// Simulates `command` from `start` (exact arcs, not Euler steps).
Rollout Simulate(const Pose2& start, const Twist2& command, const RolloutConfig& config,
                 const ClearanceFunction& clearance);

}  // namespace navbed::control
