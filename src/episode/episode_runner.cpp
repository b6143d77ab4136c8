#include "episode/episode_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "control/dwa_planner.hpp"
#include "control/rolling_window.hpp"
#include "core/angles.hpp"
#include "core/hash.hpp"
#include "core/rng.hpp"
#include "episode/world_builder.hpp"
#include "map/distance_field.hpp"
#include "planning/planners.hpp"
#include "planning/smoothing.hpp"
#include "sim/unknown_obstacles.hpp"

namespace navbed::episode {
namespace {

using Clock = std::chrono::steady_clock;

/// Added to the robot's radius in the DWA's footprint checks: room for the rolling window's
/// conservative clearance (it may read up to a window cell diagonal short) and for sensing
/// an obstacle late.
constexpr double kFootprintMarginM = 0.05;

/// Spacing of the points the followed path is sampled at, m; progress is counted in them.
constexpr double kPathSpacingM = 0.1;

/// The global path as world points sampled along the smoothed path, with the planner that
/// made it. Empty when no path exists.
std::vector<Vec2> PlanPath(const map::OccupancyGrid& planning_map, const scenario::Scenario& s,
                           Cell start, Cell goal, std::vector<Cell>* cells_out) {
  const std::string name = s.planner.global == "none" ? "" : s.planner.global;
  const Vec2 goal_m(s.goal.x_m, s.goal.y_m);
  if (name.empty()) return {goal_m};
  // Plan on the map inflated by the robot's radius, so every path cell fits the robot.
  map::OccupancyGrid search = map::Inflate(planning_map, s.robot.radius_m);
  search.SetBlocked(start, false);  // the robot is where it is, even if close to a wall
  if (planning_map.IsFree(goal)) search.SetBlocked(goal, false);
  auto planner = planning::MakeGridPlanner(name);
  const planning::PlanResult result = planner->Plan(search, planning::PlanRequest{start, goal, {}});
  if (result.status != planning::PlanStatus::kSuccess) return {};
  planning::SmoothingConfig smoothing;
  smoothing.safety_distance_m = s.robot.radius_m + planning::kSafetyMarginM;
  std::vector<Vec2> points =
      planning::SmoothCells(planning_map, result.cells, smoothing).Sample(kPathSpacingM);
  if (points.empty() || (points.back() - goal_m).norm() > 1e-9) points.push_back(goal_m);
  if (cells_out) {  // the cells the smoothed path (the one the robot follows) passes through
    cells_out->clear();
    for (const Vec2& p : points) {
      const auto cell = planning_map.CellContaining(p);
      if (cell && (cells_out->empty() || cells_out->back() != *cell)) cells_out->push_back(*cell);
    }
  }
  return points;
}

}  // namespace

EpisodeResult RunEpisode(const scenario::LoadedScenario& loaded, std::uint64_t seed) {
  const auto wall_started = Clock::now();
  const scenario::Scenario& s = loaded.scenario;
  EpisodeResult result;
  result.scenario = s.name;
  result.seed = seed;
  const map::OccupancyGrid& known = loaded.grid;
  const Cell start_cell = *known.CellContaining(Vec2(s.start.x_m, s.start.y_m));
  const Cell goal_cell = *known.CellContaining(Vec2(s.goal.x_m, s.goal.y_m));
  const Vec2 goal_m(s.goal.x_m, s.goal.y_m);

  map::OccupancyGrid planning_map = known;  // the known map plus what the lidar finds
  std::vector<Cell> first_path_cells;
  std::vector<Vec2> path = PlanPath(planning_map, s, start_cell, goal_cell, &first_path_cells);
  if (path.empty()) {
    result.outcome = "no_path";
    return result;
  }

  // The world, and the paper's unknown obstacles on the first global path.
  std::unique_ptr<sim::World> world = BuildWorld(loaded, seed);
  result.unknown_cells = s.unknown_obstacles.cells;
  if (s.unknown_obstacles.random_on_path > 0 && !first_path_cells.empty()) {
    Rng placement = Rng::ForStream(seed, "unknown_obstacles");
    map::OccupancyGrid truth = known;
    for (const Cell& c : s.unknown_obstacles.cells) truth.SetBlocked(c, true);
    for (const Cell& c : sim::PlaceOnPath(truth, first_path_cells,
                                          sim::UnknownPlacement{s.unknown_obstacles.random_on_path, 2},
                                          placement)) {
      world->AddMovingBody(sim::MovingBodySpec{true, 0.5 * known.resolution_m(), 0.5,
                                               sim::StillMotion(known.CellCenter(c)), {}, {}});
      result.unknown_cells.push_back(c);
    }
  }

  control::DwaConfig dwa;
  dwa.limits.max_speed_mps = s.robot.max_speed_mps;
  dwa.limits.max_yaw_rate_radps = s.robot.max_yaw_rate_radps;
  dwa.limits.max_accel_mps2 = s.robot.max_accel_mps2;
  dwa.limits.max_brake_mps2 = s.robot.max_accel_mps2;
  dwa.limits.max_yaw_accel_radps2 = s.robot.max_yaw_accel_radps2;
  {
    const sim::RobotSpec spec = RobotSpecFor(s);
    dwa.limits.wheel_base_m = spec.geometry.wheel_base_m;
    dwa.limits.max_wheel_speed_mps = spec.motors.max_wheel_speed_radps * spec.geometry.wheel_radius_m;
    dwa.limits.max_wheel_accel_mps2 = spec.motors.max_wheel_accel_radps2 * spec.geometry.wheel_radius_m;
  }
  dwa.window.period_s = 1.0 / s.sim.control_hz;
  // The horizon covers at least the braking time at top speed.
  dwa.rollout = control::RolloutConfig{std::max(1.5, s.robot.max_speed_mps / s.robot.max_accel_mps2 + 0.5),
                                       0.05, s.robot.radius_m + kFootprintMarginM};
  dwa.weights = control::DwaWeights{s.planner.dwa.heading, s.planner.dwa.velocity,
                                    s.planner.dwa.path, s.planner.dwa.clearance};
  control::DwaPlanner planner(dwa);
  control::RollingWindow window(known);
  sim::LidarConfig lidar;
  lidar.beams = s.lidar.beams;
  lidar.fov_rad = s.lidar.fov_rad;
  lidar.min_range_m = s.lidar.min_range_m;
  lidar.max_range_m = s.lidar.range_m;
  lidar.noise_std_m = s.lidar.noise_std_m;
  lidar.dropout_probability = s.lidar.dropout_probability;
  Rng lidar_rng = Rng::ForStream(seed, "lidar");
  const sim::DiffDriveGeometry geometry{s.robot.wheel_radius_m, s.robot.wheel_base_m};

  const int steps_per_control = static_cast<int>(std::lround(s.sim.physics_hz / s.sim.control_hz));
  const int steps_per_scan = static_cast<int>(std::lround(s.sim.physics_hz / s.lidar.rate_hz));
  const std::int64_t max_steps = static_cast<std::int64_t>(std::ceil(s.sim.time_limit_s * s.sim.physics_hz));
  std::size_t guide = 0;  // index into path of the point being tracked
  Twist2 command{0, 0};
  std::vector<double> control_ms;
  // Progress is measured along the path being followed (its length left from the guide), so
  // that backing out of a dead end on a new path counts as progress.
  double best_remaining = std::numeric_limits<double>::infinity();
  double last_progress_s = 0.0;
  Vec2 previous = world->robot_pose().p_m;
  result.min_clearance_m = world->robot_clearance_m();
  std::uint64_t hash = kFnv1aOffset;
  result.outcome = "timeout";

  for (std::int64_t step = 0; step < max_steps; ++step) {
    if (step % steps_per_scan == 0) {
      const sim::LidarScan scan = s.lidar.backend == "bullet" ? world->ScanBullet(lidar, lidar_rng)
                                                              : world->ScanGrid(lidar, lidar_rng);
      window.Update(control::ScanView{scan.pose, &scan.angles_rad, &scan.ranges_m, scan.max_range_m});
      // Replan when a sensed unknown cell lies on the path ahead.
      bool blocked = false;
      for (const Cell& c : window.unknown_cells()) {
        if (planning_map.IsBlocked(c)) continue;
        planning_map.SetBlocked(c, true);
        for (std::size_t k = guide; k < path.size() && !blocked; ++k) {
          blocked = known.CellContaining(path[k]) == c ||
                    (path[k] - known.CellCenter(c)).norm() < s.robot.radius_m + 0.5 * known.resolution_m();
        }
      }
      if (blocked && s.planner.global != "none") {
        const auto here = known.CellContaining(world->robot_pose().p_m);
        if (here) {
          std::vector<Vec2> replanned = PlanPath(planning_map, s, *here, goal_cell, nullptr);
          if (!replanned.empty()) {
            path = std::move(replanned);
            guide = 0;
            ++result.replans;
            best_remaining = std::numeric_limits<double>::infinity();  // progress on the new path
          }
        }
      }
    }
    if (step % steps_per_control == 0) {
      const auto cycle_started = Clock::now();
      const Pose2 pose = world->robot_pose();
      // Advance the guide point: the first path point at least 1 m ahead of the closest one.
      std::size_t closest = guide;
      for (std::size_t k = guide; k < path.size() && k < guide + 200; ++k) {
        if ((path[k] - pose.p_m).norm() < (path[closest] - pose.p_m).norm()) closest = k;
      }
      guide = closest;
      std::size_t ahead = closest;
      while (ahead + 1 < path.size() && (path[ahead] - pose.p_m).norm() < 1.0) ++ahead;
      control::CriticContext context;
      context.pose = pose;
      context.guide_point_m = path[ahead];
      context.path_m.assign(path.begin() + static_cast<std::ptrdiff_t>(closest),
                            path.begin() + static_cast<std::ptrdiff_t>(std::min(path.size(), ahead + 20)));
      context.max_speed_mps = s.robot.max_speed_mps;
      context.clearance_horizon_m = control::RollingWindowConfig{}.reach_m;
      const control::DwaResult chosen = planner.Plan(
          pose, world->robot_twist(), context, [&window](const Vec2& p) { return window.Clearance(p); });
      command = chosen.command;
      if (!chosen.stoppable) ++result.non_stoppable_cycles;
      const auto [left, right] = sim::WheelsFromTwist(geometry, command);
      world->CommandWheels(left, right);
      control_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - cycle_started).count());
      const Twist2 twist = world->robot_twist();
      result.trace.push_back(TraceRow{world->time_s(), pose.p_m.x(), pose.p_m.y(), pose.yaw_rad,
                                      twist.v_mps, twist.w_radps, world->motors().left_radps(),
                                      world->motors().right_radps(), command.v_mps,
                                      command.w_radps, world->robot_clearance_m()});
    }
    world->Step();
    const Pose2 pose = world->robot_pose();
    result.path_length_m += (pose.p_m - previous).norm();
    previous = pose.p_m;
    const double state[3] = {pose.p_m.x(), pose.p_m.y(), pose.yaw_rad};
    hash = Fnv1a(hash, state, sizeof state);
    result.min_clearance_m = std::min(result.min_clearance_m, world->robot_clearance_m());
    if (!world->collisions().empty()) {
      result.outcome = "collision";
      break;
    }
    if ((pose.p_m - goal_m).norm() <= s.goal.tolerance_m) {
      result.outcome = "arrived";
      break;
    }
    const double remaining = kPathSpacingM * static_cast<double>(path.size() - 1 - std::min(guide, path.size() - 1)) +
                             (pose.p_m - path[std::min(guide, path.size() - 1)]).norm();
    if (remaining < best_remaining - 0.1) {
      best_remaining = remaining;
      last_progress_s = world->time_s();
    } else if (world->time_s() - last_progress_s > 20.0) {
      result.outcome = "stuck";
      break;
    }
  }
  result.collisions = static_cast<int>(world->collisions().size());
  result.time_s = world->time_s();
  result.run_hash = hash;
  if (!control_ms.empty()) {
    double sum = 0;
    for (double ms : control_ms) sum += ms;
    result.control_ms_mean = sum / static_cast<double>(control_ms.size());
    std::vector<double> sorted = control_ms;
    std::sort(sorted.begin(), sorted.end());
    result.control_ms_p99 = sorted[std::min(sorted.size() - 1, static_cast<std::size_t>(0.99 * sorted.size()))];
  }
  result.wall_s = std::chrono::duration<double>(Clock::now() - wall_started).count();
  result.real_time_factor = result.wall_s > 0 ? result.time_s / result.wall_s : 0.0;
  return result;
}

}  // namespace navbed::episode
