#pragma once
/// Rollouts of the unicycle model (Fox et al.): from a pose, a constant command (v, w) for a
/// horizon, with the robot's circular footprint checked at every step against a clearance
/// function (the rolling window's distance field, or any other). Pure; SI units.

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include "control/prediction.hpp"
#include "core/check.hpp"
#include "core/footprint.hpp"
#include "core/geometry.hpp"

namespace navbed::control {

/// Distance from a point to the nearest obstacle, m (>= 0).
using ClearanceFunction = std::function<double(const Vec2&)>;

struct RolloutConfig {
  double horizon_s = 2.0;  ///< >= the braking time at top speed (checked by callers), > 0
  double step_s = 0.05;    ///< integration and footprint-check step, > 0
  /// The footprint's radius; with `polygon`, the radius of the disc around the polygon grown by
  /// its padding: the padding is radius_m - polygon->circumscribed_m() (>= 0), so everything
  /// that needs a disc (the window's reach, the planner's near test) reads a conservative one.
  double radius_m = 0.2;
  /// A convex footprint checked along its outline (ConvexFootprint::SurfaceLowerBound) instead
  /// of the disc, or null (shared by every copy of the config).
  std::shared_ptr<const ConvexFootprint> polygon = nullptr;
  /// Footprint clearances of at least this are all alike to the caller (its critic saturates
  /// there), m. The clearance is a distance, so it falls by at most the distance travelled:
  /// after a query that reads `floor + e`, the next `e` metres of arc need no query, the floor
  /// being this for a disc and, for a polygon, the smaller of this and the rollout's lowest
  /// clearance so far (nothing in those metres can lower either). Only min(min_clearance_m,
  /// saturation_m) is then exact. Infinity (the default) queries a disc at every step.
  double saturation_m = std::numeric_limits<double>::infinity();
};

struct Rollout {
  Twist2 command;
  /// Start excluded, one per step until the horizon or the first pose whose footprint touches
  /// an obstacle (a colliding rollout is vetoed, so its rest is not simulated).
  std::vector<Pose2> poses;
  /// Arc length travelled before the footprint first touches an obstacle, m (infinity if it
  /// never does within the horizon). Used for Vd.
  double distance_to_collision_m = std::numeric_limits<double>::infinity();
  /// The time of that, s (infinity if never): what a turning polygon's admissibility needs.
  double time_to_collision_s = std::numeric_limits<double>::infinity();
  double min_clearance_m = std::numeric_limits<double>::infinity();  ///< footprint surface, m
  /// With a prediction (the moving obstacles; the fields above are the static world's): the
  /// first time the footprint's disc touches a predicted disc, s; the first time the gap between
  /// them falls below the prediction's comfort distance, s. Infinity when never within the
  /// prediction's horizon, or without tracks. A moving contact does not end the rollout.
  double time_to_moving_contact_s = std::numeric_limits<double>::infinity();
  double time_to_conflict_s = std::numeric_limits<double>::infinity();
};

/// The footprint's surface clearance at `pose` under `config` (the disc, or the padded polygon,
/// whichever `config` has), given the centre's clearance `at_centre` and the clearance function
/// for the polygon's outline; values of at least `enough` may be returned as they are.
/// `between_m`: how far any point of a polygon footprint moves between two checked poses, halved
/// (a polygon's bound is lowered by it, so that the motion between the poses is covered too).
/// `clearance`: a ClearanceFunction or any callable double(const Vec2&).
template <typename Clearance>
double FootprintSurface(const Pose2& pose, double cos_yaw, double sin_yaw, double at_centre,
                        const RolloutConfig& config, const Clearance& clearance, double enough,
                        double between_m = 0.0) {
  // The disc around the footprint: all a disc needs, and for a polygon a lower bound too once
  // lowered, like the outline, by the motion between the checked poses.
  const double disc = at_centre - config.radius_m;
  if (!config.polygon) return disc;
  const double moving_disc = disc - between_m;
  if (moving_disc >= enough) return moving_disc;
  const double padding = config.radius_m - config.polygon->circumscribed_m() + between_m;
  return std::max(moving_disc, config.polygon->SurfaceLowerBound(pose.p_m, cos_yaw, sin_yaw,
                                                                 padding, clearance, enough));
}

/// Simulates `command` from `start` (exact arcs, not Euler steps); with `prediction`, as below.
Rollout Simulate(const Pose2& start, const Twist2& command, const RolloutConfig& config,
                 const ClearanceFunction& clearance, const Prediction* prediction = nullptr);

/// The trigonometry Simulate needs: cos and sin of the start heading and of the turn per step
/// (w * step_s). A caller rolling out many commands from one pose computes them once.
struct RolloutTrig {
  double cos_yaw = 1.0, sin_yaw = 0.0;
  double cos_step = 1.0, sin_step = 0.0;
};
/// As above with precomputed trigonometry (`trig` must match start.yaw_rad and command.w_radps
/// * config.step_s). With `prediction`, each pose at time t is also checked against the
/// predicted discs at t (the footprint as the disc of config.radius_m): the moving_* fields.
Rollout Simulate(const Pose2& start, const Twist2& command, const RolloutConfig& config,
                 const ClearanceFunction& clearance, const RolloutTrig& trig,
                 const Prediction* prediction = nullptr);

/// `rollout` as a new one, its poses' memory kept.
inline void ResetRollout(Rollout& rollout) {
  std::vector<Pose2> poses = std::move(rollout.poses);
  poses.clear();
  rollout = Rollout{};
  rollout.poses = std::move(poses);
}

namespace detail {
/// The moving obstacles along a rollout (rollout.cpp).
void Predict(const Prediction& prediction, const std::vector<Vec2>& centres, double step_s,
             double speed_mps, double radius_m, Rollout& rollout);
}  // namespace detail

namespace detail {
/// SimulateInto's first pass: the poses of `command`'s arc from `start`, one each `step_s`,
/// steps 1 to `steps` into `poses`, their positions to `total` (>= steps) steps into `centres`
/// and their headings' cosines and sines into `headings` (each if not null). The heading's
/// cosine and sine advance by a rotation of w * step each step (one sincos per rollout instead
/// of one per step); the position is the exact arc (or line) from the start.
inline void MakeArc(const Pose2& start, const Twist2& command, double step_s,
                    const RolloutTrig& trig, int steps, int total, std::vector<Pose2>& poses,
                    std::vector<Vec2>* centres, std::vector<Vec2>* headings) {
  const double v = command.v_mps, w = command.w_radps;
  const double c0 = trig.cos_yaw, s0 = trig.sin_yaw;
  const double cd = trig.cos_step, sd = trig.sin_step;
  const bool straight = std::abs(w) < 1e-9;
  double c = c0, s = s0;
  for (int k = 1; k <= total; ++k) {
    const double t = k * step_s;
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
    if (centres) centres->push_back(pose.p_m);
    if (k > steps) continue;  // beyond the rollout's own horizon: the moving obstacles only
    poses.push_back(pose);
    if (headings) headings->push_back(Vec2(c, s));
  }
}
}  // namespace detail

/// Simulate for any callable `clearance` (double(const Vec2&)) into `rollout`, which it resets
/// (keeping its poses' memory: a planner rolling out as many commands every cycle allocates
/// nothing once its rollouts have grown). The rolling window's own lookup is called directly,
/// where a ClearanceFunction would cost a type-erased call per query. The poses are made first,
/// in a loop without a call, and then queried: with the call in one loop with them, every
/// value of the arc was kept in memory across it (the paper family 1889x -> 2033x). The same
/// arithmetic as Simulate, so the same result to the bit.
template <typename Clearance>
void SimulateInto(const Pose2& start, const Twist2& command, const RolloutConfig& config,
                  const Clearance& clearance, const RolloutTrig& trig, const Prediction* prediction,
                  Rollout& rollout) {
  NAVBED_CHECK(config.horizon_s > 0.0 && config.step_s > 0.0, config.horizon_s, config.step_s);
  ResetRollout(rollout);
  rollout.command = command;
  const int steps = static_cast<int>(std::ceil(config.horizon_s / config.step_s - 1e-9));
  rollout.poses.reserve(static_cast<std::size_t>(steps));
  const double v = command.v_mps, w = command.w_radps;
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
  // A polygon's outline needs each pose's heading (touched only then, as the centres above).
  std::vector<Vec2>* headings = nullptr;
  if (config.polygon) {
    thread_local std::vector<Vec2> buffer;
    buffer.clear();
    headings = &buffer;
  }
  // First every pose, in a loop without a call (its values stay in registers), ...
  detail::MakeArc(start, command, config.step_s, trig, steps, std::max(steps, moving_steps),
                  rollout.poses, centres, headings);
  // ... then the footprint's clearance along them, up to the first contact.
  double skip_until_m = -1.0, min_clearance_m = rollout.min_clearance_m;
  for (int k = 1; k <= steps; ++k) {
    const double travelled = sweep_mps * (k * config.step_s);
    if (travelled < skip_until_m) continue;  // the last query guarantees the floor up to here
    const Pose2& pose = rollout.poses[static_cast<std::size_t>(k - 1)];
    // A footprint clearance at or above the lowest so far (or the saturation) changes nothing:
    // a polygon's outline is not refined past it, ...
    const double floor_m = std::min(enough, min_clearance_m);
    double surface = still_clearance - config.radius_m;
    if (!still) {
      const Vec2 heading = headings ? (*headings)[static_cast<std::size_t>(k - 1)]
                                    : Vec2(trig.cos_yaw, trig.sin_yaw);  // (a disc: unread)
      surface = FootprintSurface(pose, heading.x(), heading.y(), clearance(pose.p_m), config,
                                 clearance, floor_m, 0.5 * sweep_mps * config.step_s);
    }
    min_clearance_m = std::min(min_clearance_m, surface);
    // ... and as the clearance falls by at most the distance travelled, the poses before the
    // footprint can have come down to the floor need no query. (A disc's floor is the
    // saturation alone: the window's lookup is a bound that may step down by a little where a
    // pose crosses into another cell, so a floor at the lowest so far would change some of
    // its runs, for no measurable speed: 7 of 500 moving paper worlds, 0.7 % fewer queries.)
    const double new_floor_m = config.polygon ? std::min(enough, min_clearance_m) : enough;
    if (surface > new_floor_m) skip_until_m = travelled + (surface - new_floor_m);
    if (surface <= 0.0) {  // the rest of the rollout does not matter: it is dropped either way
      rollout.distance_to_collision_m = std::abs(v) * (k - 1) * config.step_s;
      rollout.time_to_collision_s = (k - 1) * config.step_s;
      rollout.poses.resize(static_cast<std::size_t>(k));
      if (moving) centres->resize(static_cast<std::size_t>(k));
      break;
    }
  }
  rollout.min_clearance_m = min_clearance_m;
  if (moving)
    detail::Predict(*prediction, *centres, config.step_s, std::abs(v), config.radius_m, rollout);
}

/// SimulateInto a new rollout.
template <typename Clearance>
Rollout SimulateWith(const Pose2& start, const Twist2& command, const RolloutConfig& config,
                     const Clearance& clearance, const RolloutTrig& trig,
                     const Prediction* prediction) {
  Rollout rollout;
  SimulateInto(start, command, config, clearance, trig, prediction, rollout);
  return rollout;
}

}  // namespace navbed::control
