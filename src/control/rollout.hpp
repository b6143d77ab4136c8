#pragma once
/// Rollouts of the unicycle model (Fox et al.): from a pose, a constant command (v, w) for a
/// horizon, with the robot's circular footprint checked at every step against a clearance
/// function (the rolling window's distance field, or any other). Pure; SI units.

#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include "control/prediction.hpp"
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
  /// after a query that reads `saturation_m + e`, the next `e` metres of arc need no query.
  /// Only min(min_clearance_m, saturation_m) is then exact; distance_to_collision_m always is.
  /// Infinity (the default) queries every step.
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
double FootprintSurface(const Pose2& pose, double cos_yaw, double sin_yaw, double at_centre,
                        const RolloutConfig& config, const ClearanceFunction& clearance,
                        double enough, double between_m = 0.0);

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

}  // namespace navbed::control
