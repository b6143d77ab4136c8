#include "control/dynamic_window.hpp"

#include <algorithm>
#include <cmath>

#include "core/check.hpp"

namespace navbed::control {
namespace {

// [lo, hi] of a reachable range clamped into [limit_lo, limit_hi], never empty.
std::pair<double, double> Clamp(double lo, double hi, double limit_lo, double limit_hi) {
  lo = std::clamp(lo, limit_lo, limit_hi);
  hi = std::clamp(hi, limit_lo, limit_hi);
  return {std::min(lo, hi), std::max(lo, hi)};
}

}  // namespace

VelocityWindow ReachableWindow(const RobotLimits& limits, const Twist2& current, double period_s) {
  NAVBED_CHECK(period_s > 0.0, period_s);
  // Vs: braking may use the brake limit, speeding up the acceleration limit (paper eq. 3).
  const double v_down = (current.v_mps > 0 ? limits.max_brake_mps2 : limits.max_accel_mps2) * period_s;
  const double v_up = (current.v_mps < 0 ? limits.max_brake_mps2 : limits.max_accel_mps2) * period_s;
  const double dw = limits.max_yaw_accel_radps2 * period_s;
  const auto [v_min, v_max] = Clamp(current.v_mps - v_down, current.v_mps + v_up,
                                    limits.min_speed_mps, limits.max_speed_mps);
  const auto [w_min, w_max] = Clamp(current.w_radps - dw, current.w_radps + dw,
                                    -limits.max_yaw_rate_radps, limits.max_yaw_rate_radps);
  return VelocityWindow{v_min, v_max, w_min, w_max};
}

std::vector<Twist2> SampleWindow(const VelocityWindow& window, const DynamicWindowConfig& config) {
  NAVBED_CHECK(config.linear_samples >= 1 && config.angular_samples >= 1, config.linear_samples,
               config.angular_samples);
  auto at = [](double lo, double hi, int k, int n) {
    return n == 1 ? 0.5 * (lo + hi) : lo + (hi - lo) * k / (n - 1);
  };
  std::vector<Twist2> samples;
  samples.reserve(static_cast<std::size_t>(config.linear_samples) * config.angular_samples);
  for (int a = 0; a < config.linear_samples; ++a) {
    for (int b = 0; b < config.angular_samples; ++b) {
      samples.push_back(Twist2{at(window.v_min, window.v_max, a, config.linear_samples),
                               at(window.w_min, window.w_max, b, config.angular_samples)});
    }
  }
  return samples;
}

bool WheelFeasible(const Twist2& sample, const Twist2& current, const RobotLimits& limits,
                   double period_s) {
  if (limits.wheel_base_m <= 0.0) return true;
  constexpr double kSlack = 1e-9;
  const double half = 0.5 * limits.wheel_base_m;
  const double left = sample.v_mps - sample.w_radps * half, right = sample.v_mps + sample.w_radps * half;
  const double left_now = current.v_mps - current.w_radps * half;
  const double right_now = current.v_mps + current.w_radps * half;
  const double step = limits.max_wheel_accel_mps2 * period_s + kSlack;
  return std::abs(left) <= limits.max_wheel_speed_mps + kSlack &&
         std::abs(right) <= limits.max_wheel_speed_mps + kSlack &&
         std::abs(left - left_now) <= step && std::abs(right - right_now) <= step;
}

bool Admissible(const Twist2& command, double distance_m, const RobotLimits& limits,
                double reaction_s) {
  if (std::isinf(distance_m)) return true;
  const double v = std::abs(command.v_mps), w = std::abs(command.w_radps);
  // Braking along the arc: both speeds fall in proportion, so the stop takes the longer of the
  // two braking times, and the travel is the mean speed over it.
  const double stop_s = std::max(v / limits.max_brake_mps2, w / limits.max_yaw_accel_radps2);
  return v * (reaction_s + 0.5 * stop_s) <= std::max(distance_m, 0.0);
}

bool AdmissibleInTime(const Twist2& command, double time_to_collision_s, const RobotLimits& limits,
                      double reaction_s) {
  if (std::isinf(time_to_collision_s)) return true;
  const double stop_s = std::max(std::abs(command.v_mps) / limits.max_brake_mps2,
                                 std::abs(command.w_radps) / limits.max_yaw_accel_radps2);
  return reaction_s + 0.5 * stop_s <= std::max(time_to_collision_s, 0.0);
}

}  // namespace navbed::control
