#include "control/rollout.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include "core/check.hpp"

namespace navbed::control {

double FootprintSurface(const Pose2& pose, double cos_yaw, double sin_yaw, double at_centre,
                        const RolloutConfig& config, const ClearanceFunction& clearance,
                        double enough, double between_m) {
  // The disc around the footprint: a lower bound for the polygon too, and all a disc needs.
  const double disc = at_centre - config.radius_m;
  if (!config.polygon || disc >= enough) return disc;
  const double padding = config.radius_m - config.polygon->circumscribed_m() + between_m;
  return std::max(disc, config.polygon->SurfaceLowerBound(pose.p_m, cos_yaw, sin_yaw, padding,
                                                          clearance, enough));
}

namespace {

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

}  // namespace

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
  NAVBED_CHECK(config.horizon_s > 0.0 && config.step_s > 0.0, config.horizon_s, config.step_s);
  Rollout rollout;
  rollout.command = command;
  const int steps = static_cast<int>(std::ceil(config.horizon_s / config.step_s - 1e-9));
  rollout.poses.reserve(static_cast<std::size_t>(steps));
  const double v = command.v_mps, w = command.w_radps;
  // The heading's cosine and sine advance by a rotation of w * step each step (one sincos per
  // rollout instead of one per step); the position is the exact arc (or line) from the start.
  const double c0 = trig.cos_yaw, s0 = trig.sin_yaw;
  const double cd = trig.cos_step, sd = trig.sin_step;
  const bool straight = std::abs(w) < 1e-9;
  // Turning on the spot: a disc stays where it is, one query serves all steps.
  const bool still = v == 0.0 && !config.polygon;
  const double still_clearance = still ? clearance(start.p_m) : 0.0;
  // How fast the footprint's farthest point can move: a polygon turns its corners too.
  const double sweep_mps = std::abs(v) + (config.polygon ? config.radius_m * std::abs(w) : 0.0);
  const double enough = config.saturation_m;
  const bool moving = prediction != nullptr && !prediction->empty();
  // The moving obstacles are checked on along the same arc to the prediction's horizon.
  const int moving_steps =
      moving ? static_cast<int>(std::ceil(prediction->config().horizon_s / config.step_s - 1e-9))
             : 0;
  // The centres to check against them (every rollout of a cycle reuses the buffer; touched
  // only with tracks: a thread_local in a shared library, the Python module, costs a call).
  std::vector<Vec2>* centres = nullptr;
  if (moving) {
    thread_local std::vector<Vec2> buffer;
    buffer.clear();
    centres = &buffer;
  }
  double c = c0, s = s0;
  double skip_until_m = -1.0;
  for (int k = 1; k <= std::max(steps, moving_steps); ++k) {
    const double t = k * config.step_s;
    const double c_next = c * cd - s * sd;
    s = s * cd + c * sd;
    c = c_next;
    Pose2 pose;
    pose.yaw_rad = start.yaw_rad + w * t;
    if (straight) {
      pose.p_m = start.p_m + v * t * Vec2(c0, s0);
    } else {  // the exact arc of radius v / w
      pose.p_m = start.p_m + (v / w) * Vec2(s - s0, c0 - c);
    }
    const double travelled = sweep_mps * t;
    if (moving) centres->push_back(pose.p_m);
    if (k > steps) continue;         // beyond the rollout's own horizon: the moving obstacles only
    if (travelled < skip_until_m) {  // the last query guarantees saturation up to here
      rollout.poses.push_back(pose);
      continue;
    }
    const double surface =
        still ? still_clearance - config.radius_m
              : FootprintSurface(pose, c, s, clearance(pose.p_m), config, clearance, enough,
                                 0.5 * sweep_mps * config.step_s);
    if (surface > config.saturation_m) skip_until_m = travelled + (surface - config.saturation_m);
    rollout.min_clearance_m = std::min(rollout.min_clearance_m, surface);
    rollout.poses.push_back(pose);
    if (surface <= 0.0) {  // the rest of the rollout does not matter: it is dropped either way
      rollout.distance_to_collision_m = std::abs(v) * (k - 1) * config.step_s;
      rollout.time_to_collision_s = (k - 1) * config.step_s;
      break;
    }
  }
  if (moving) Predict(*prediction, *centres, config.step_s, std::abs(v), config.radius_m, rollout);
  return rollout;
}

}  // namespace navbed::control
