#pragma once
/// Regulated Pure Pursuit (Macenski, Singh, Martin and Gines, "Regulated Pure Pursuit for
/// Robot Path Tracking", Autonomous Robots 2023; Nav2's most used controller), on navbed's
/// LocalPlanner interface:
///   - the carrot is where the path ahead leaves the circle of the lookahead distance
///     L = clamp(|v| lookahead_time_s, min_lookahead_m, max_lookahead_m) around the robot;
///   - the pure-pursuit curvature to it is k = 2 y / (x^2 + y^2) (carrot in the robot frame);
///   - when the carrot lies more than rotate_min_angle_rad off the heading the robot first
///     turns on the spot towards it;
///   - the speed is regulated: by curvature (turning radius 1/|k| below regulated_min_radius_m
///     scales it by radius / regulated_min_radius_m), by proximity (footprint clearance below
///     proximity_distance_m scales it by clearance / proximity_distance_m), never below
///     min_regulated_speed_mps, and when approaching the goal (within approach_distance_m) by
///     distance / approach_distance_m, never below min_approach_speed_mps;
///   - the command keeps within the acceleration, yaw-rate and wheel limits (scaling v and w
///     together so the curvature stays), and the arc ahead is checked for collision over
///     collision_time_s with the footprint: an arc that touches brakes instead;
///   - with tracked moving obstacles (a tracker), the arc is continued over the prediction's
///     horizon against each track's predicted disc (control/prediction.hpp, the DWA's): a
///     contact within collision_time_s, or sooner than the robot could stop, brakes too.
/// Nav2's defaults where it has them. Proximity uses the rolling window's clearance (Nav2
/// uses the costmap's cost, a function of the same distance). Deterministic; no state.
///
/// Where it is expected to work, and where not (docs/results.md measures it): a path tracker
/// follows the global path and relies on replanning for what the lidar finds; it does not
/// avoid moving bodies (it only stops for them, earlier when it predicts them), so scenarios with
/// walkers crossing its path are the DWA's ground.

#include "control/local_planner.hpp"

namespace navbed::control {

struct RppConfig {
  double lookahead_time_s = 1.5;
  double min_lookahead_m = 0.3;
  double max_lookahead_m = 0.9;
  double rotate_min_angle_rad = 0.785;
  double rotate_speed_radps = 1.8;  ///< capped at the robot's yaw rate
  double regulated_min_radius_m = 0.9;
  double proximity_distance_m = 0.6;
  double min_regulated_speed_mps = 0.25;
  double approach_distance_m = 0.6;
  double min_approach_speed_mps = 0.05;
  double collision_time_s = 1.0;
};

class RppPlanner : public LocalPlanner {
 public:
  RppPlanner(LocalPlannerSettings settings, RppConfig config = {});
  std::string_view name() const override { return "rpp"; }
  LocalPlan Compute(const LocalPlanInput& input) override;
  double clearance_reach_m() const override { return config_.proximity_distance_m; }
  bool memoryless() const override { return true; }

  /// The carrot on `path_m` (world frame) for a robot at `p_m` and lookahead `lookahead_m`:
  /// the first point where the polyline, walked from its start, leaves the circle; the last
  /// point when it never does.
  static Vec2 Carrot(const std::vector<Vec2>& path_m, const Vec2& p_m, double lookahead_m);

 private:
  /// The pursuit command towards the carrot (the turn on the spot, or the regulated speed on
  /// the pure-pursuit curvature), within the limits and the wheels' speed; not yet checked
  /// against obstacles.
  Twist2 PursuitCommand(const LocalPlanInput& input, double footprint_radius_m) const;
  /// The regulated speed for curvature `k` with footprint clearance `clearance_m` and
  /// `to_goal_m` left to the goal, at most `top_mps`.
  double RegulatedSpeed(double k, double clearance_m, double to_goal_m, double top_mps) const;

  LocalPlannerSettings settings_;
  RppConfig config_;
};

}  // namespace navbed::control
