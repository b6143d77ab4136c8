#pragma once
/// The fusion planner (the paper's sections 3 and 4.2): global planning on the known map,
/// local avoidance (the Dynamic Window Approach, or any LocalPlanner) in the rolling window,
/// tied together. It composes small parts, along Nav2's lines: a PathTracker (guide and key
/// points), a ProgressChecker and an OscillationDetector (control/progress.hpp) and the
/// RecoveryMotion; it owns the planning map, replanning and the choice of recovery.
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
///              the local planner picks (v, w). A progress checker (no progress over
///              progress_timeout_s), an oscillation detector (the turn direction flips often
///              while the robot stays put) and a rest detector (the local planner keeps the
///              robot at rest for rest_timeout_s though it could drive, nothing tracked; once
///              between two progresses) start a recovery. A robot at rest that the local planner
///              would leave frozen inside its footprint margin may move with a footprint shrunk to
///              what it has (an "escape", counted). The recoveries, in turn: clear the
///              sensed cells, replan and rotate towards the (new) guide; back off (replanning
///              alone, a behaviour of its own until commit 90125a9, rarely freed a robot and
///              cost a progress timeout). A replanning recovery that finds the robot
///              wedged (inside its footprint margin) where the previous one left it gives up
///              the stretch of path just ahead for the rest of the episode ("avoid"), while
///              a path without it exists. After max_recoveries in a row without progress it
///              gives up (stuck()).
/// Every decision is logged as an event. `global_planner = "none"` is the pure local baseline (pure
/// DWA with `dwa`): the guide is the goal, there is no path term and no replanning.
///
/// No Bullet and no clock: it takes poses, twists, scans and times, so it can drive a real
/// robot. Deterministic.

#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "control/local_planner.hpp"
#include "control/path_tracker.hpp"
#include "control/progress.hpp"
#include "control/recovery.hpp"
#include "control/refuge.hpp"
#include "control/rolling_window.hpp"
#include "control/scan_tracker.hpp"
#include "core/geometry.hpp"
#include "map/block_grid.hpp"
#include "map/incremental_inflation.hpp"
#include "map/occupancy_grid.hpp"
#include "planning/global_planner.hpp"
#include "planning/smoothing.hpp"

namespace navbed::control {

/// The margin the footprint keeps in a tight passage, m (FusionConfig::tight_margin_m).
inline constexpr double kTightMarginM = 0.005;
/// FusionConfig::rest_timeout_s's default, s.
inline constexpr double kRestTimeoutS = 1.0;
/// The top speed in a tight passage, m/s: slow enough that the robot's arc between two control
/// cycles keeps to the rollouts' (its wheels ramp to each command).
inline constexpr double kTightSpeedMps = 0.25;

/// A global path as the fusion planner follows it.
struct GlobalPath {
  double inflation_m = 0.0;                     ///< the radius the map was inflated by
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
/// `map` inflated by a radius (one of the radii the caller plans with).
using InflatedMap = std::function<map::OccupancyGrid(double radius_m)>;
/// How much a metre of a tight passage's path within the footprint's margin costs against one
/// outside it (planning::PlanAcrossBand): the path crosses that band as briefly as it can
/// unless that costs a detour ten times as long.
inline constexpr double kTightBandCost = 10.0;
/// The same with the inflation given: `inflated(r)` must be map::Inflate(map, r). With
/// `band_radius_m` > 0, a radius below it (a tight passage) is searched across the band of
/// cells `inflated(band_radius_m)` blocks (planning::PlanAcrossBand, kTightBandCost) instead
/// of with `planner`.
std::optional<GlobalPath> PlanGlobalPath(const map::OccupancyGrid& map, const InflatedMap& inflated,
                                         const Vec2& from_m, const Vec2& goal_m,
                                         const std::string& planner,
                                         const std::vector<double>& inflation_radii_m,
                                         const planning::SmoothingConfig& smoothing,
                                         double spacing_m, const planning::PlanBudget& budget = {},
                                         planning::PlanStatus* status = nullptr,
                                         double band_radius_m = 0.0);

struct FusionConfig {
  std::string global_planner = "improved";  ///< a planning::GlobalPlannerNames() name, or "none"
  std::string local_planner = "dwa";        ///< a LocalPlannerNames() name
  /// What the local planner is built from: the robot's limits, the control period, the
  /// footprint (local.rollout.radius_m: the robot's radius plus a margin), the robot itself
  /// (local.robot_radius_m: the footprint shrinks towards it, never below, when the robot is
  /// already inside the margin) and the DWA's critics.
  LocalPlannerSettings local;
  /// The global planner inflates the map by this first: a path whose cells all keep this
  /// clearance (the smoothing's safety distance), so that the local planner is not left to
  /// thread a gap exactly its own width; by the footprint only where no such path exists.
  double preferred_inflation_m = 0.3;
  /// The least the global planner inflates by, m; 0: the local planner's footprint radius (a
  /// disc). A polygon footprint (local.rollout.polygon) sets its inscribed radius plus the
  /// margin: a passage that wide the polygon can take turned along it, and the local planner
  /// checks the polygon itself. So a polygon robot's path is guaranteed only to keep the
  /// inscribed disc (plus margin) clear, not the whole polygon at every heading.
  double passage_radius_m = 0.0;
  /// Tight passages: where no path keeps the footprint's margin, the global planner takes one
  /// that keeps only `tight_margin_m` (its last radius less the margin, plus this), and near
  /// the path's cells that need it (within `tight_reach_m` ahead) the local planner checks the
  /// footprint with this margin instead of its own, at no more than `tight_speed_mps`: a gap
  /// the robot fits with 2 cm to spare is passed slowly rather than not at all. 0: none (a path
  /// keeps the whole margin). The window's clearance is a lower bound (exact at its cell
  /// centres), so a gap is passed only when the bound leaves this margin: with 0.01 m window
  /// cells it is at most a cell short.
  double tight_margin_m = kTightMarginM;
  double tight_speed_mps = kTightSpeedMps;
  double tight_reach_m = 1.0;
  planning::SmoothingConfig smoothing;       ///< safety_distance_m: radius + kSafetyMarginM
  PathTrackerConfig tracking;                ///< path spacing, key point radius, lookahead
  /// The guide the local planner and the recoveries head for is in sight: a key point hidden
  /// behind a corner from where the robot is, or one the path bends away from on the way,
  /// gives way to the farthest point of the path before it that a straight line reaches with
  /// the robot's radius clear (for a polygon, the radius it is planned for) in the rolling
  /// window, the path in between within the robot's radius of that line
  /// (PathTracker::GuideInSight). False: the key point, wherever it is (the paper's rule).
  bool guide_in_sight = true;
  /// Limits on each global search (0: none). An exhausted budget is a failed plan: no_path at
  /// the start, "no other path" on a replan. A time budget makes runs machine-dependent.
  planning::PlanBudget plan_budget;
  RollingWindowConfig window;
  /// The rolling window also holds the planning map's sensed cells (RollingWindow::Remember),
  /// not only the latest scan's: what a limited field of view saw before stays an obstacle
  /// to the local planner and the recoveries until a beam passes through it.
  bool window_memory = false;
  /// Tracks slower than this are not passed on for prediction: a person standing is in the
  /// window as the lidar sees it, an obstacle the global path goes round, and predicting its
  /// disc with a margin as well only closes the gaps beside it (61 % arrivals against 79 % on
  /// 100 square crossings).
  double moving_track_min_speed_mps = 0.1;
  /// Track moving bodies from the scans themselves (control/scan_tracker.hpp) against the known
  /// map: the tracks OnTracks would otherwise be given.
  bool scan_tracking = false;
  ScanTrackerConfig scan_tracker;
  double progress_timeout_s = 6.0;           ///< no progress for this long starts a recovery
  double progress_step_m = 0.1;              ///< progress is counted in steps of this
  double oscillation_window_s = 4.0;         ///< the oscillation detector looks back this far
  int oscillation_flips = 8;                 ///< turn-direction flips within it that count
  double oscillation_radius_m = 0.3;         ///< ... while the robot moved less than this
  int max_recoveries = 6;                    ///< in a row without progress, then stuck()
  /// A memoryless local planner (LocalPlanner::memoryless) keeping the robot at rest by choice
  /// this long (RestDetector: nothing moving tracked, a command that drives there to be had)
  /// starts a recovery, once between two progresses (the recoveries after it wait for the
  /// progress timeout, so that max_recoveries still spans that much time); 0: never.
  double rest_timeout_s = kRestTimeoutS;
  /// Yielding (control/refuge.hpp), for a disc robot with tracked movers: when the local
  /// planner brakes or drives into a predicted contact within yield_threat_s, and a mover's
  /// predicted disc would touch the robot where it stands within that time, in a passage too
  /// narrow for the two side by side (the known map's clearance at the robot under the two
  /// radii, the prediction's margin and half the refuge's gap), it drives to the nearest
  /// refuge and waits there (at least yield_min_s, at most yield_max_s) until the local planner
  /// drives on towards its guide free of predicted contact. False: it stops where it is.
  bool yield = kYieldByDefault;
  double yield_threat_s = 3.0;
  double yield_min_s = 1.0;
  double yield_max_s = 15.0;
  RefugeConfig refuge;
  double rotate_max_s = 3.0;                 ///< recovery: rotation in place, at most this long
  double back_off_m = 0.3;                   ///< recovery: move away this far ...
  double back_off_speed_mps = 0.2;           ///< ... at this speed
};

/// The rolling window's reach a local planner needs: the clearance it reads exactly
/// (LocalPlanner::clearance_reach_m) beyond its footprint's radius, and 5 cm more.
inline double WindowReachFor(double clearance_reach_m, double footprint_m) {
  return clearance_reach_m + footprint_m + 0.05;
}

/// One logged decision. Kinds: "plan", "no_path", "replan", "key_point", "recovery", "stuck"
/// (the episode adds its own: "collision", "arrived", ...).
struct Event {
  double t_s = 0.0;
  std::string kind;
  std::string detail;
};
using FusionEvent = Event;

class FusionPlanner {
 public:
  /// With the local planner config.local_planner names (NAVBED_CHECK: a registered name).
  FusionPlanner(const map::OccupancyGrid& known, const Vec2& goal_m, FusionConfig config);
  /// With a local planner of the caller's own (config.local_planner is then ignored).
  FusionPlanner(const map::OccupancyGrid& known, const Vec2& goal_m, FusionConfig config,
                std::unique_ptr<LocalPlanner> local);

  /// Plans from `pose`. False (and a "no_path" event) when the goal cannot be reached on the
  /// known map.
  bool Start(const Pose2& pose, double t_s);
  /// A new scan (see ScanView).
  void OnScan(const ScanView& scan, double t_s);
  /// A tracker's tracks as of `t_s` (replacing the last), predicted at constant velocity to
  /// each cycle's time for the local planner. The lidar's returns of tracked bodies stay in the
  /// window and, like any return the known map does not explain, enter the planning map: the
  /// local planner meets a body both where it is and where it is predicted to be, and the
  /// global path goes round where the lidar saw it.
  /// (Masking the returns of moving tracks out of the window did worse: 81 % arrivals against
  /// 95 % on the paper's 500 worlds with three moving bodies, whose bounces constant velocity
  /// does not foresee; 98 against 100 of 100 circle crossings. Keeping them out of the planning
  /// map alone did worse too, on 200 seeds each: circle crossing 93.5 % against 99.5 %, the
  /// moving paper worlds 87.0 % against 94.5 %, the dense lobby 17 % against 50 % of 30.)
  void OnTracks(const std::vector<TrackedObstacle>& tracks, double t_s);
  /// One control cycle: the command for the wheels. `obstacles`: the tracked moving
  /// obstacles for the local planner; empty: the last OnTracks' tracks, predicted to t_s.
  Twist2 Control(const Pose2& pose, const Twist2& twist, double t_s,
                 const std::vector<TrackedObstacle>& obstacles = {});

  /// Gave up: max_recoveries in a row did not bring progress.
  bool stuck() const { return stuck_; }
  /// The followed path (smoothed, sampled every path spacing; the goal alone for "none").
  const std::vector<Vec2>& path_m() const { return tracker_.path_m(); }
  /// The known-map cells the first path passes through (where the paper puts its unknown
  /// obstacles).
  const std::vector<Cell>& first_path_cells() const { return first_path_cells_; }
  const std::vector<planning::KeyPoint>& key_points() const { return tracker_.key_points(); }
  std::size_t next_key_point() const { return tracker_.next_key_point(); }
  /// What the robot heads for this cycle: the path tracker's guide, or with
  /// FusionConfig::guide_in_sight the point of the path before it that is in sight.
  const Vec2& guide_point_m() const { return guide_m_; }
  const RollingWindow& window() const { return window_; }
  const LocalPlanner& local_planner() const { return *local_; }
  /// The latest local planner cycle (no arcs while a recovery drives).
  const LocalPlan& last_local() const { return last_local_; }
  /// The last tracks (OnTracks, or the planner's own tracker), each predicted at constant
  /// velocity to `t_s`: what a learning policy observes of the movers (navbed.Env's "tracks").
  std::vector<TrackedObstacle> TracksNow(double t_s) const;
  /// The moving obstacles the latest local planner cycle was given (none while a recovery
  /// drives).
  const std::vector<TrackedObstacle>& last_obstacles() const { return last_obstacles_; }
  /// The known map plus the cells sensed as blocked and not cleared since.
  const map::OccupancyGrid& planning_map() const { return planning_map_; }
  const std::vector<Event>& events() const { return events_; }
  int replans() const { return replans_; }
  int recoveries() const { return recoveries_; }
  int non_stoppable_cycles() const { return non_stoppable_cycles_; }
  /// Cycles that moved only because the footprint shrank (see Control()).
  int escapes() const { return escapes_; }
  /// Yields started (FusionConfig::yield).
  int yields() const { return yields_; }
  bool yielding() const { return !yield_way_.empty(); }
  /// The local planner's rejected commands over every cycle so far, by reason (the DWA:
  /// "wheels", "admissible" and each critic's name).
  const std::map<std::string, long>& rejections() const { return rejections_; }
  /// Length of the followed path left from the robot's closest point on it, m.
  double remaining_m() const { return tracker_.remaining_m(); }
  /// The radii the global planner tries (preferred first), for callers planning alike.
  std::vector<double> inflation_radii_m() const;
  /// The radius a path keeps the footprint's margin with (inflation_radii_m()'s last but a
  /// tight passage's).
  double footprint_inflation_m() const;

 private:
  /// Clears every cell a beam passes through before its return (or to its maximum range):
  /// what the lidar sees now wins over what it saw before. Then OnScan marks the returns.
  void ClearBeams(const ScanView& scan);
  /// Where along a beam a cell of sensed_blocked_ may lie: [from_m, to_m] (to_m 0: none can).
  struct BeamSpan {
    double from_m, to_m;
  };
  /// Each beam's span: a beam meets a cell only within the cell's circumscribed disc, so only
  /// the beams within asin(r / D) of the bearing of a cell at distance D need walking, of those
  /// only the ones whose line crosses the cell's square, and only between D - r and D + r
  /// (every beam whole when the scan's origin is inside such a disc, or when the scan's angles
  /// are not ascending). Cells a beam of this scan ends in (the window's unknown_cells()) are
  /// left out: no beam clears them. Walking a beam to less than its range visits a prefix of
  /// its cells, and from a cell short of from_m (where ClearBeams has made sure no known
  /// obstacle ends it sooner) a suffix of that, so clearing gives what walking every beam
  /// whole gives (tested against that: FusionPlanner.ClearsWhatWalkingEveryBeamWholeClears).
  std::vector<BeamSpan> SensedReach(const ScanView& scan) const;
  /// The first plan, from `from_m` on the known map: a pure function of the map, the ends and
  /// the planner's settings, so the episodes of one scenario (and their threads) share one
  /// computation (the last 8; not with a time budget, which makes a plan machine-dependent).
  std::optional<GlobalPath> FirstPlan(const Vec2& from_m);
  /// Plans from `pose` on planning_map_; on success replaces the path. Returns success.
  bool Plan(const Pose2& pose);
  /// The radii a replan tries: inflation_radii_m(), without a tight passage while there are
  /// tracks.
  std::vector<double> ReplanRadii() const;
  /// tight_cells_ for a new path.
  void MarkTightCells(const GlobalPath& path);
  void Log(double t_s, std::string kind, std::string detail);
  void StartRecovery(const Pose2& pose, double t_s, const std::string& reason);
  /// Gives up the stretch of path just ahead of `pose` (beyond the planner's inflation of the
  /// robot's own cell, kAvoidLengthM long): its cells join avoided_cells_.
  void AvoidAhead(const Pose2& pose);
  /// The radius of the disc the robot holds now (its footprint's clearance plus its radius,
  /// by the rolling window): below the local planner's footprint radius, it is wedged.
  double RadiusHeld(const Pose2& pose) const;
  /// The local planner's cycle, with the escape (see Control()).
  void PlanLocally(LocalPlanInput& input, const Twist2& twist);
  /// TracksNow(t_s) less those slower than moving_track_min_speed_mps.
  std::vector<TrackedObstacle> TracksAt(double t_s) const;
  /// Whether the robot should yield (FusionConfig::yield) after the local plan last_local_.
  bool Threatened(const Pose2& pose, const std::vector<TrackedObstacle>& movers) const;
  /// Starts a yield when threatened and a refuge is within reach (a "yield" event).
  void MaybeYield(const Pose2& pose, const std::vector<TrackedObstacle>& movers, double t_s);
  /// While yielding: ends it when the local planner (already run on `input`, the real guide
  /// and path) found a way free of predicted contact, or the time is up; else last_local_
  /// becomes the way to the refuge, or holding still there.
  void Yield(LocalPlanInput& input, const Twist2& twist, double t_s);

  map::OccupancyGrid known_;
  /// known_'s block grid, for ClearBeams' walks that start far out; made when first needed.
  std::shared_ptr<const map::BlockGrid> known_blocks_;
  Vec2 goal_m_;
  FusionConfig config_;
  std::unique_ptr<LocalPlanner> local_;
  RollingWindow window_;
  map::OccupancyGrid planning_map_;
  /// Replans inflate planning_map_, which is known_ and sensed_blocked_, from known_'s
  /// inflations (computed at the first replan) and the sensed cells' discs.
  map::IncrementalInflation inflation_;
  /// The cells blocked on planning_map_ and free on known_: the sensed ones (no duplicates).
  std::vector<Cell> sensed_blocked_;
  /// Cells of a path the robot failed on twice in a row at the same place (StartRecovery):
  /// every later plan keeps off them while one exists without them. Not on planning_map_, so
  /// beams never clear them.
  std::vector<Cell> avoided_cells_;
  /// The path's cells that keep less than the footprint's margin (a tight passage's; empty
  /// when the path keeps it everywhere), and whether the robot is near one ahead.
  std::vector<Cell> tight_cells_;
  bool InTightPassage(const Pose2& pose) const;
  /// Where the last replanning recovery found the robot (NaN before the first).
  Vec2 last_replan_stall_m_ = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
  PathTracker tracker_;
  /// The guide for this cycle from `pose` (FusionConfig::guide_in_sight; the tracker's own
  /// guide `in_tight_passage`, InTightPassage(pose)); with `ahead_m`, no farther than that
  /// along the path.
  Vec2 GuideFrom(const Pose2& pose, bool in_tight_passage,
                 double ahead_m = std::numeric_limits<double>::infinity()) const;
  Vec2 guide_m_ = Vec2::Zero();    ///< guide_point_m()
  double path_inflation_m_ = 0.0;  ///< the followed path's GlobalPath::inflation_m
  ScanTracker scan_tracker_;  ///< with config_.scan_tracking
  ProgressChecker progress_;
  OscillationDetector oscillation_;
  RestDetector rest_;
  bool rested_since_progress_ = false;  ///< the rest detector's recovery since the last progress
  RecoveryMotion recovery_;
  std::vector<Cell> first_path_cells_;
  LocalPlan last_local_;
  /// The cycle before's arcs, handed to the local planner to reuse their memory.
  std::vector<Rollout> spare_arcs_;
  std::vector<TrackedObstacle> last_obstacles_;
  planning::PlanStatus last_plan_status_ = planning::PlanStatus::kSuccess;
  std::vector<Event> events_;
  std::vector<TrackedObstacle> tracks_;
  double tracks_t_s_ = 0.0;
  int replans_ = 0;
  int recoveries_ = 0;
  int recoveries_in_a_row_ = 0;
  int non_stoppable_cycles_ = 0;
  int escapes_ = 0;
  std::map<std::string, long> rejections_;
  bool stuck_ = false;
  /// The way to the refuge while yielding (empty: not yielding), and since when.
  std::vector<Vec2> yield_way_;
  double yield_since_s_ = 0.0;
  int yields_ = 0;
};

}  // namespace navbed::control
