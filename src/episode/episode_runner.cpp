#include "episode/episode_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include "core/hash.hpp"
#include "core/rng.hpp"
#include "core/text.hpp"
#include "episode/world_builder.hpp"
#include "map/distance_field.hpp"
#include "planning/planners.hpp"
#include "scenario/scenario_io.hpp"
#include "sim/unknown_obstacles.hpp"

namespace navbed::episode {
namespace {

using Clock = std::chrono::steady_clock;

/// Added to the robot's radius in the DWA's footprint checks: room for the rolling window's
/// conservative clearance (it may read up to half a window cell diagonal short) and for
/// sensing an obstacle late.
constexpr double kFootprintMarginM = 0.05;

/// The shortest collision-free path on `truth` for a disc of `radius_m`: Theta* on the map
/// inflated by the radius, m; 0 when there is none.
double ShortestPathM(const map::OccupancyGrid& truth, Cell start, Cell goal, double radius_m) {
  const planning::PlanResult r = planning::PlanForDisc(*planning::MakeGridPlanner("theta"), truth,
                                                      map::DistanceField(truth), start, goal, radius_m);
  return r.status == planning::PlanStatus::kSuccess ? r.length_cells * truth.resolution_m() : 0.0;
}

double Percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  return values[std::min(values.size() - 1, static_cast<std::size_t>(q * static_cast<double>(values.size())))];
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

}  // namespace

std::vector<control::CriticEntry> CriticsFor(const scenario::PlannerConfig& planner) {
  std::vector<control::CriticEntry> entries;
  for (const scenario::CriticSpec& c : planner.critics) {
    entries.push_back({c.name, c.weight, c.min_span.value_or(control::FindCritic(c.name)->min_span)});
  }
  if (!entries.empty()) return entries;
  const std::pair<const char*, double> weights[] = {{"heading", planner.dwa.heading},
                                                    {"velocity", planner.dwa.velocity},
                                                    {"path", planner.dwa.path},
                                                    {"clearance", planner.dwa.clearance}};
  for (const auto& [name, weight] : weights) entries.push_back({name, weight, control::FindCritic(name)->min_span});
  return entries;
}

control::FusionConfig FusionConfigFor(const scenario::Scenario& s) {
  control::FusionConfig config;
  config.global_planner = s.planner.global;
  config.local_planner = s.planner.local;
  config.smoothing.safety_distance_m = s.robot.radius_m + planning::kSafetyMarginM;
  config.preferred_inflation_m = config.smoothing.safety_distance_m;
  control::LocalPlannerSettings& local = config.local;
  local.limits.max_speed_mps = s.robot.max_speed_mps;
  local.limits.max_yaw_rate_radps = s.robot.max_yaw_rate_radps;
  local.limits.max_accel_mps2 = s.robot.max_accel_mps2;
  local.limits.max_brake_mps2 = s.robot.max_accel_mps2;
  local.limits.max_yaw_accel_radps2 = s.robot.max_yaw_accel_radps2;
  const sim::RobotSpec spec = RobotSpecFor(s);  // the wheels as the world builds them
  local.limits.wheel_base_m = spec.geometry.wheel_base_m;
  local.limits.max_wheel_speed_mps = spec.motors.max_wheel_speed_radps * spec.geometry.wheel_radius_m;
  local.limits.max_wheel_accel_mps2 = spec.motors.max_wheel_accel_radps2 * spec.geometry.wheel_radius_m;
  local.period_s = 1.0 / s.sim.control_hz;
  // The horizon covers at least the braking time at top speed.
  local.rollout = control::RolloutConfig{std::max(1.5, s.robot.max_speed_mps / s.robot.max_accel_mps2 + 0.5),
                                         0.05, s.robot.radius_m + kFootprintMarginM};
  local.robot_radius_m = s.robot.radius_m;
  local.critics = CriticsFor(s.planner);
  // The clearance critic's horizon, m of footprint clearance: rollouts that stay farther than
  // this from every obstacle are all alike. It is what the global path keeps (the safety
  // distance less the footprint), so following the path costs nothing and only coming closer
  // does; a larger horizon makes the critic fight progress in every passage the path threads,
  // and a robot at rest there prefers to stay at rest.
  local.clearance_horizon_m = std::max(0.0, config.smoothing.safety_distance_m - local.rollout.radius_m);
  // Nothing reads clearances beyond the critic's horizon from the footprint: the window's cap
  // (and so the size of the sensed cells' field) need not reach farther.
  config.window.reach_m = local.clearance_horizon_m + local.rollout.radius_m + 0.05;
  config.plan_budget = planning::PlanBudget{s.planner.max_expansions, s.planner.max_plan_time_s};
  config.window.size_m = s.planner.window.size_m;
  config.window.resolution_m = s.planner.window.resolution_m;
  config.window.known_tolerance_m = std::max(config.window.known_tolerance_m, 3.0 * s.lidar.noise_std_m);
  config.window.behind_return_m = 3.0 * s.lidar.noise_std_m;
  return config;
}

EpisodeResult RunEpisode(const scenario::LoadedScenario& scenario_file, std::uint64_t seed,
                         const EpisodeObserver* observer, const std::function<bool()>& stop) {
  const auto wall_started = Clock::now();
  // A random map is drawn for this seed; every other map is the file's.
  std::optional<scenario::LoadedScenario> drawn;
  if (scenario_file.scenario.map.random.width > 0 && seed != scenario_file.scenario.seed) {
    drawn = scenario_file;
    drawn->grid = scenario::KnownMapForSeed(scenario_file, seed);
  }
  const scenario::LoadedScenario& loaded = drawn ? *drawn : scenario_file;
  const scenario::Scenario& s = loaded.scenario;
  EpisodeResult result;
  result.scenario = s.name;
  result.seed = seed;
  const map::OccupancyGrid& known = loaded.grid;
  const Pose2 start{Vec2(s.start.x_m, s.start.y_m), s.start.yaw_rad};
  const Vec2 goal_m(s.goal.x_m, s.goal.y_m);
  const control::FusionConfig config = FusionConfigFor(s);
  control::FusionPlanner fusion(known, goal_m, config);
  const auto copy_events = [&] {
    for (const control::FusionEvent& e : fusion.events()) result.events.push_back({e.t_s, e.kind, e.detail});
  };
  if (!fusion.Start(start, 0.0)) {
    result.outcome = "no_path";
    if (!fusion.events().empty()) result.outcome_detail = fusion.events().back().detail;
    copy_events();
    return result;
  }

  // The world, and the paper's unknown obstacles on the first path of the improved planner.
  std::unique_ptr<sim::World> world = BuildWorld(loaded, seed);
  map::OccupancyGrid truth = known;
  for (const Cell& c : s.unknown_obstacles.cells) truth.SetBlocked(c, true);
  result.unknown_cells = s.unknown_obstacles.cells;
  const int unknown_count = scenario::UnknownObstacleCount(s, seed);
  if (unknown_count > 0) {
    const std::vector<Cell> reference =
        s.planner.global == "improved"
            ? fusion.first_path_cells()
            : control::PlanGlobalPath(known, start.p_m, goal_m, "improved", fusion.inflation_radii_m(),
                                      config.smoothing, config.tracking.spacing_m)
                  .value_or(control::GlobalPath{})
                  .cells;
    Rng placement = Rng::ForStream(seed, "unknown_obstacles");
    const map::OccupancyGrid with_fixed = truth;
    for (const Cell& c : sim::PlaceOnPath(with_fixed, reference,
                                          sim::UnknownPlacement{unknown_count, 2}, placement)) {
      world->AddMovingBody(sim::MovingBodySpec{true, 0.5 * known.resolution_m(), 0.5,
                                               sim::StillMotion(known.CellCenter(c)), {}, {}});
      result.unknown_cells.push_back(c);
      truth.SetBlocked(c, true);
    }
  }
  const Cell start_cell = *known.CellContaining(start.p_m);
  const Cell goal_cell = *known.CellContaining(goal_m);
  result.shortest_path_m = ShortestPathM(truth, start_cell, goal_cell, s.robot.radius_m);

  sim::LidarConfig lidar;
  lidar.beams = s.lidar.beams;
  lidar.fov_rad = s.lidar.fov_rad;
  lidar.min_range_m = s.lidar.min_range_m;
  lidar.max_range_m = s.lidar.range_m;
  lidar.noise_std_m = s.lidar.noise_std_m;
  lidar.dropout_probability = s.lidar.dropout_probability;
  lidar.blind_center_rad = s.lidar.blind_center_rad;
  lidar.blind_width_rad = s.lidar.blind_width_rad;
  Rng lidar_rng = Rng::ForStream(seed, "lidar");
  Rng scan_dropout_rng = Rng::ForStream(seed, "lidar/scan_dropout");
  const sim::DiffDriveGeometry geometry{s.robot.wheel_radius_m, s.robot.wheel_base_m};

  const int steps_per_control = static_cast<int>(std::lround(s.sim.physics_hz / s.sim.control_hz));
  const int steps_per_scan = static_cast<int>(std::lround(s.sim.physics_hz / s.lidar.rate_hz));
  const std::int64_t max_steps = static_cast<std::int64_t>(std::ceil(s.sim.time_limit_s * s.sim.physics_hz));
  const double dt = 1.0 / s.sim.physics_hz;
  std::vector<double> control_ms, cycle_clearance;
  std::vector<Twist2> cycle_twist;
  Vec2 previous = world->robot_pose().p_m;
  result.min_clearance_m = world->robot_clearance_m();
  std::uint64_t hash = kFnv1aOffset;
  result.outcome = "timeout";

  // Frames for an observer: what the world and the planner hold now, as plain data.
  std::vector<bool> ever_sensed(result.unknown_cells.size(), false);
  std::vector<Vec2> executed;
  const auto scene_input = [&](const std::string& outcome) {
    render::SceneInput in;
    const sim::WorldSnapshot snap = world->Snapshot();
    in.origin_m = known.origin_m();
    in.resolution_m = known.resolution_m();
    in.width = known.width();
    in.height = known.height();
    in.static_rects = snap.static_rectangles;
    in.unknown_cells = result.unknown_cells;
    in.unknown_sensed = ever_sensed;
    in.time_s = snap.time_s;
    in.robot = snap.robot_pose;
    in.robot_radius_m = s.robot.radius_m;
    in.speed_mps = snap.robot_twist.v_mps;
    for (std::size_t k = 0; k < snap.moving_bodies.size() && k < s.dynamic_obstacles.size(); ++k) {
      const sim::MovingBodyState& b = snap.moving_bodies[k];
      if (b.present) in.bodies.push_back({b.position_m, b.velocity_mps, b.radius_m, b.box});
    }
    if (snap.last_scan) {
      in.scan_pose = snap.last_scan->pose;
      in.beam_angles_rad = snap.last_scan->angles_rad;
      in.beam_ranges_m = snap.last_scan->ranges_m;
      in.max_range_m = snap.last_scan->max_range_m;
    }
    in.start_m = start.p_m;
    in.goal_m = goal_m;
    if (fusion.path_m().size() > 1) in.global_path_m = fusion.path_m();
    for (const planning::KeyPoint& k : fusion.key_points()) in.key_points_m.push_back(k.p_m);
    const control::LocalPlan& local = fusion.last_local();
    for (std::size_t k = 0; k < local.arcs.size(); ++k) {
      render::CandidateView c;
      c.points_m.push_back(in.robot.p_m);
      for (const Pose2& p : local.arcs[k].poses) c.points_m.push_back(p.p_m);
      c.total = k < local.arc_costs.size() ? local.arc_costs[k] : std::numeric_limits<double>::infinity();
      in.candidates.push_back(std::move(c));
    }
    in.chosen = local.chosen;
    const map::OccupancyGrid& window = fusion.window().grid();
    if (window.cell_count() > 0) {
      in.window_lo_m = window.origin_m();
      in.window_hi_m = window.origin_m() + window.resolution_m() * Vec2(window.width(), window.height());
    }
    in.executed_m = executed;
    in.outcome = outcome;
    return in;
  };
  double next_frame_s = 0.0;
  std::size_t next_at = 0;
  const auto frames_due = [&] {
    if (!observer || !observer->on_frame) return;
    const double now = world->time_s() + 1e-9;
    while (observer->frame_period_s > 0.0 && next_frame_s <= now) {
      observer->on_frame(scene_input(""), true);
      next_frame_s += observer->frame_period_s;
    }
    while (next_at < observer->at_times_s.size() && observer->at_times_s[next_at] <= now) {
      observer->on_frame(scene_input(""), false);
      ++next_at;
    }
  };
  double scan_ms = 0.0;  // the window update, counted into the next control cycle
  // A NaN or inf anywhere ends the episode sim_invalid, naming where it appeared, before it
  // can reach a metric or turn into another outcome. debug.inject_nan_* puts one there.
  bool nan_pending = s.debug.inject_nan_into != "none";
  const auto inject_into = [&](const char* where) {
    if (!nan_pending || s.debug.inject_nan_into != where ||
        world->time_s() + 1e-12 < s.debug.inject_nan_at_s) {
      return false;
    }
    nan_pending = false;
    return true;
  };
  const auto invalid = [&](const std::string& what) {
    result.outcome = "sim_invalid";
    result.outcome_detail = what + " at t = " + FormatNumber(world->time_s()) + " s";
  };
  for (std::int64_t step = 0; step < max_steps; ++step) {
    if (step % steps_per_scan == 0) {
      sim::LidarScan scan = s.lidar.backend == "bullet" ? world->ScanBullet(lidar, lidar_rng)
                                                        : world->ScanGrid(lidar, lidar_rng);
      if (inject_into("scan") && !scan.ranges_m.empty()) {
        scan.ranges_m[0] = std::numeric_limits<double>::quiet_NaN();
      }
      if (const auto bad = NonFiniteBeam(scan)) {
        invalid("non-finite range " + FormatNumber(scan.ranges_m[*bad]) + " in scan beam " + std::to_string(*bad));
        break;
      }
      // A lost scan (lidar.scan_dropout_probability) never reaches the planner; one draw per
      // scan period whatever the probability, so the stream stays aligned.
      const bool lost = scan_dropout_rng.Uniform01() < s.lidar.scan_dropout_probability;
      const auto update_started = Clock::now();
      if (!lost) {
        fusion.OnScan(control::ScanView{scan.pose, &scan.angles_rad, &scan.ranges_m, scan.max_range_m},
                      world->time_s());
      }
      scan_ms += std::chrono::duration<double, std::milli>(Clock::now() - update_started).count();
      if (observer) {
        for (const Cell& c : fusion.window().unknown_cells()) {
          for (std::size_t k = 0; k < result.unknown_cells.size(); ++k) {
            if (result.unknown_cells[k] == c) ever_sensed[k] = true;
          }
        }
      }
    }
    if (step % steps_per_control == 0) {
      if (stop && stop()) {
        result.outcome = "interrupted";
        break;
      }
      const auto cycle_started = Clock::now();
      const Pose2 pose = world->robot_pose();
      const Twist2 twist = world->robot_twist();
      Twist2 command = fusion.Control(pose, twist, world->time_s());
      if (inject_into("command")) command.v_mps = std::numeric_limits<double>::quiet_NaN();
      if (!std::isfinite(command.v_mps) || !std::isfinite(command.w_radps)) {
        invalid("non-finite command (v " + FormatNumber(command.v_mps) + " m/s, w " +
                FormatNumber(command.w_radps) + " rad/s)");
        break;
      }
      const auto [left, right] = sim::WheelsFromTwist(geometry, command);
      world->CommandWheels(left, right);
      control_ms.push_back(scan_ms + std::chrono::duration<double, std::milli>(Clock::now() - cycle_started).count());
      scan_ms = 0.0;
      cycle_clearance.push_back(world->robot_clearance_m());
      cycle_twist.push_back(twist);
      if (observer) executed.push_back(pose.p_m);
      result.trace.push_back(TraceRow{world->time_s(), pose.p_m.x(), pose.p_m.y(), pose.yaw_rad,
                                      twist.v_mps, twist.w_radps, world->motors().left_radps(),
                                      world->motors().right_radps(), command.v_mps,
                                      command.w_radps, cycle_clearance.back()});
      if (fusion.stuck()) {
        result.outcome = "stuck";
        break;
      }
    }
    if (step == 0) frames_due();  // t = 0: after the first scan and control cycle
    world->Step();
    if (inject_into("state")) {
      world->SetRobotPose(Pose2{Vec2(std::numeric_limits<double>::quiet_NaN(), 0.0), 0.0});
    }
    // The state after the step, read once: checked, then measured.
    const Pose2 pose = world->robot_pose();
    const Twist2 twist = world->robot_twist();
    if (const auto bad = NonFiniteState(pose, twist)) {
      invalid("non-finite robot state (" + *bad + ")");
      break;
    }
    frames_due();
    result.path_length_m += (pose.p_m - previous).norm();
    previous = pose.p_m;
    const double state[3] = {pose.p_m.x(), pose.p_m.y(), pose.yaw_rad};
    hash = Fnv1a(hash, state, sizeof state);
    const double clearance = world->robot_clearance_m();
    result.min_clearance_m = std::min(result.min_clearance_m, clearance);
    if (clearance < kDangerDistanceM) result.time_in_danger_s += dt;
    result.total_turning_rad += std::abs(twist.w_radps) * dt;
    if (!world->collisions().empty()) {
      result.outcome = "collision";
      break;
    }
    if ((pose.p_m - goal_m).norm() <= s.goal.tolerance_m) {
      result.outcome = "arrived";
      break;
    }
  }
  copy_events();
  // A state that is not finite is not drawn.
  if (observer && observer->on_end && result.outcome != "sim_invalid" &&
      result.outcome != "interrupted") {
    observer->on_end(scene_input(result.outcome));
  }
  result.events.push_back({world->time_s(), result.outcome, result.outcome_detail});
  result.collision_events = world->collisions();
  result.collisions = static_cast<int>(world->collisions().size());
  result.time_s = world->time_s();
  result.run_hash = hash;
  result.replans = fusion.replans();
  result.recoveries = fusion.recoveries();
  result.non_stoppable_cycles = fusion.non_stoppable_cycles();
  result.p5_clearance_m = Percentile(cycle_clearance, 0.05);
  if (result.outcome == "arrived" && result.path_length_m > 0) {
    result.path_efficiency = result.shortest_path_m / result.path_length_m;
  }
  // Derivatives from the control-cycle samples (finite differences at the control period).
  const double period = 1.0 / s.sim.control_hz;
  double abs_alpha_sum = 0.0;
  for (std::size_t k = 1; k < cycle_twist.size(); ++k) {
    abs_alpha_sum += std::abs(cycle_twist[k].w_radps - cycle_twist[k - 1].w_radps) / period;
  }
  if (cycle_twist.size() > 1) result.mean_abs_angular_accel_radps2 = abs_alpha_sum / static_cast<double>(cycle_twist.size() - 1);
  for (std::size_t k = 2; k < cycle_twist.size(); ++k) {
    // Third difference of position = second difference of the speed.
    const auto second = [&](auto get) { return (get(k) - 2.0 * get(k - 1) + get(k - 2)) / (period * period); };
    const double jv = second([&](std::size_t i) { return cycle_twist[i].v_mps; });
    const double jw = second([&](std::size_t i) { return cycle_twist[i].w_radps; });
    result.linear_jerk_sq_integral += jv * jv * period;
    result.angular_jerk_sq_integral += jw * jw * period;
  }
  if (!control_ms.empty()) {
    double sum = 0;
    for (double ms : control_ms) sum += ms;
    result.control_ms_mean = sum / static_cast<double>(control_ms.size());
    result.control_ms_p99 = Percentile(control_ms, 0.99);
    const double period_ms = 1000.0 / s.sim.control_hz;
    result.control_overruns = static_cast<int>(
        std::count_if(control_ms.begin(), control_ms.end(), [&](double ms) { return ms > period_ms; }));
  }
  result.wall_s = std::chrono::duration<double>(Clock::now() - wall_started).count();
  result.real_time_factor = result.wall_s > 0 ? result.time_s / result.wall_s : 0.0;
  return result;
}

}  // namespace navbed::episode
