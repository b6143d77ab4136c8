#include "control/rollout.hpp"

#include <cmath>

#include "core/check.hpp"

namespace navbed::control {

Rollout Simulate(const Pose2& start, const Twist2& command, const RolloutConfig& config,
                 const ClearanceFunction& clearance) {
  NAVBED_CHECK(config.horizon_s > 0.0 && config.step_s > 0.0, config.horizon_s, config.step_s);
  Rollout rollout;
  rollout.command = command;
  const int steps = static_cast<int>(std::ceil(config.horizon_s / config.step_s - 1e-9));
  rollout.poses.reserve(static_cast<std::size_t>(steps));
  const double v = command.v_mps, w = command.w_radps;
  for (int k = 1; k <= steps; ++k) {
    const double t = k * config.step_s;
    Pose2 pose;
    pose.yaw_rad = start.yaw_rad + w * t;
    if (std::abs(w) < 1e-9) {
      pose.p_m = start.p_m + v * t * Vec2(std::cos(start.yaw_rad), std::sin(start.yaw_rad));
    } else {  // the exact arc of radius v / w
      pose.p_m = start.p_m + (v / w) * Vec2(std::sin(pose.yaw_rad) - std::sin(start.yaw_rad),
                                            std::cos(start.yaw_rad) - std::cos(pose.yaw_rad));
    }
    const double surface = clearance(pose.p_m) - config.radius_m;
    rollout.min_clearance_m = std::min(rollout.min_clearance_m, surface);
    if (surface <= 0.0 && std::isinf(rollout.distance_to_collision_m)) {
      rollout.distance_to_collision_m = std::abs(v) * (k - 1) * config.step_s;
    }
    rollout.poses.push_back(pose);
  }
  return rollout;
}

}  // namespace navbed::control
