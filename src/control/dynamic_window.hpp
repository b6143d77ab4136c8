#pragma once
/// The Dynamic Window (Fox, Burgard and Thrun 1997; the paper's section 3.2.1): the velocity
/// commands (v, w) a differential-drive robot can take next,
///   Vt: within the velocity limits,
///   Vs: reachable within one control period under the acceleration limits,
///   Vd: admissible, i.e. the robot can still brake to a stop before the obstacle its
///       trajectory meets (Admissible() below: Fox's v <= sqrt(2 dist(v, w) a_brake), with the
///       control period's reaction and the angular braking time),
/// sampled on a regular grid over Vt and Vs, each sample then checked against Vd with the
/// distance its rollout (control/rollout.hpp) measured. Vd is enforced, not only scored.
/// Pure functions; SI units; deterministic.

#include <limits>
#include <vector>

#include "core/geometry.hpp"

namespace navbed::control {

/// The velocity and acceleration limits the planner assumes.
struct RobotLimits {
  double max_speed_mps = 1.0;          ///< > 0
  double min_speed_mps = 0.0;          ///< <= max; 0: no driving backwards
  double max_yaw_rate_radps = 2.0;     ///< > 0
  double max_accel_mps2 = 1.0;         ///< > 0
  double max_brake_mps2 = 1.0;         ///< > 0, used for Vd
  double max_yaw_accel_radps2 = 3.0;   ///< > 0, also the angular braking limit
  /// The wheels of a differential drive (rim speeds v -+ w * wheel_base / 2): a command they
  /// cannot follow is not in the window (WheelFeasible). wheel_base_m = 0 turns this off.
  double wheel_base_m = 0.0;
  double max_wheel_speed_mps = std::numeric_limits<double>::infinity();  ///< rim speed, > 0
  double max_wheel_accel_mps2 = std::numeric_limits<double>::infinity(); ///< rim, > 0
};

/// A rectangle of (v, w): Vt intersected with Vs.
struct VelocityWindow {
  double v_min = 0.0, v_max = 0.0;
  double w_min = 0.0, w_max = 0.0;
};

struct DynamicWindowConfig {
  /// The grid of samples: 7 x 15 since 2026-12-25 (11 x 21 before; `planner.samples:
  /// {linear: 11, angular: 21}` gives the earlier runs). Measured paired on the paper,
  /// moving-paper, crowd and BARN families, 7 x 15 arrives as often as 11 x 21 at 1.4-1.6x the
  /// speed, and costs BARN 0.004-0.010 of score (docs/results.md, "The DWA's grid 7 x 15").
  int linear_samples = 7;      ///< samples of v across the window, >= 1
  int angular_samples = 15;    ///< samples of w across the window, >= 1 (odd keeps w = 0)
  double period_s = 0.1;       ///< control period: how far the accelerations reach, > 0
};

/// Vt intersected with Vs from the current twist. Never empty: when the current speed lies
/// outside Vt (after a push, say), the window is the reachable part clamped to Vt.
VelocityWindow ReachableWindow(const RobotLimits& limits, const Twist2& current, double period_s);

/// The sample grid over a window, v outer and w inner, edges included.
std::vector<Twist2> SampleWindow(const VelocityWindow& window, const DynamicWindowConfig& config);

/// Vt and Vs in wheel space: both rim speeds of `sample` within max_wheel_speed_mps, and each
/// within max_wheel_accel_mps2 * period_s of the current twist's (the motors ramp each wheel
/// at that rate). The (v, w) rectangle of ReachableWindow() cannot express these diamonds, so
/// the planner drops the samples outside them: a command the wheels cannot follow would put
/// the robot on another arc than the one its rollout checked.
bool WheelFeasible(const Twist2& sample, const Twist2& current, const RobotLimits& limits,
                   double period_s);

/// Vd: whether (v, w) can stop within `distance_m` of travel along its arc. The robot holds
/// the command for `reaction_s` (the control period: nothing changes it before the next cycle)
/// and then brakes along the same arc, v and w falling in proportion under the limits, so the
/// stop takes t_s = max(|v| / a_brake, |w| / alpha_brake) and the condition is
///   |v| (reaction_s + t_s / 2) <= distance_m.
/// With reaction_s = 0 and w = 0 this is Fox et al.'s v <= sqrt(2 dist a_brake); holding the
/// command for the period is what keeps the next cycle's braking fallback stoppable. Turning
/// on the spot (v = 0) is always admissible: a circular footprint sweeps nothing new. An
/// infinite distance is always admissible.
bool Admissible(const Twist2& command, double distance_m, const RobotLimits& limits,
                double reaction_s = 0.0);
/// The same in time, for a footprint that sweeps when it turns (a polygon): the robot, holding
/// the command for `reaction_s` and then braking along the arc, stops before the time its
/// footprint would meet the obstacle at the command's speed: reaction_s + t_s / 2 <=
/// time_to_collision_s (for v != 0 the same condition as above, divided by |v|).
bool AdmissibleInTime(const Twist2& command, double time_to_collision_s, const RobotLimits& limits,
                      double reaction_s);

}  // namespace navbed::control
