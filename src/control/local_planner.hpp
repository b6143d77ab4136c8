#pragma once
/// The local planner interface (in the spirit of Nav2's nav2_core::Controller, smaller): once
/// per control cycle it takes the robot's state, the rolling window (its grid and clearance),
/// the guide the global side gives (a point to head for and the path ahead) and the tracked
/// moving obstacles, and returns the command for the wheels with a small diagnostic that does
/// not depend on how the planner works (the arcs it weighed, for drawing; whether the robot
/// could still stop; why it braked). The fusion planner, the episode and the renderer see
/// only this. Implementations: the DWA (control/dwa_planner.hpp; `dwa`, `dwa_traditional`)
/// and Regulated Pure Pursuit (control/rpp_planner.hpp; `rpp`), registered by name in
/// control/local_planner_registry.cpp (docs/extending.md, "A local planner").
///
/// No Bullet and no clock: poses, twists, grids and times in, a twist out. A planner may keep
/// state between cycles; it must be deterministic.

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "control/critic.hpp"
#include "control/dynamic_window.hpp"
#include "control/prediction.hpp"
#include "control/rollout.hpp"
#include "core/geometry.hpp"
#include "core/tracked_obstacle.hpp"

namespace navbed::control {

class RollingWindow;

using navbed::TrackedObstacle;

/// What a local planner sees in one cycle.
struct LocalPlanInput {
  Pose2 pose;
  Twist2 twist;
  double t_s = 0.0;
  /// The rolling window: its grid and its clearance (RollingWindow::Clearance, m).
  const RollingWindow* window = nullptr;
  /// The point to head for: the key point (or goal), or the path's farthest point in sight
  /// before it (FusionConfig::guide_in_sight).
  Vec2 guide_point_m = Vec2::Zero();
  /// The global path ahead of the robot, world frame, from its closest point (may be empty:
  /// no global planner).
  std::vector<Vec2> path_m;
  double path_spacing_m = 0.0;  ///< spacing of path_m's points, m (0: unknown)
  Vec2 goal_m = Vec2::Zero();
  std::vector<TrackedObstacle> obstacles;  ///< empty until a tracker fills it
  /// > 0: this cycle's footprint radius instead of the planner's own (the fusion planner's
  /// escape: a robot already inside its margin may move with the footprint it has).
  double footprint_radius_m = 0.0;
  /// > 0: how far ahead this cycle checks the tracked obstacles, s, instead of the planner's
  /// prediction horizon (the fusion planner's yield: its way was planned against the movers,
  /// the local planner keeps it safe over its own rollouts). PredictionFor() applies it.
  double prediction_horizon_s = 0.0;
  /// > 0: this cycle's top speed, m/s, below the planner's own (the fusion planner's tight
  /// passages). A robot faster than it brakes to it at its braking limit.
  double max_speed_mps = 0.0;
  /// A previous plan's arcs, which the planner may take to reuse their memory (the fusion
  /// planner hands back its last cycle's), or null. A planner may ignore it.
  std::vector<Rollout>* spare_arcs = nullptr;
};

/// `limits` with input.max_speed_mps applied: the top speed lowered to it, or to what the robot
/// (at input.twist) can brake to within `period_s` when that is more; unchanged without a cap.
inline RobotLimits LimitsFor(const LocalPlanInput& input, RobotLimits limits, double period_s) {
  if (input.max_speed_mps <= 0.0 || input.max_speed_mps >= limits.max_speed_mps) return limits;
  const double can_brake_to = std::abs(input.twist.v_mps) - limits.max_brake_mps2 * period_s;
  limits.max_speed_mps =
      std::min(limits.max_speed_mps, std::max(input.max_speed_mps, can_brake_to));
  return limits;
}

/// `config` with input.prediction_horizon_s applied.
inline PredictionConfig PredictionFor(const LocalPlanInput& input, PredictionConfig config) {
  if (input.prediction_horizon_s > 0.0) config.horizon_s = input.prediction_horizon_s;
  return config;
}

/// What a local planner decided, and the little the rest of navbed needs to know about it.
struct LocalPlan {
  Twist2 command;
  /// The arcs the planner weighed (the DWA: every sample; RPP: the arc it drives), for
  /// drawing, with a cost each (lower is better; +inf: rejected) and the chosen one's index
  /// (-1: none, braking).
  std::vector<Rollout> arcs;
  std::vector<double> arc_costs;
  int chosen = -1;
  bool braking = false;      ///< no acceptable command: the planner brakes
  std::string brake_reason;  ///< why, when braking
  /// Whether the robot (its own radius) can still stop before the obstacle its current arc
  /// meets; false is the "non-stoppable cycle" the episode counts.
  bool stoppable = true;
  /// Some acceptable command drives (v != 0): false when at most turning on the spot is left.
  bool can_translate = false;
  /// Commands rejected this cycle, by reason (the DWA: "wheels", "admissible", a critic's name).
  std::vector<std::pair<std::string, int>> rejected;

  /// The chosen arc, or null when braking with none chosen.
  const Rollout* chosen_arc() const {
    return chosen >= 0 ? &arcs[static_cast<std::size_t>(chosen)] : nullptr;
  }
};

class LocalPlanner {
 public:
  virtual ~LocalPlanner() = default;
  virtual std::string_view name() const = 0;
  virtual LocalPlan Compute(const LocalPlanInput& input) = 0;
  /// The footprint clearance, m, up to which the planner needs the window's clearance exact:
  /// beyond it, all clearances may read as this (the window's reach is at least the footprint
  /// radius plus this plus 5 cm).
  virtual double clearance_reach_m() const = 0;
  /// Whether the command is a function of the input alone (no memory, no waiting on purpose):
  /// then a planner that keeps the robot at rest while it could drive, with nothing moving,
  /// would do so for ever, and the fusion planner's rest detector ends that with a recovery
  /// (FusionConfig::rest_timeout_s). False, the default, for a planner that may mean to wait.
  virtual bool memoryless() const { return false; }
};

/// What every local planner is built from (the scenario's robot and timing); each planner's
/// own parameters are defaults in its own header.
struct LocalPlannerSettings {
  RobotLimits limits;
  double period_s = 0.1;  ///< control period, > 0
  /// The footprint checked along arcs: radius_m (the robot plus a margin), horizon, step, and
  /// the clearance beyond which all arcs are alike (saturation_m).
  RolloutConfig rollout;
  double robot_radius_m = 0.2;  ///< the robot itself, <= rollout.radius_m
  /// Footprint clearances of at least this are all alike, m: the DWA's clearance critic
  /// saturates here (and its rollouts query no closer than they need, rollout.saturation_m).
  double clearance_horizon_m = 0.05;
  /// The DWA's evaluation (ignored by planners without critics).
  std::vector<CriticEntry> critics = PaperCritics();
  /// The DWA's sample grid over the window (DynamicWindowConfig's linear and angular
  /// samples; ignored by planners that do not sample).
  int linear_samples = DynamicWindowConfig{}.linear_samples;
  int angular_samples = DynamicWindowConfig{}.angular_samples;
  /// How tracked obstacles are predicted (control/prediction.hpp).
  PredictionConfig prediction;
};

/// One registered local planner.
struct LocalPlannerInfo {
  std::string_view name;
  std::string_view description;
  std::unique_ptr<LocalPlanner> (*make)(const LocalPlannerSettings& settings);
};

/// Every registered local planner.
const std::vector<LocalPlannerInfo>& LocalPlannerTable();
/// The registered names, in table order.
std::vector<std::string> LocalPlannerNames();
/// A new planner by name, or nullptr for an unknown name.
std::unique_ptr<LocalPlanner> MakeLocalPlanner(std::string_view name,
                                               const LocalPlannerSettings& settings);

/// The braking command: along the current arc (same curvature), v falling by max_brake_mps2
/// a period, never speeding up; turning on the spot slows by max_yaw_accel_radps2.
Twist2 BrakingCommand(const Twist2& current, const RobotLimits& limits, double period_s);

/// Whether braking from `current` with `braking` (BrakingCommand) stops before the obstacle
/// on the current arc, for a footprint of `robot_radius_m`.
bool CanStop(const Pose2& pose, const Twist2& current, const Twist2& braking,
             const RolloutConfig& rollout, double robot_radius_m, const RobotLimits& limits,
             const ClearanceFunction& clearance);

}  // namespace navbed::control
