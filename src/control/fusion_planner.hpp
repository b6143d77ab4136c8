#pragma once
/// The fusion planner (the paper's sections 3 and 4.2): global planning on the known map,
/// local avoidance with the Dynamic Window Approach in the rolling window, tied together.
///
///   Start():   plan on the known map inflated by the robot's radius (the configured grid
///              planner), smooth it (safety distance, arcs), extract the key points.
///   OnScan():  rebuild the rolling window; keep a planning map = the known map plus the
///              sensed cells, marking each hit cell the known map does not explain and
///              clearing the cells every beam passes through (so a moving body leaves no
///              trail); when a newly sensed cell lies on the path ahead, replan from the
///              current pose.
///   Control(): track the next key point (advance when within key_point_radius_m of it or
///              past it along the path), the guide no farther than lookahead_m along the path;
///              DWA picks (v, w). A progress checker (no progress over progress_timeout_s) and
///              an oscillation detector (the turn direction flips often while the robot stays
///              put) start a recovery. A robot at rest that the DWA would leave frozen inside
///              its footprint margin may move with a footprint shrunk to what it has (an
///              "escape", counted): clear the sensed cells and replan, rotate towards the
///              guide, back off. After max_recoveries in a row without progress it gives up
///              (stuck()).
/// Every decision is logged as an event. `global_planner = "none"` is the pure-DWA baseline:
/// the guide is the goal, there is no path term and no replanning.
///
/// No Bullet and no clock: it takes poses, twists, scans and times, so it can drive a real
/// robot. Deterministic.

#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "control/dwa_planner.hpp"
#include "control/rolling_window.hpp"
#include "core/geometry.hpp"
#include "map/occupancy_grid.hpp"
#include "planning/global_planner.hpp"
#include "planning/smoothing.hpp"

namespace navbed::control {

/// A global path as the fusion planner follows it.
struct GlobalPath {
  std::vector<Vec2> points_m;                   ///< sampled every spacing_m; ends at the goal
  std::vector<planning::KeyPoint> key_points;   ///< the last is the goal
  std::vector<Cell> cells;                      ///< the map cells the points pass through
};

/// Plans from `from_m` to `goal_m` with the grid planner `planner` on `map` inflated by the
/// first of `inflation_radii_m` that leaves a path (the start cell is freed: the robot is
/// where it is), smooths the cells on `map` and samples the result. nullopt when no radius
/// leaves a path or an end lies off the map; then `*status` (when given) says why: the last
/// search's status (kBudgetExhausted when `budget`, per search, ran out), or kStartBlocked /
/// kGoalBlocked for an end off the map.
std::optional<GlobalPath> PlanGlobalPath(const map::OccupancyGrid& map, const Vec2& from_m,
                                         const Vec2& goal_m, const std::string& planner,
                                         const std::vector<double>& inflation_radii_m,
                                         const planning::SmoothingConfig& smoothing,
                                         double spacing_m, const planning::PlanBudget& budget = {},
                                         planning::PlanStatus* status = nullptr);

/// One control cycle as the oscillation detector remembers it.
struct CommandSample {
  double t_s;
  Vec2 p_m;
  double w_radps;
};

/// The oscillation detector: over `history` (oldest first, spanning at least 90% of
/// `window_s` before `now_s`) the commanded turn changed direction at least `flips` times
/// (turns slower than 0.1 rad/s ignored) while the robot stayed within `radius_m` of `p_m`.
bool Oscillating(const std::deque<CommandSample>& history, double now_s, const Vec2& p_m,
                 double window_s, int flips, double radius_m);

struct FusionConfig {
  std::string global_planner = "improved";  ///< a planning::GridPlannerNames() name, or "none"
  /// The robot's own radius: the DWA's footprint (dwa.rollout.radius_m, the radius plus a
  /// margin) shrinks towards it, never below, when the robot is already inside the margin.
  double robot_radius_m = 0.2;
  /// The global planner inflates the map by this first: a path whose cells all keep this
  /// clearance (the smoothing's safety distance), so that the DWA is not left to thread a gap
  /// exactly its own width; by the DWA's footprint only where no such path exists.
  double preferred_inflation_m = 0.3;
  planning::SmoothingConfig smoothing;       ///< safety_distance_m: radius + kSafetyMarginM
  double path_spacing_m = 0.1;               ///< the followed path's sample spacing, > 0
  double key_point_radius_m = 0.5;           ///< a key point is reached this close, m
  double lookahead_m = 1.5;                  ///< the guide is at most this far along the path
  DwaConfig dwa;
  /// Limits on each global search (0: none). An exhausted budget is a failed plan: no_path at
  /// the start, "no other path" on a replan. A time budget makes runs machine-dependent.
  planning::PlanBudget plan_budget;
  /// The clearance critic's horizon, m of footprint clearance: rollouts that stay farther
  /// than this from every obstacle are all alike (at most window.reach_m less the footprint's
  /// radius). FusionConfigFor sets it to what the global path keeps (the safety distance less
  /// the DWA footprint), so following the path costs nothing and only coming closer does; a
  /// larger horizon makes the critic fight progress in every passage the path threads, and a
  /// robot at rest there prefers to stay at rest.
  double clearance_horizon_m = 0.05;
  RollingWindowConfig window;
  double progress_timeout_s = 6.0;           ///< no progress for this long starts a recovery
  double progress_step_m = 0.1;              ///< progress is counted in steps of this
  double oscillation_window_s = 4.0;         ///< the oscillation detector looks back this far
  int oscillation_flips = 8;                 ///< turn-direction flips within it that count
  double oscillation_radius_m = 0.3;         ///< ... while the robot moved less than this
  int max_recoveries = 6;                    ///< in a row without progress, then stuck()
  double rotate_max_s = 3.0;                 ///< recovery: rotation in place, at most this long
  double back_off_m = 0.3;                   ///< recovery: move away this far ...
  double back_off_speed_mps = 0.2;           ///< ... at this speed
};

/// One logged decision. Kinds: "plan", "no_path", "replan", "key_point", "recovery", "stuck".
struct FusionEvent {
  double t_s = 0.0;
  std::string kind;
  std::string detail;
};

class FusionPlanner {
 public:
  FusionPlanner(const map::OccupancyGrid& known, const Vec2& goal_m, FusionConfig config);

  /// Plans from `pose`. False (and a "no_path" event) when the goal cannot be reached on the
  /// known map.
  bool Start(const Pose2& pose, double t_s);
  /// A new scan (see ScanView).
  void OnScan(const ScanView& scan, double t_s);
  /// One control cycle: the command for the wheels.
  Twist2 Control(const Pose2& pose, const Twist2& twist, double t_s);

  /// Gave up: max_recoveries in a row did not bring progress.
  bool stuck() const { return stuck_; }
  /// The followed path (smoothed, sampled every path_spacing_m; the goal alone for "none").
  const std::vector<Vec2>& path_m() const { return path_m_; }
  /// The known-map cells the first path passes through (where the paper puts its unknown
  /// obstacles).
  const std::vector<Cell>& first_path_cells() const { return first_path_cells_; }
  const std::vector<planning::KeyPoint>& key_points() const { return key_points_; }
  std::size_t next_key_point() const { return next_key_; }
  const Vec2& guide_point_m() const { return guide_m_; }
  const RollingWindow& window() const { return window_; }
  /// The latest DWA cycle (empty candidates while a recovery drives).
  const DwaResult& last_dwa() const { return last_dwa_; }
  /// The known map plus the cells sensed as blocked and not cleared since.
  const map::OccupancyGrid& planning_map() const { return planning_map_; }
  const std::vector<FusionEvent>& events() const { return events_; }
  int replans() const { return replans_; }
  int recoveries() const { return recoveries_; }
  int non_stoppable_cycles() const { return non_stoppable_cycles_; }
  /// Cycles that moved only because the footprint shrank (see Control()).
  int escapes() const { return escapes_; }
  /// Length of the followed path left from the robot's closest point on it, m.
  double remaining_m() const;

 private:
  enum class Mode { kTrack, kRotate, kBackOff };

  /// Plans from `pose` on planning_map_; on success replaces the path. Returns success.
  bool Plan(const Pose2& pose);
  /// The radii PlanGlobalPath tries, preferred first.
  std::vector<double> InflationRadii() const;
 public:
  /// The radii the global planner tries (preferred first), for callers planning alike.
  std::vector<double> inflation_radii_m() const { return InflationRadii(); }
 private:
  void Log(double t_s, std::string kind, std::string detail);
  void StartRecovery(const Pose2& pose, double t_s, const std::string& reason);

  map::OccupancyGrid known_;
  Vec2 goal_m_;
  FusionConfig config_;
  DwaPlanner dwa_;
  RollingWindow window_;
  map::OccupancyGrid planning_map_;
  std::vector<Vec2> path_m_;
  std::vector<Cell> first_path_cells_;
  std::vector<planning::KeyPoint> key_points_;
  std::size_t closest_ = 0;   ///< index into path_m_ of the robot's closest point
  std::size_t next_key_ = 0;  ///< index into key_points_
  Vec2 guide_m_ = Vec2::Zero();
  DwaResult last_dwa_;
  planning::PlanStatus last_plan_status_ = planning::PlanStatus::kSuccess;
  std::vector<FusionEvent> events_;
  int replans_ = 0;
  int recoveries_ = 0;
  int recoveries_in_a_row_ = 0;
  int non_stoppable_cycles_ = 0;
  int escapes_ = 0;
  bool stuck_ = false;
  bool rebaseline_ = true;  ///< a new path: the next cycle sets the progress baseline
  // Progress and oscillation.
  double best_remaining_m_ = 0.0;
  double last_progress_s_ = 0.0;
  std::deque<CommandSample> history_;  ///< the last oscillation_window_s of commands
  // Recovery.
  Mode mode_ = Mode::kTrack;
  double mode_started_s_ = 0.0;
  Vec2 mode_start_p_m_ = Vec2::Zero();
  double away_heading_rad_ = 0.0;  ///< kBackOff: the direction up the clearance
  bool away_aligned_ = false;      ///< kBackOff: turned, now driving
  double away_sign_ = 1.0;         ///< kBackOff: forwards (1) or backwards (-1)
};

}  // namespace navbed::control
