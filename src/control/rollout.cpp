#include "control/rollout.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include "core/check.hpp"

namespace navbed::control {

namespace detail {

/// The moving obstacles along a rollout: `centres[i]` is its footprint's centre (i + 1) steps
/// ahead. The first conflict (within the comfort gap of a predicted disc) and the first contact
/// (touching one), which cannot come before it.
void Predict(const Prediction& prediction, const std::vector<Vec2>& centres, double step_s,
             double speed_mps, double radius_m, Rollout& rollout) {
  const int n = static_cast<int>(centres.size());
  const int conflict = prediction.FirstWithin(centres.data(), n, 0, step_s, speed_mps, radius_m,
                                              prediction.config().comfort_m);
  if (conflict == n) return;
  rollout.time_to_conflict_s = (conflict + 1) * step_s;
  const int contact =
      prediction.FirstWithin(centres.data(), n, conflict, step_s, speed_mps, radius_m, 0.0);
  if (contact < n) rollout.time_to_moving_contact_s = (contact + 1) * step_s;
}

}  // namespace detail

Rollout Simulate(const Pose2& start, const Twist2& command, const RolloutConfig& config,
                 const ClearanceFunction& clearance, const Prediction* prediction) {
  return Simulate(start, command, config, clearance,
                  RolloutTrig{std::cos(start.yaw_rad), std::sin(start.yaw_rad),
                              std::cos(command.w_radps * config.step_s),
                              std::sin(command.w_radps * config.step_s)},
                  prediction);
}

Rollout Simulate(const Pose2& start, const Twist2& command, const RolloutConfig& config,
                 const ClearanceFunction& clearance, const RolloutTrig& trig,
                 const Prediction* prediction) {
  return SimulateWith(start, command, config, clearance, trig, prediction);
}

}  // namespace navbed::control
