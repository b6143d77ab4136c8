#pragma once
/// The Dynamic Window (Fox, Burgard and Thrun 1997; the paper's section 3.2.1): the velocity
/// commands (v, w) a differential-drive robot can take next,
///   Vt: within the velocity limits,
///   Vs: reachable within one control period under the acceleration limits,
///   Vd: admissible, i.e. the robot can still brake to a stop before the obstacle its
///       trajectory meets: v <= sqrt(2 dist(v, w) a_brake), |w| <= sqrt(2 dist(v, w) alpha_brake),
/// sampled on a regular grid over Vt and Vs, each sample then checked against Vd with the
/// distance its rollout (control/rollout.hpp) measured. Vd is enforced, not only scored.
/// Pure functions; SI units; deterministic.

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
};

/// A rectangle of (v, w): Vt intersected with Vs.
struct VelocityWindow {
  double v_min = 0.0, v_max = 0.0;
  double w_min = 0.0, w_max = 0.0;
};

struct DynamicWindowConfig {
  int linear_samples = 11;     ///< samples of v across the window, >= 1
  int angular_samples = 21;    ///< samples of w across the window, >= 1 (odd keeps w = 0)
  double period_s = 0.1;       ///< control period: how far the accelerations reach, > 0
};

/// Vt intersected with Vs from the current twist. Never empty: when the current speed lies
/// outside Vt (after a push, say), the window is the reachable part clamped to Vt.
VelocityWindow ReachableWindow(const RobotLimits& limits, const Twist2& current, double period_s);

/// The sample grid over a window, v outer and w inner, edges included.
std::vector<Twist2> SampleWindow(const VelocityWindow& window, const DynamicWindowConfig& config);

/// Vd: whether (v, w) can stop within `distance_m` of travel (along its arc) under the braking
/// limits. An infinite distance is always admissible.
bool Admissible(const Twist2& command, double distance_m, const RobotLimits& limits);

}  // namespace navbed::control
