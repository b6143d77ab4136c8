#include "control/dwa_planner.hpp"

#include <algorithm>
#include <cmath>
#include <array>
#include <limits>

#include "core/check.hpp"

namespace navbed::control {

std::vector<double> NormaliseCosts(const std::vector<double>& costs, const std::vector<bool>& alive,
                                   double min_span) {
  NAVBED_CHECK(costs.size() == alive.size() && min_span >= 0.0, costs.size(), alive.size(), min_span);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t k = 0; k < costs.size(); ++k) {
    if (!alive[k]) continue;
    lo = std::min(lo, costs[k]);
    hi = std::max(hi, costs[k]);
  }
  const double span = std::max(hi - lo, min_span);
  std::vector<double> out(costs.size(), std::numeric_limits<double>::infinity());
  for (std::size_t k = 0; k < costs.size(); ++k) {
    if (alive[k]) out[k] = span > 0.0 ? (costs[k] - lo) / span : 0.0;
  }
  return out;
}

DwaPlanner::DwaPlanner(DwaConfig config) : config_(std::move(config)) {}

DwaResult DwaPlanner::Plan(const Pose2& pose, const Twist2& current, const CriticContext& context,
                           const ClearanceFunction& clearance, double footprint_radius_m) {
  RolloutConfig rollout_config = config_.rollout;
  if (footprint_radius_m > 0.0) rollout_config.radius_m = footprint_radius_m;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const VelocityWindow window = ReachableWindow(config_.limits, current, config_.window.period_s);
  const std::vector<Twist2> samples = SampleWindow(window, config_.window);
  const Critic* critics[4] = {&heading_, &velocity_, &path_, &clearance_};
  const double weights[4] = {config_.weights.heading, config_.weights.velocity,
                             config_.weights.path, config_.weights.clearance};
  DwaResult result;
  result.dropped = {{"wheels", 0}, {"admissible", 0}, {"heading", 0}, {"velocity", 0}, {"path", 0},
                    {"clearance", 0}};
  std::vector<std::array<double, 4>>& costs = result.costs;
  std::vector<bool> alive;
  const double cos_yaw = std::cos(pose.yaw_rad), sin_yaw = std::sin(pose.yaw_rad);
  std::vector<double> step_w(static_cast<std::size_t>(config_.window.angular_samples),
                             std::numeric_limits<double>::quiet_NaN());
  std::vector<std::pair<double, double>> step_trig(step_w.size());
  for (const Twist2& sample : samples) {
    std::array<double, 4> cost{};
    if (!WheelFeasible(sample, current, config_.limits, config_.window.period_s)) {
      ++result.dropped[0].second;
      Rollout unreachable;  // not simulated: no poses
      unreachable.command = sample;
      result.candidates.push_back(std::move(unreachable));
      costs.push_back(cost);
      alive.push_back(false);
      continue;
    }
    // The samples repeat the same angular speeds on every linear row: one sincos per column.
    const std::size_t column = static_cast<std::size_t>(&sample - samples.data()) % step_trig.size();
    if (!(step_w[column] == sample.w_radps)) {
      step_w[column] = sample.w_radps;
      step_trig[column] = {std::cos(sample.w_radps * config_.rollout.step_s), std::sin(sample.w_radps * config_.rollout.step_s)};
    }
    const RolloutTrig trig{cos_yaw, sin_yaw, step_trig[column].first, step_trig[column].second};
    result.candidates.push_back(Simulate(pose, sample, rollout_config, clearance, trig));
    const Rollout& rollout = result.candidates.back();
    bool ok = Admissible(sample, rollout.distance_to_collision_m, config_.limits, config_.window.period_s);
    if (!ok) ++result.dropped[1].second;
    for (int c = 0; c < 4 && ok; ++c) {
      const std::optional<double> score = critics[c]->Score(rollout, context);
      if (!score) {
        ++result.dropped[static_cast<std::size_t>(c + 2)].second;
        ok = false;
      } else {
        cost[static_cast<std::size_t>(c)] = *score;
      }
    }
    costs.push_back(cost);
    alive.push_back(ok);
  }
  // Each critic normalised over the surviving candidates, then weighted.
  const double spans[4] = {config_.spans.heading_rad, config_.spans.velocity_mps, config_.spans.path_m,
                           config_.spans.clearance_m};
  result.totals.assign(samples.size(), 0.0);
  std::vector<double> column(samples.size());
  for (int c = 0; c < 4; ++c) {
    for (std::size_t k = 0; k < samples.size(); ++k) column[k] = costs[k][static_cast<std::size_t>(c)];
    const std::vector<double> normalised = NormaliseCosts(column, alive, spans[c]);
    for (std::size_t k = 0; k < samples.size(); ++k) {
      result.totals[k] = alive[k] ? result.totals[k] + weights[c] * normalised[k] : kInf;
    }
  }
  double best = kInf;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    if (result.totals[k] < best) {
      best = result.totals[k];
      result.chosen = static_cast<int>(k);
    }
  }
  if (result.chosen >= 0) {
    result.command = samples[static_cast<std::size_t>(result.chosen)];
    return result;
  }
  // Every candidate dropped: brake along the current arc (same curvature), never speeding up.
  result.braking = true;
  const double period = config_.window.period_s;
  const double v = current.v_mps;
  const double v_next = v > 0 ? std::max(0.0, v - config_.limits.max_brake_mps2 * period)
                              : std::min(0.0, v + config_.limits.max_brake_mps2 * period);
  double w_next;
  if (std::abs(v) > 1e-9) {
    w_next = current.w_radps * (v_next / v);
  } else {
    const double dw = config_.limits.max_yaw_accel_radps2 * period;
    w_next = current.w_radps > 0 ? std::max(0.0, current.w_radps - dw)
                                 : std::min(0.0, current.w_radps + dw);
  }
  result.command = Twist2{v_next, w_next};
  // The braking command keeps the current arc, so its rollout measures the distance left on it;
  // stoppable means braking from the current twist, starting now, ends before the obstacle.
  RolloutConfig body = rollout_config;
  if (config_.robot_radius_m > 0.0) body.radius_m = std::min(body.radius_m, config_.robot_radius_m);
  body.saturation_m = std::numeric_limits<double>::infinity();
  const Rollout braking = Simulate(pose, result.command, body, clearance);
  result.stoppable = Admissible(current, braking.distance_to_collision_m, config_.limits);
  return result;
}

}  // namespace navbed::control
