#include "control/local_planner.hpp"

#include <algorithm>
#include <cmath>

namespace navbed::control {

Twist2 BrakingCommand(const Twist2& current, const RobotLimits& limits, double period_s) {
  const double v = current.v_mps;
  const double v_next = v > 0 ? std::max(0.0, v - limits.max_brake_mps2 * period_s)
                              : std::min(0.0, v + limits.max_brake_mps2 * period_s);
  if (std::abs(v) > 1e-9) return Twist2{v_next, current.w_radps * (v_next / v)};
  const double dw = limits.max_yaw_accel_radps2 * period_s;
  return Twist2{v_next, current.w_radps > 0 ? std::max(0.0, current.w_radps - dw)
                                            : std::min(0.0, current.w_radps + dw)};
}

bool CanStop(const Pose2& pose, const Twist2& current, const Twist2& braking,
             const RolloutConfig& rollout, double robot_radius_m, const RobotLimits& limits,
             const ClearanceFunction& clearance) {
  // The braking command keeps the current arc, so its rollout measures the distance left on
  // it; stoppable means braking from the current twist, starting now, ends before the obstacle.
  RolloutConfig body = rollout;
  if (robot_radius_m > 0.0) body.radius_m = std::min(body.radius_m, robot_radius_m);
  body.saturation_m = std::numeric_limits<double>::infinity();
  const Rollout arc = Simulate(pose, braking, body, clearance);
  return Admissible(current, arc.distance_to_collision_m, limits);
}

}  // namespace navbed::control
