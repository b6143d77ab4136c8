#include "control/rpp_planner.hpp"

#include <algorithm>
#include <cmath>

#include "control/rolling_window.hpp"
#include "core/check.hpp"
#include "core/text.hpp"

namespace navbed::control {

RppPlanner::RppPlanner(LocalPlannerSettings settings, RppConfig config)
    : settings_(std::move(settings)), config_(config) {
  NAVBED_CHECK(config_.min_lookahead_m > 0.0 && config_.max_lookahead_m >= config_.min_lookahead_m,
               config_.min_lookahead_m, config_.max_lookahead_m);
}

Vec2 RppPlanner::Carrot(const std::vector<Vec2>& path_m, const Vec2& p_m, double lookahead_m) {
  NAVBED_CHECK(!path_m.empty());
  for (std::size_t k = 1; k < path_m.size(); ++k) {
    const Vec2& a = path_m[k - 1];
    const Vec2& b = path_m[k];
    if ((b - p_m).norm() < lookahead_m) continue;
    // |a + t (b - a) - p| = L, the root in [0, 1] (b is outside the circle).
    const Vec2 d = b - a, f = a - p_m;
    const double qa = d.squaredNorm(), qb = 2.0 * f.dot(d),
                 qc = f.squaredNorm() - lookahead_m * lookahead_m;
    if (qa < 1e-18) return b;
    const double t = (-qb + std::sqrt(std::max(0.0, qb * qb - 4.0 * qa * qc))) / (2.0 * qa);
    return a + std::clamp(t, 0.0, 1.0) * d;
  }
  return path_m.back();
}

double RppPlanner::RegulatedSpeed(double k, double clearance_m, double to_goal_m,
                                  double top_mps) const {
  double v = top_mps;
  const double radius =
      std::abs(k) > 1e-9 ? 1.0 / std::abs(k) : std::numeric_limits<double>::infinity();
  if (radius < config_.regulated_min_radius_m) v *= radius / config_.regulated_min_radius_m;
  if (clearance_m < config_.proximity_distance_m)
    v *= std::max(0.0, clearance_m) / config_.proximity_distance_m;
  v = std::max(v, std::min(config_.min_regulated_speed_mps, top_mps));
  if (to_goal_m < config_.approach_distance_m) {
    v = std::min(v, std::max(config_.min_approach_speed_mps,
                             top_mps * to_goal_m / config_.approach_distance_m));
  }
  return v;
}

Twist2 RppPlanner::PursuitCommand(const LocalPlanInput& input, double footprint_radius_m) const {
  const double dt = settings_.period_s;
  const RobotLimits limits = LimitsFor(input, settings_.limits, dt);
  // The carrot, in the robot frame.
  const std::vector<Vec2> path =
      input.path_m.empty() ? std::vector<Vec2>{input.guide_point_m} : input.path_m;
  const double v_now = input.twist.v_mps;
  const double lookahead = std::clamp(std::abs(v_now) * config_.lookahead_time_s,
                                      config_.min_lookahead_m, config_.max_lookahead_m);
  const Vec2 carrot = Carrot(path, input.pose.p_m, lookahead);
  const double c = std::cos(input.pose.yaw_rad), s = std::sin(input.pose.yaw_rad);
  const Vec2 world = carrot - input.pose.p_m;
  const double x = c * world.x() + s * world.y(), y = -s * world.x() + c * world.y();
  const double d2 = x * x + y * y;
  const double k = d2 > 1e-12 ? 2.0 * y / d2 : 0.0;

  // The speeds, within one period's acceleration of the current ones.
  const double v_lo = std::max(limits.min_speed_mps, v_now - limits.max_brake_mps2 * dt);
  const double v_hi = std::min(limits.max_speed_mps, v_now + limits.max_accel_mps2 * dt);
  const double w_step = limits.max_yaw_accel_radps2 * dt;
  Twist2 command;
  const double bearing = std::atan2(y, x);
  if (d2 > 1e-12 && std::abs(bearing) > config_.rotate_min_angle_rad) {
    const double w =
        std::copysign(std::min(config_.rotate_speed_radps, limits.max_yaw_rate_radps), bearing);
    command = Twist2{std::clamp(0.0, v_lo, v_hi),
                     std::clamp(w, input.twist.w_radps - w_step, input.twist.w_radps + w_step)};
  } else {
    const double surface = input.window->Clearance(input.pose.p_m) - footprint_radius_m;
    double v = std::clamp(
        RegulatedSpeed(k, surface, (input.goal_m - input.pose.p_m).norm(), limits.max_speed_mps),
        v_lo, v_hi);
    if (std::abs(v * k) > limits.max_yaw_rate_radps) v = limits.max_yaw_rate_radps / std::abs(k);
    command = Twist2{v, v * k};
  }
  // The wheels: scale v and w together (same arc) until both rims are within their speed.
  if (limits.wheel_base_m > 0.0 && std::isfinite(limits.max_wheel_speed_mps)) {
    const double rim =
        std::abs(command.v_mps) + std::abs(command.w_radps) * 0.5 * limits.wheel_base_m;
    if (rim > limits.max_wheel_speed_mps) {
      const double scale = limits.max_wheel_speed_mps / rim;
      command = Twist2{command.v_mps * scale, command.w_radps * scale};
    }
  }
  return command;
}

LocalPlan RppPlanner::Compute(const LocalPlanInput& input) {
  NAVBED_CHECK(input.window != nullptr);
  const RollingWindow& window = *input.window;
  const ClearanceFunction clearance = [&window](const Vec2& p) { return window.Clearance(p); };
  const RobotLimits& limits = settings_.limits;
  const double dt = settings_.period_s;
  RolloutConfig footprint = settings_.rollout;
  if (input.footprint_radius_m > 0.0) footprint.radius_m = input.footprint_radius_m;
  const Twist2 command = PursuitCommand(input, footprint.radius_m);

  // The arc ahead, with the footprint: one that touches within collision_time_s brakes instead.
  RolloutConfig ahead = footprint;
  ahead.horizon_s = std::max(config_.collision_time_s, dt);
  ahead.saturation_m = std::numeric_limits<double>::infinity();
  LocalPlan plan;
  // With tracks, the same arc continued over the prediction's horizon against each track's
  // predicted disc: a contact sooner than the robot could stop on it brakes as well.
  const Prediction prediction(input.obstacles, PredictionFor(input, settings_.prediction));
  plan.arcs.push_back(
      Simulate(input.pose, command, ahead, clearance, prediction.empty() ? nullptr : &prediction));
  const bool touches = std::isfinite(plan.arcs.back().distance_to_collision_m);
  const double stop_s = std::abs(command.v_mps) / limits.max_brake_mps2 + dt;
  const bool meets_mover =
      plan.arcs.back().time_to_moving_contact_s <= std::max(config_.collision_time_s, stop_s);
  if ((touches || meets_mover) && command.v_mps != 0.0) {
    plan.braking = true;
    plan.brake_reason =
        (touches ? "the arc to the carrot touches an obstacle within "
                 : "a predicted moving obstacle meets the arc to the carrot within ") +
        FormatNumber(touches ? config_.collision_time_s
                             : plan.arcs.back().time_to_moving_contact_s) +
        " s";
    plan.command = BrakingCommand(input.twist, limits, dt);
    plan.stoppable = CanStop(input.pose, input.twist, plan.command, footprint,
                             settings_.robot_radius_m, limits, clearance);
    plan.arc_costs.push_back(std::numeric_limits<double>::infinity());
    plan.rejected = {{touches ? "collision" : "moving", 1}};
    return plan;
  }
  plan.command = command;
  plan.chosen = 0;
  plan.arc_costs.push_back(0.0);
  plan.can_translate = command.v_mps != 0.0;
  return plan;
}

}  // namespace navbed::control
