#include "sim/wheel_motors.hpp"

#include <algorithm>
#include <cmath>

#include "core/check.hpp"

namespace navbed::sim {

Twist2 TwistFromWheels(const DiffDriveGeometry& geometry, double left_radps, double right_radps) {
  const double r = geometry.wheel_radius_m;
  return Twist2{r * (right_radps + left_radps) / 2.0,
                r * (right_radps - left_radps) / geometry.wheel_base_m};
}

std::pair<double, double> WheelsFromTwist(const DiffDriveGeometry& geometry, const Twist2& twist) {
  const double half_track = 0.5 * geometry.wheel_base_m * twist.w_radps;
  return {(twist.v_mps - half_track) / geometry.wheel_radius_m,
          (twist.v_mps + half_track) / geometry.wheel_radius_m};
}

void WheelMotors::Command(double time_s, double left_radps, double right_radps) {
  NAVBED_CHECK(std::isfinite(left_radps) && std::isfinite(right_radps), left_radps, right_radps);
  NAVBED_CHECK(pending_.empty() || time_s + config_.latency_s >= pending_.back().due_s, time_s);
  pending_.push_back(Pending{time_s + config_.latency_s, left_radps, right_radps});
}

void WheelMotors::Step(double time_s, double dt_s) {
  // Commands whose latency has passed by the start of this step take effect in it. The
  // tolerance absorbs the rounding of sim times built as step * dt.
  const double step_start = time_s - dt_s;
  while (!pending_.empty() && pending_.front().due_s <= step_start + 1e-9 * std::max(1.0, time_s)) {
    target_left_ = pending_.front().left;
    target_right_ = pending_.front().right;
    pending_.pop_front();
  }
  if (config_.lag_s > 0.0) {
    const double blend = 1.0 - std::exp(-dt_s / config_.lag_s);
    lagged_left_ += (target_left_ - lagged_left_) * blend;
    lagged_right_ += (target_right_ - lagged_right_) * blend;
  } else {
    lagged_left_ = target_left_;
    lagged_right_ = target_right_;
  }
  const double max_change = config_.max_wheel_accel_radps2 * dt_s;
  const double limit = config_.max_wheel_speed_radps;
  auto ramp = [&](double speed, double target) {
    target = std::clamp(target, -limit, limit);
    return speed + std::clamp(target - speed, -max_change, max_change);
  };
  left_ = ramp(left_, lagged_left_);
  right_ = ramp(right_, lagged_right_);
}

}  // namespace navbed::sim
