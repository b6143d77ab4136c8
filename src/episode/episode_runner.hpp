#pragma once
/// One episode, headless: the fixed-step loop of DESIGN.md's "one control cycle".
///
/// physics at sim.physics_hz -> every 1/lidar.rate_hz a scan -> rolling window -> the fusion
/// step (replan on the known map plus the sensed unknown cells when the window shows the path
/// blocked ahead) -> DWA picks (v, w) -> wheel targets -> motors ramp at every physics step ->
/// Bullet -> contact monitor. All on sim time; the same scenario and seed give the same run.
/// The planning side is control::FusionPlanner; this loop owns the clocks, the world and the
/// metrics. The paper's unknown obstacles go on the first path of the `improved` planner
/// whatever planner the scenario names, so that variants of one scenario and seed face the
/// same world.

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "control/fusion_planner.hpp"
#include "episode/components.hpp"
#include "episode/outcome.hpp"
#include "episode/social_metrics.hpp"
#include "render/scene.hpp"
#include "scenario/scenario.hpp"
#include "sim/world.hpp"

namespace navbed::episode {

/// One row of the trace (DESIGN.md's `--trace` columns), one per control cycle.
struct TraceRow {
  double t_s, x_m, y_m, yaw_rad, v_mps, w_radps, wheel_left_radps, wheel_right_radps,
      cmd_v_mps, cmd_w_radps, clearance_m;
};

/// One logged event: the fusion planner's decisions ("plan", "replan", "key_point",
/// "recovery", "stuck", "no_path") and the episode's own outcome ("collision", "arrived", ...).
using EpisodeEvent = control::Event;

/// Surface clearance below which the robot counts as "in danger" (time_in_danger_s), m.
inline constexpr double kDangerDistanceM = 0.1;

struct EpisodeResult {
  std::string scenario;
  std::uint64_t seed = 0;
  /// arrived | collision | timeout | stuck | no_path | sim_invalid (a NaN or inf in a scan,
  /// a command or the robot's state: the run is void, whatever it would have become), or
  /// interrupted (RunEpisode's `stop` said so); see outcome.hpp.
  Outcome outcome = Outcome::kTimeout;
  std::string outcome_detail;   ///< sim_invalid: what was not finite, where and when
  int collisions = 0;
  std::vector<sim::CollisionEvent> collision_events;
  double time_s = 0.0;
  double path_length_m = 0.0;   ///< travelled, ground truth
  /// Shortest collision-free path on the true map (the known map plus the unknown obstacles;
  /// moving bodies left out): any-angle (Theta*) on that map inflated by the robot's radius, m.
  /// 0 when none exists.
  double shortest_path_m = 0.0;
  /// shortest_path_m / path_length_m of an arrived episode (1: the shortest path), else 0.
  double path_efficiency = 0.0;
  /// With benchmark.reference_length_m: the BARN Challenge's score of this episode,
  /// BarnScore(arrived, time_s, ...) (metrics.hpp); absent without a reference (and from the JSON).
  std::optional<double> barn_score;
  /// With pedestrians (scenario `crowd`): the crowd-navigation metrics (social_metrics.hpp);
  /// absent without (and from the JSON).
  std::optional<SocialResult> social;
  double min_clearance_m = 0.0;   ///< robot surface to the nearest obstacle, every physics step
  double p5_clearance_m = 0.0;    ///< 5th percentile of it over the control cycles
  double time_in_danger_s = 0.0;  ///< time with clearance below kDangerDistanceM
  double total_turning_rad = 0.0; ///< integral of |w| dt, ground truth
  /// Mean |dw/dt| and the integrals of squared jerk (d^3 x / dt^3 linear, d^2 w / dt^2
  /// angular), from the twist sampled at every control cycle.
  double mean_abs_angular_accel_radps2 = 0.0;
  double linear_jerk_sq_integral = 0.0;   ///< m^2 / s^5
  double angular_jerk_sq_integral = 0.0;  ///< rad^2 / s^5
  int replans = 0;
  int recoveries = 0;
  int non_stoppable_cycles = 0;
  /// Cycles the robot moved only because the footprint shrank to what it had (the fusion
  /// planner's escape from inside its margin).
  int escapes = 0;
  int yields = 0;  ///< FusionPlanner::yields()
  /// The local planner's rejected commands summed over the episode, by reason (the DWA:
  /// "wheels", "admissible" and each critic's name; RPP: "collision").
  std::map<std::string, long> local_rejections;
  /// Wall time of one control cycle: the rolling-window update and fusion step of the scans
  /// since the last cycle plus the DWA, ms.
  double control_ms_mean = 0.0;
  double control_ms_p99 = 0.0;
  /// Control cycles whose wall time exceeded the control period (1 / sim.control_hz): on a
  /// real robot these would have missed their deadline. Machine-dependent, like the above.
  int control_overruns = 0;
  double wall_s = 0.0;
  /// Wall time of the episode's set-up, s, part of wall_s: the planner's first plan, the
  /// unknown obstacles' placement, the world, the sensors (what a map seen before, in a batch
  /// or an environment, shares is not made again). The scenario's loading (its map read, its
  /// checks) comes before and is not in it.
  double setup_s = 0.0;
  /// Wall time of the shortest-path metric (shortest_path_m), s, part of wall_s: measured when
  /// the episode ends, not before it starts (an episode ended early by its caller, say an
  /// environment reset, never pays for it); near 0 when the same map, start and goal were
  /// measured before (a batch: once per map, start and goal).
  double metric_s = 0.0;
  /// CPU time of the thread that built and ran the episode, s: what the episode cost with other
  /// processes' share of the machine left out (a shared host's noise is in wall_s, not here).
  double cpu_s = 0.0;
  double real_time_factor = 0.0;
  std::vector<Cell> unknown_cells;  ///< where the unknown obstacles were placed
  std::vector<EpisodeEvent> events;
  std::uint64_t run_hash = 0;       ///< FNV-1a over the trajectory's bits
  std::vector<TraceRow> trace;
};

/// Frames of an episode for the renderer, on the sim clock (so a video is the same whatever
/// the machine's speed): on_frame at t = 0, period, 2 period, ... (when period > 0) and at
/// each of at_times_s, and on_end with the final state.
struct EpisodeObserver {
  double frame_period_s = 0.0;
  std::vector<double> at_times_s;  ///< sorted
  std::function<void(const render::SceneInput&, bool periodic)> on_frame;
  std::function<void(const render::SceneInput&)> on_end;
  /// After every control cycle (the replay page's frames).
  std::function<void(const render::SceneInput&)> on_control_cycle;
};

/// What a caller may add to an episode besides its scenario and seed.
struct EpisodeOptions {
  /// Frames for a renderer (changes nothing in the run).
  const EpisodeObserver* observer = nullptr;
  /// Asked every control cycle: true ends the run with outcome `interrupted` (a Ctrl-C: such
  /// a result is no measurement).
  std::function<bool()> stop;
  /// The local planner to use instead of the scenario's planner.local (a user's own, e.g. a
  /// Python object's), built once from the settings the scenario gives.
  std::function<std::unique_ptr<control::LocalPlanner>(const control::LocalPlannerSettings&)>
      local_planner;
  /// Keep what Episode::SceneNow draws (the path driven, the unknown cells sensed) without an
  /// observer.
  bool drawable = false;
};

/// One episode, a control period at a time: the loop RunEpisode runs to its end, opened for a
/// caller that chooses the commands itself (the Python environment, navbed.Env). Between two
/// Advance calls the episode stands at a control cycle: the sensors due have been read and
/// handed to the planner, and the next command is due. Driving it with the planner's own
/// commands (Advance() or Advance(PlannerCommand())) is the run RunEpisode makes, bit for bit.
class Episode {
 public:
  /// Builds the world and makes the first plan; when there is no path the episode has ended
  /// already (running() false, outcome no_path).
  Episode(const scenario::LoadedScenario& loaded, std::uint64_t seed, EpisodeOptions options = {});
  ~Episode();
  Episode(const Episode&) = delete;
  Episode& operator=(const Episode&) = delete;

  /// False once the episode has ended (arrived, collision, timeout, ...).
  bool running() const;
  /// The fusion planner's command for this cycle, asking it once per cycle (later calls in the
  /// same cycle repeat the answer). Only when the planner was asked in a cycle can that cycle
  /// end the episode as `stuck`. A zero twist once the episode has ended.
  Twist2 PlannerCommand();
  /// One control period driven by `command` (none: the planner's), passed to the wheels as
  /// it is (limits are the caller's business; the motors' ramps and limits still apply).
  /// False when the episode ended during it.
  bool Advance(const std::optional<Twist2>& command = std::nullopt);

  double time_s() const;
  Pose2 robot_pose() const;
  Twist2 robot_twist() const;
  const Vec2& goal_m() const;
  /// The last scan delivered to the planner (nullptr before the first).
  const sim::LidarScan* last_scan() const;
  const control::FusionPlanner& planner() const;
  /// The scenario this episode runs (for a random map, with this seed's draw).
  const scenario::LoadedScenario& scenario() const;
  /// What a renderer draws now (with options.drawable or an observer, also the path driven).
  render::SceneInput SceneNow() const;

  /// Ends the episode (if it is still running, as it stands: outcome `timeout`, with the time
  /// so far) and returns its result; the same result on later calls.
  const EpisodeResult& Finish();
  /// Finish(), moving the result out (the episode keeps an empty one).
  EpisodeResult TakeResult();

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

/// Runs the episode of `loaded` with `seed` to its end. Deterministic apart from the wall-time
/// fields; an observer changes nothing in the run.
EpisodeResult RunEpisode(const scenario::LoadedScenario& loaded, std::uint64_t seed,
                         EpisodeOptions options);
/// The same with an observer and a stop request (see EpisodeOptions).
EpisodeResult RunEpisode(const scenario::LoadedScenario& loaded, std::uint64_t seed,
                         const EpisodeObserver* observer = nullptr,
                         const std::function<bool()>& stop = {});

}  // namespace navbed::episode
