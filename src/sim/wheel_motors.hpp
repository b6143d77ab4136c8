#pragma once
/// The two wheel motors of a differential-drive robot, and its kinematics.
///
/// The controller sets wheel-speed targets; every physics step the motors move each wheel's
/// speed towards its target by at most max_wheel_accel * dt, and saturate at
/// max_wheel_speed. Optionally a command reaches the motors only after `latency_s`, and the
/// target passes a first-order lag of time constant `lag_s` first. These are the robot's real
/// limits, kept apart from the limits the planner assumes, so a user can study the mismatch.
/// Pure (no Bullet), deterministic, sim time only.

#include <deque>

#include "core/geometry.hpp"

namespace navbed::sim {

struct DiffDriveGeometry {
  double wheel_radius_m = 0.05;  ///< > 0
  double wheel_base_m = 0.3;     ///< distance between the wheels' contact points, > 0
};

/// Body twist from wheel speeds: v = r (wR + wL) / 2, w = r (wR - wL) / L.
Twist2 TwistFromWheels(const DiffDriveGeometry& geometry, double left_radps, double right_radps);
/// The wheel speeds that produce `twist` (left, right), rad/s.
std::pair<double, double> WheelsFromTwist(const DiffDriveGeometry& geometry, const Twist2& twist);

struct WheelMotorConfig {
  double max_wheel_speed_radps = 20.0;   ///< saturation, > 0 (1 m/s at r = 0.05 m)
  double max_wheel_accel_radps2 = 20.0;  ///< ramp limit per wheel, > 0 (1 m/s^2 at r = 0.05 m)
  double latency_s = 0.0;                ///< command delay, >= 0; 0 = off
  double lag_s = 0.0;                    ///< first-order lag time constant, >= 0; 0 = off
};

class WheelMotors {
 public:
  explicit WheelMotors(const WheelMotorConfig& config) : config_(config) {}

  /// A new pair of targets, issued at sim time `time_s` (non-decreasing across calls).
  void Command(double time_s, double left_radps, double right_radps);
  /// Advances the motors by one physics step ending at `time_s`.
  void Step(double time_s, double dt_s);

  double left_radps() const { return left_; }
  double right_radps() const { return right_; }

 private:
  struct Pending {
    double due_s;
    double left, right;
  };
  WheelMotorConfig config_;
  std::deque<Pending> pending_;  // commands still inside the latency
  double target_left_ = 0.0, target_right_ = 0.0;  // after latency, before lag
  double lagged_left_ = 0.0, lagged_right_ = 0.0;  // after lag
  double left_ = 0.0, right_ = 0.0;                // the wheels' speeds
};

}  // namespace navbed::sim
