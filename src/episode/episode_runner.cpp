#include "episode/episode_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>
#include <optional>
#include <utility>

#include "control/prediction.hpp"
#include "core/rng.hpp"
#include "core/shared_cache.hpp"
#include "core/text.hpp"
#include "episode/components.hpp"
#include "episode/metrics.hpp"
#include "episode/world_builder.hpp"
#include "map/distance_field.hpp"
#include "map/rectangles.hpp"
#include "planning/planners.hpp"
#include "scenario/scenario_io.hpp"
#include "sim/unknown_obstacles.hpp"

namespace navbed::episode {
namespace {

using Clock = std::chrono::steady_clock;

double MillisecondsSince(Clock::time_point since) {
  return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

double SecondsSince(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

/// CPU time of the calling thread, s (POSIX).
double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// The shortest collision-free path on `truth` for a disc of `radius_m`: Theta* on the map
/// inflated by the radius, m; 0 when there is none. A pure function of its arguments, so the
/// episodes of one map, start and goal without unknown obstacles (their truth is the known
/// map) share one computation (the last 8, up to 64 MiB of maps).
double ShortestPathM(const map::OccupancyGrid& truth, Cell start, Cell goal, double radius_m) {
  struct Key {
    map::OccupancyGrid truth;
    Cell start, goal;
    double radius_m;
    bool operator==(const Key& o) const {
      return start == o.start && goal == o.goal && radius_m == o.radius_m && truth == o.truth;
    }
  };
  struct Length {
    double m;
    std::size_t bytes;
  };
  static SharedCache<Key, Length> cache(8, std::size_t{64} << 20,
                                        [](const Length& l) { return l.bytes; });
  return cache
      .Get(Key{truth, start, goal, radius_m},
           [&] {
             const planning::PlanResult r =
                 planning::PlanForDisc(*planning::MakeGridPlanner("theta"), truth,
                                       *map::SharedDistanceField(truth), start, goal, radius_m);
             return Length{r.status == planning::PlanStatus::kSuccess
                               ? r.length_cells * truth.resolution_m()
                               : 0.0,
                           truth.cell_count() + sizeof(Key)};
           })
      ->m;
}

/// The first beam of `scan` whose range is not finite, if any.
std::optional<std::size_t> NonFiniteBeam(const sim::LidarScan& scan) {
  for (std::size_t b = 0; b < scan.ranges_m.size(); ++b) {
    if (!std::isfinite(scan.ranges_m[b])) return b;
  }
  return std::nullopt;
}

/// "x = nan" for the first component of the robot's pose or twist that is not finite.
std::optional<std::string> NonFiniteState(const Pose2& pose, const Twist2& twist) {
  const std::pair<const char*, double> parts[] = {{"x", pose.p_m.x()}, {"y", pose.p_m.y()},
                                                  {"yaw", pose.yaw_rad}, {"v", twist.v_mps},
                                                  {"w", twist.w_radps}};
  for (const auto& [name, value] : parts) {
    if (!std::isfinite(value)) return std::string(name) + " = " + FormatNumber(value);
  }
  return std::nullopt;
}

/// debug.inject_nan_into / inject_nan_at_s: one NaN, once, into the scan, the command or the
/// robot's state, so that the sim_invalid path can be tested.
class NanInjector {
 public:
  explicit NanInjector(const scenario::DebugSpec& debug)
      : debug_(debug), pending_(debug.inject_nan_into != "none") {}
  /// True once, at the first call for `where` at or after the injection time.
  bool Due(const char* where, double t_s) {
    if (!pending_ || debug_.inject_nan_into != where || t_s + 1e-12 < debug_.inject_nan_at_s)
      return false;
    pending_ = false;
    return true;
  }

 private:
  const scenario::DebugSpec& debug_;
  bool pending_;
};

}  // namespace

/// One episode's parts and clocks: the world, the planner, the sensors, the metrics.
class Episode::Impl {
 public:
  Impl(const scenario::LoadedScenario& loaded, std::uint64_t seed, EpisodeOptions options);
  /// False when there is no path from the start (the result says so).
  bool Start();
  /// The planner's command for this cycle (asked once per cycle at most).
  Twist2 PlannerCommand();
  /// One control period; false when the run ends.
  bool Advance(const std::optional<Twist2>& command);
  void Finish();
  /// The benchmark's score, when the scenario has a reference path.
  void Score();

  /// Places the paper's unknown obstacles (on the first path of the improved planner); returns
  /// the true map.
  map::OccupancyGrid PlaceUnknownObstacles();
  /// The shortest path on the true map (result_.shortest_path_m) and its cost (metric_s):
  /// when the episode ends, so that one ended early (an environment reset) never pays for it.
  void MeasureShortestPath();
  /// Each sensor due at `step` read and handed to the planner; false when the run ends.
  bool Sense(std::int64_t step);
  /// One control cycle with `command`; false when the run ends.
  bool ControlCycle(Twist2 command);
  /// One physics step and its checks; false when the run ends.
  bool PhysicsStep();
  void Invalid(const std::string& what);
  void FramesDue();
  render::SceneInput SceneInputNow(const std::string& outcome) const;

  const Clock::time_point wall_started_ = Clock::now();
  /// Wall time since the episode began, s.
  double WallS() const { return SecondsSince(wall_started_); }
  const double cpu_started_s_ = ThreadCpuSeconds();
  /// A random map's draw for this seed (every other map is the file's).
  std::optional<scenario::LoadedScenario> drawn_;
  const scenario::LoadedScenario& loaded_;
  const scenario::Scenario& s_;
  std::uint64_t seed_;
  EpisodeOptions options_;
  const EpisodeObserver* observer_;
  const bool drawing_;  ///< keep what a scene draws (an observer, or options.drawable)
  EpisodeResult result_;
  const Pose2 start_;
  const Vec2 goal_m_;
  const control::FusionConfig config_;
  control::FusionPlanner fusion_;
  std::unique_ptr<sim::World> world_;
  std::vector<map::CellRect> map_rects_;  ///< the map's blocked cells, merged, for scenes
  std::vector<std::unique_ptr<sim::Sensor>> sensors_;
  std::vector<int> steps_per_reading_;
  int steps_per_control_ = 1;
  std::int64_t step_ = 0, max_steps_ = 0;
  bool running_ = false, finished_ = false;
  /// This cycle's planner command, once asked.
  std::optional<Twist2> planned_;
  std::optional<sim::LidarScan> last_scan_;  ///< the last scan delivered to the planner
  std::optional<MetricsAccumulator> metrics_;
  std::optional<SocialMetrics> social_;
  NanInjector nan_;
  double sense_ms_ = 0.0;  ///< the sensors' planner updates, counted into the next control cycle
  // For an observer.
  std::vector<bool> ever_sensed_;
  std::vector<Vec2> executed_;
  double next_frame_s_ = 0.0;
  std::size_t next_at_ = 0;
};

namespace {

std::optional<scenario::LoadedScenario> DrawMap(const scenario::LoadedScenario& file,
                                                std::uint64_t seed) {
  if (file.scenario.map.random.width <= 0 || seed == file.scenario.seed) return std::nullopt;
  std::optional<scenario::LoadedScenario> drawn = file;
  drawn->grid = scenario::KnownMapForSeed(file, seed);
  return drawn;
}

control::FusionPlanner MakeFusion(const scenario::LoadedScenario& loaded,
                                  const control::FusionConfig& config,
                                  const EpisodeOptions& options) {
  const Vec2 goal_m(loaded.scenario.goal.x_m, loaded.scenario.goal.y_m);
  // What the planner knows beforehand (planner.prior): the map, or a free grid of its extent
  // (the planner copies it; the map itself is not copied first).
  const map::OccupancyGrid& m = loaded.grid;
  const bool mapless = loaded.scenario.planner.prior == "none";
  const map::OccupancyGrid free_extent =
      mapless ? map::OccupancyGrid(m.width(), m.height(), m.resolution_m(), m.origin_m())
              : map::OccupancyGrid();
  const map::OccupancyGrid& prior = mapless ? free_extent : m;
  if (!options.local_planner) return control::FusionPlanner(prior, goal_m, config);
  return control::FusionPlanner(prior, goal_m, config, options.local_planner(config.local));
}

}  // namespace

Episode::Impl::Impl(const scenario::LoadedScenario& file, std::uint64_t seed,
                    EpisodeOptions options)
    : drawn_(DrawMap(file, seed)),
      loaded_(drawn_ ? *drawn_ : file),
      s_(loaded_.scenario),
      seed_(seed),
      options_(std::move(options)),
      observer_(options_.observer),
      drawing_(observer_ != nullptr || options_.drawable),
      start_{Vec2(s_.start.x_m, s_.start.y_m), s_.start.yaw_rad},
      goal_m_(s_.goal.x_m, s_.goal.y_m),
      config_(FusionConfigFor(s_)),
      fusion_(MakeFusion(loaded_, config_, options_)),
      nan_(s_.debug) {
  result_.scenario = s_.name;
  result_.seed = seed;
}

bool Episode::Impl::Start() {
  if (!fusion_.Start(start_, 0.0)) {
    result_.outcome = Outcome::kNoPath;
    if (!fusion_.events().empty()) result_.outcome_detail = fusion_.events().back().detail;
    result_.events = fusion_.events();
    result_.setup_s = WallS();
    return false;
  }
  map::OccupancyGrid truth = PlaceUnknownObstacles();
  // The agents' delay needs the crowd without the robot beside it: only when they see it, and
  // only when one of them can arrive (a route that stops; cycling and pacing agents never do).
  std::unique_ptr<crowd::Crowd> shadow =
      s_.crowd.robot_visible ? BuildCrowd(loaded_, truth, seed_) : nullptr;
  if (shadow && std::none_of(shadow->specs().begin(), shadow->specs().end(),
                             [](const crowd::AgentSpec& a) { return a.CanArrive(); }))
    shadow.reset();
  world_ = BuildWorld(loaded_, std::move(truth), seed_);
  if (world_->crowd()) {
    social_.emplace(s_.robot.radius_m, goal_m_, 1.0 / s_.sim.physics_hz, std::move(shadow));
  }
  if (drawing_) map_rects_ = map::MergeBlockedCells(loaded_.grid);
  sensors_ = SensorsFor(s_, seed_);
  for (const auto& sensor : sensors_) {
    steps_per_reading_.push_back(
        static_cast<int>(std::lround(s_.sim.physics_hz / sensor->rate_hz())));
  }
  steps_per_control_ = static_cast<int>(std::lround(s_.sim.physics_hz / s_.sim.control_hz));
  metrics_.emplace(world_->robot_pose(), world_->robot_clearance_m(), s_.sim.physics_hz,
                   s_.sim.control_hz);
  ever_sensed_.assign(result_.unknown_cells.size(), false);
  max_steps_ = static_cast<std::int64_t>(std::ceil(s_.sim.time_limit_s * s_.sim.physics_hz));
  result_.outcome = Outcome::kTimeout;
  result_.setup_s = WallS();
  running_ = max_steps_ > 0 && Sense(0);
  return true;
}

map::OccupancyGrid Episode::Impl::PlaceUnknownObstacles() {
  const map::OccupancyGrid& known = loaded_.grid;
  result_.unknown_cells = s_.unknown_obstacles.cells;
  map::OccupancyGrid truth = TrueMap(loaded_, result_.unknown_cells);
  const int unknown_count = scenario::UnknownObstacleCount(s_, seed_);
  if (unknown_count > 0) {
    // The paper's reference: the improved planner's first path on the map.
    const std::vector<Cell> reference =
        s_.planner.global == "improved" && s_.planner.prior == "full"
            ? fusion_.first_path_cells()
            : control::PlanGlobalPath(known, start_.p_m, goal_m_, "improved",
                                      fusion_.inflation_radii_m(), config_.smoothing,
                                      config_.tracking.spacing_m)
                  .value_or(control::GlobalPath{})
                  .cells;
    Rng placement = Rng::ForStream(seed_, "unknown_obstacles");
    const map::OccupancyGrid with_fixed = truth;
    for (const Cell& c : sim::PlaceOnPath(with_fixed, reference,
                                          sim::UnknownPlacement{unknown_count, 2}, placement)) {
      result_.unknown_cells.push_back(c);
      truth.SetBlocked(c, true);
    }
  }
  return truth;
}

void Episode::Impl::MeasureShortestPath() {
  const auto started = Clock::now();
  const map::OccupancyGrid& known = loaded_.grid;
  result_.shortest_path_m =
      ShortestPathM(world_->grid(), *known.CellContaining(start_.p_m),
                    *known.CellContaining(goal_m_), scenario::PassageRadiusM(s_.robot));
  result_.metric_s = SecondsSince(started);
}

void Episode::Impl::Invalid(const std::string& what) {
  result_.outcome = Outcome::kSimInvalid;
  result_.outcome_detail = what + " at t = " + FormatNumber(world_->time_s()) + " s";
}

bool Episode::Impl::Sense(std::int64_t step) {
  for (std::size_t k = 0; k < sensors_.size(); ++k) {
    if (step % steps_per_reading_[k] != 0) continue;
    sim::SensorReading reading = sensors_[k]->Read(*world_);
    if (!reading.scan) {
      if (reading.delivered && reading.sensor == "tracker")
        fusion_.OnTracks(reading.tracks, world_->time_s());
      continue;
    }
    sim::LidarScan& scan = *reading.scan;
    if (nan_.Due("scan", world_->time_s()) && !scan.ranges_m.empty()) {
      scan.ranges_m[0] = std::numeric_limits<double>::quiet_NaN();
    }
    if (const auto bad = NonFiniteBeam(scan)) {
      Invalid("non-finite range " + FormatNumber(scan.ranges_m[*bad]) + " in scan beam " +
              std::to_string(*bad));
      return false;
    }
    const auto started = Clock::now();
    if (reading.delivered) {
      fusion_.OnScan(
          control::ScanView{scan.pose, &scan.angles_rad, &scan.ranges_m, scan.max_range_m},
          world_->time_s());
    }
    sense_ms_ += MillisecondsSince(started);
    if (reading.delivered) last_scan_ = std::move(scan);
    if (!drawing_) continue;
    for (const Cell& c : fusion_.window().unknown_cells()) {
      for (std::size_t u = 0; u < result_.unknown_cells.size(); ++u) {
        if (result_.unknown_cells[u] == c) ever_sensed_[u] = true;
      }
    }
  }
  return true;
}

Twist2 Episode::Impl::PlannerCommand() {
  if (!planned_) {
    const auto started = Clock::now();
    planned_ = fusion_.Control(world_->robot_pose(), world_->robot_twist(), world_->time_s());
    sense_ms_ += MillisecondsSince(started);
  }
  return *planned_;
}

bool Episode::Impl::ControlCycle(Twist2 command) {
  if (options_.stop && options_.stop()) {
    result_.outcome = Outcome::kInterrupted;
    return false;
  }
  const auto started = Clock::now();
  const Pose2 pose = world_->robot_pose();
  const Twist2 twist = world_->robot_twist();
  if (nan_.Due("command", world_->time_s()))
    command.v_mps = std::numeric_limits<double>::quiet_NaN();
  if (!std::isfinite(command.v_mps) || !std::isfinite(command.w_radps)) {
    Invalid("non-finite command (v " + FormatNumber(command.v_mps) + " m/s, w " +
            FormatNumber(command.w_radps) + " rad/s)");
    return false;
  }
  const auto [left, right] = sim::WheelsFromTwist(
      sim::DiffDriveGeometry{s_.robot.wheel_radius_m, s_.robot.wheel_base_m}, command);
  world_->CommandWheels(left, right);
  const double wall_ms = sense_ms_ + MillisecondsSince(started);
  sense_ms_ = 0.0;
  const double clearance = world_->robot_clearance_m();
  metrics_->OnControlCycle(twist, clearance, wall_ms);
  if (drawing_) executed_.push_back(pose.p_m);
  if (observer_ && observer_->on_control_cycle) observer_->on_control_cycle(SceneInputNow(""));
  result_.trace.push_back(TraceRow{world_->time_s(), pose.p_m.x(), pose.p_m.y(), pose.yaw_rad,
                                   twist.v_mps, twist.w_radps, world_->motors().left_radps(),
                                   world_->motors().right_radps(), command.v_mps, command.w_radps,
                                   clearance});
  // Stuck is the planner's verdict: only when it was asked this cycle.
  const bool asked = planned_.has_value();
  planned_.reset();
  if (asked && fusion_.stuck()) {
    result_.outcome = Outcome::kStuck;
    return false;
  }
  return true;
}

bool Episode::Impl::PhysicsStep() {
  world_->Step();
  if (nan_.Due("state", world_->time_s())) {
    world_->SetRobotPose(Pose2{Vec2(std::numeric_limits<double>::quiet_NaN(), 0.0), 0.0});
  }
  // The state after the step, read once: checked, then measured.
  const Pose2 pose = world_->robot_pose();
  const Twist2 twist = world_->robot_twist();
  if (const auto bad = NonFiniteState(pose, twist)) {
    Invalid("non-finite robot state (" + *bad + ")");
    return false;
  }
  FramesDue();
  // The exact clearance (a search near obstacles) only where the bound may record otherwise.
  const double bound = world_->robot_clearance_lower_bound_m();
  metrics_->OnPhysicsStep(
      pose, twist,
      bound >= metrics_->clearance_alike_from_m() ? bound : world_->robot_clearance_m());
  if (social_) social_->OnPhysicsStep(world_->time_s(), pose, *world_->crowd());
  if (!world_->collisions().empty()) {
    result_.outcome = Outcome::kCollision;
    return false;
  }
  if ((pose.p_m - goal_m_).norm() <= s_.goal.tolerance_m) {
    result_.outcome = Outcome::kArrived;
    return false;
  }
  return true;
}

bool Episode::Impl::Advance(const std::optional<Twist2>& command) {
  if (!running_) return false;
  running_ = false;
  // step_ is a control step whose sensors have been read.
  if (!ControlCycle(command ? *command : PlannerCommand())) return false;
  if (step_ == 0) FramesDue();  // t = 0: after the first scan and control cycle
  if (!PhysicsStep()) return false;
  for (++step_; step_ < max_steps_; ++step_) {
    if (!Sense(step_)) return false;
    if (step_ % steps_per_control_ == 0) return running_ = true;
    if (!PhysicsStep()) return false;
  }
  return false;  // the time limit: outcome timeout
}

void Episode::Impl::Finish() {
  if (finished_) return;
  finished_ = true;
  running_ = false;
  if (!world_) return Score();  // no path: Start said so
  result_.events = fusion_.events();
  // A state that is not finite is not drawn.
  if (observer_ && observer_->on_end && result_.outcome != Outcome::kSimInvalid &&
      result_.outcome != Outcome::kInterrupted) {
    observer_->on_end(SceneInputNow(ToString(result_.outcome)));
  }
  result_.events.push_back({world_->time_s(), ToString(result_.outcome), result_.outcome_detail});
  result_.collision_events = world_->collisions();
  result_.collisions = static_cast<int>(world_->collisions().size());
  result_.time_s = world_->time_s();
  result_.replans = fusion_.replans();
  result_.recoveries = fusion_.recoveries();
  result_.non_stoppable_cycles = fusion_.non_stoppable_cycles();
  result_.escapes = fusion_.escapes();
  result_.yields = fusion_.yields();
  result_.local_rejections = fusion_.rejections();
  MeasureShortestPath();
  metrics_->Finish(result_);
  if (social_) {
    const std::vector<sim::MovingBodyState> bodies = world_->moving_bodies();
    std::vector<std::pair<int, bool>> hits;
    for (const sim::CollisionEvent& e : result_.collision_events) {
      const int agent =
          e.static_obstacle ? -1 : bodies[static_cast<std::size_t>(e.other_index)].agent;
      hits.emplace_back(agent, e.robot_at_fault);
    }
    result_.social = social_->Finish(world_->time_s(), hits);
  }
  Score();
}

void Episode::Impl::Score() {
  const scenario::BenchmarkSpec& b = s_.benchmark;
  if (b.reference_length_m <= 0.0) return;
  result_.barn_score = BarnScore(result_.outcome == Outcome::kArrived, result_.time_s,
                                 b.reference_length_m, b.reference_speed_mps);
}

void Episode::Impl::FramesDue() {
  if (!observer_ || !observer_->on_frame) return;
  const double now = world_->time_s() + 1e-9;
  while (observer_->frame_period_s > 0.0 && next_frame_s_ <= now) {
    observer_->on_frame(SceneInputNow(""), true);
    next_frame_s_ += observer_->frame_period_s;
  }
  while (next_at_ < observer_->at_times_s.size() && observer_->at_times_s[next_at_] <= now) {
    observer_->on_frame(SceneInputNow(""), false);
    ++next_at_;
  }
}

namespace {

/// The tracks as drawn: each with its predicted disc every second over the horizon.
std::vector<render::TrackView> TrackViews(const std::vector<TrackedObstacle>& tracks,
                                          const control::PredictionConfig& config) {
  const control::Prediction prediction(tracks, config);
  std::vector<render::TrackView> views;
  for (std::size_t k = 0; k < tracks.size(); ++k) {
    render::TrackView view{tracks[k].p_m, tracks[k].v_mps, tracks[k].radius_m, {}};
    for (double t = 1.0; t <= config.horizon_s + 1e-9; t += 1.0)
      view.predicted.push_back({t, tracks[k].p_m + t * tracks[k].v_mps, prediction.RadiusAt(k, t)});
    views.push_back(std::move(view));
  }
  return views;
}

}  // namespace

render::SceneInput Episode::Impl::SceneInputNow(const std::string& outcome) const {
  const map::OccupancyGrid& known = loaded_.grid;
  const sim::WorldSnapshot snap = world_->Snapshot();
  render::SceneInput in;
  in.origin_m = known.origin_m();
  in.resolution_m = known.resolution_m();
  in.width = known.width();
  in.height = known.height();
  in.static_rects = &map_rects_;
  in.unknown_cells = result_.unknown_cells;
  in.unknown_sensed = ever_sensed_;
  in.time_s = snap.time_s;
  in.robot = snap.robot_pose;
  in.robot_radius_m = s_.robot.radius_m;
  in.robot_footprint_m = s_.robot.footprint_m;
  in.speed_mps = snap.robot_twist.v_mps;
  for (std::size_t k = 0; k < snap.moving_bodies.size(); ++k) {
    const sim::MovingBodyState& b = snap.moving_bodies[k];
    if (b.present)
      in.bodies.push_back(
          {b.position_m, b.velocity_mps, b.radius_m, b.box, static_cast<int>(k), b.agent >= 0});
  }
  in.tracks = TrackViews(fusion_.last_obstacles(), PredictionConfigFor(s_));
  if (snap.last_scan) {
    in.scan_pose = snap.last_scan->pose;
    in.beam_angles_rad = snap.last_scan->angles_rad;
    in.beam_ranges_m = snap.last_scan->ranges_m;
    in.max_range_m = snap.last_scan->max_range_m;
  }
  in.start_m = start_.p_m;
  in.goal_m = goal_m_;
  if (fusion_.path_m().size() > 1) in.global_path_m = fusion_.path_m();
  for (const planning::KeyPoint& k : fusion_.key_points()) in.key_points_m.push_back(k.p_m);
  const control::LocalPlan& local = fusion_.last_local();
  for (std::size_t k = 0; k < local.arcs.size(); ++k) {
    render::CandidateView c;
    c.points_m.push_back(in.robot.p_m);
    for (const Pose2& p : local.arcs[k].poses) c.points_m.push_back(p.p_m);
    c.total =
        k < local.arc_costs.size() ? local.arc_costs[k] : std::numeric_limits<double>::infinity();
    in.candidates.push_back(std::move(c));
  }
  in.chosen = local.chosen;
  const map::OccupancyGrid& window = fusion_.window().grid();
  if (window.cell_count() > 0) {
    in.window_lo_m = window.origin_m();
    in.window_hi_m =
        window.origin_m() + window.resolution_m() * Vec2(window.width(), window.height());
  }
  in.executed_m = executed_;
  in.outcome = outcome;
  return in;
}

Episode::Episode(const scenario::LoadedScenario& loaded, std::uint64_t seed, EpisodeOptions options)
    : impl_(std::make_unique<Impl>(loaded, seed, std::move(options))) {
  if (!impl_->Start()) impl_->Finish();
}

Episode::~Episode() = default;

bool Episode::running() const { return impl_->running_; }
double Episode::time_s() const { return impl_->world_ ? impl_->world_->time_s() : 0.0; }
Pose2 Episode::robot_pose() const {
  return impl_->world_ ? impl_->world_->robot_pose() : impl_->start_;
}
Twist2 Episode::robot_twist() const {
  return impl_->world_ ? impl_->world_->robot_twist() : Twist2{};
}
const Vec2& Episode::goal_m() const { return impl_->goal_m_; }
const sim::LidarScan* Episode::last_scan() const {
  return impl_->last_scan_ ? &*impl_->last_scan_ : nullptr;
}
const control::FusionPlanner& Episode::planner() const { return impl_->fusion_; }
const scenario::LoadedScenario& Episode::scenario() const { return impl_->loaded_; }
Twist2 Episode::PlannerCommand() { return running() ? impl_->PlannerCommand() : Twist2{}; }
bool Episode::Advance(const std::optional<Twist2>& command) { return impl_->Advance(command); }
render::SceneInput Episode::SceneNow() const {
  return impl_->world_ ? impl_->SceneInputNow(running() ? "" : ToString(impl_->result_.outcome))
                       : render::SceneInput{};
}

const EpisodeResult& Episode::Finish() {
  if (!impl_->finished_) {
    impl_->Finish();
    EpisodeResult& r = impl_->result_;
    r.wall_s = impl_->WallS();
    r.real_time_factor = r.wall_s > 0 ? r.time_s / r.wall_s : 0.0;
    r.cpu_s = ThreadCpuSeconds() - impl_->cpu_started_s_;
  }
  return impl_->result_;
}

EpisodeResult Episode::TakeResult() {
  Finish();
  return std::move(impl_->result_);
}

EpisodeResult RunEpisode(const scenario::LoadedScenario& loaded, std::uint64_t seed,
                         const EpisodeObserver* observer, const std::function<bool()>& stop) {
  return RunEpisode(loaded, seed, EpisodeOptions{observer, stop, {}});
}

EpisodeResult RunEpisode(const scenario::LoadedScenario& loaded, std::uint64_t seed,
                         EpisodeOptions options) {
  Episode episode(loaded, seed, std::move(options));
  while (episode.Advance()) {
  }
  return episode.TakeResult();
}

}  // namespace navbed::episode
