#include "episode/components.hpp"

#include <algorithm>

#include "core/footprint.hpp"
#include "episode/world_builder.hpp"
#include "planning/smoothing.hpp"
#include "scenario/scenario_io.hpp"

namespace navbed::episode {

std::vector<control::CriticEntry> CriticsFor(const scenario::PlannerConfig& planner) {
  std::vector<control::CriticEntry> entries;
  for (const scenario::CriticSpec& c : planner.critics) {
    entries.push_back(
        {c.name, c.weight, c.min_span.value_or(control::FindCritic(c.name)->min_span)});
  }
  if (!entries.empty()) return entries;
  const std::pair<const char*, double> weights[] = {{"heading", planner.dwa.heading},
                                                    {"velocity", planner.dwa.velocity},
                                                    {"path", planner.dwa.path},
                                                    {"clearance", planner.dwa.clearance}};
  for (const auto& [name, weight] : weights)
    entries.push_back({name, weight, control::FindCritic(name)->min_span});
  return entries;
}

control::FusionConfig FusionConfigFor(const scenario::Scenario& s) {
  control::FusionConfig config;
  config.global_planner = s.planner.global;
  config.local_planner = s.planner.local;
  // A polygon robot passes where its inscribed disc (plus the margin) does, if it is turned
  // along the passage: the global planner plans for that disc, the local planner checks the
  // polygon itself. A disc robot: its own radius.
  const std::shared_ptr<const ConvexFootprint> polygon =
      s.robot.footprint_m.empty() ? nullptr
                                  : std::make_shared<const ConvexFootprint>(s.robot.footprint_m);
  const double passage_radius_m = scenario::PassageRadiusM(s.robot);
  config.smoothing.safety_distance_m = passage_radius_m + planning::kSafetyMarginM;
  config.preferred_inflation_m = config.smoothing.safety_distance_m;
  control::LocalPlannerSettings& local = config.local;
  local.limits.max_speed_mps = s.robot.max_speed_mps;
  // (Not -0.0 when 0: the limit enters the arithmetic of every cycle.)
  if (s.robot.max_reverse_speed_mps > 0.0)
    local.limits.min_speed_mps = -s.robot.max_reverse_speed_mps;
  local.limits.max_yaw_rate_radps = s.robot.max_yaw_rate_radps;
  local.limits.max_accel_mps2 = s.robot.max_accel_mps2;
  local.limits.max_brake_mps2 = s.robot.max_accel_mps2;
  local.limits.max_yaw_accel_radps2 = s.robot.max_yaw_accel_radps2;
  const sim::RobotSpec spec = RobotSpecFor(s);  // the wheels as the world builds them
  local.limits.wheel_base_m = spec.geometry.wheel_base_m;
  local.limits.max_wheel_speed_mps =
      spec.motors.max_wheel_speed_radps * spec.geometry.wheel_radius_m;
  local.limits.max_wheel_accel_mps2 =
      spec.motors.max_wheel_accel_radps2 * spec.geometry.wheel_radius_m;
  local.period_s = 1.0 / s.sim.control_hz;
  // The horizon covers at least the braking time at top speed.
  local.rollout =
      control::RolloutConfig{std::max(1.5, s.robot.max_speed_mps / s.robot.max_accel_mps2 + 0.5),
                             0.05, s.robot.radius_m + kFootprintMarginM};
  local.rollout.polygon = polygon;
  local.robot_radius_m = s.robot.radius_m;
  local.critics = CriticsFor(s.planner);
  local.linear_samples = s.planner.samples.linear;
  local.angular_samples = s.planner.samples.angular;
  // The clearance critic's horizon, m of footprint clearance: rollouts that stay farther than
  // this from every obstacle are all alike. It is what the global path keeps (the safety
  // distance less the footprint), so following the path costs nothing and only coming closer
  // does; a larger horizon makes the critic fight progress in every passage the path threads,
  // and a robot at rest there prefers to stay at rest.
  local.clearance_horizon_m =
      std::max(0.0, config.smoothing.safety_distance_m - (passage_radius_m + kFootprintMarginM));
  if (polygon) config.passage_radius_m = passage_radius_m + kFootprintMarginM;
  // Nothing reads clearances beyond the critic's horizon from the footprint: the window's cap
  // (and so the size of the sensed cells' field) need not reach farther.
  config.window.reach_m =
      control::WindowReachFor(local.clearance_horizon_m, local.rollout.radius_m);
  config.plan_budget = planning::PlanBudget{s.planner.max_expansions, s.planner.max_plan_time_s};
  config.yield = s.planner.yield;
  config.tight_margin_m = s.planner.tight_margin_m;
  config.guide_in_sight = s.planner.guide_in_sight;
  config.rest_timeout_s = s.planner.rest_timeout_s;
  config.window.size_m = s.planner.window.size_m;
  config.window.resolution_m = s.planner.window.resolution_m;
  config.window_memory = s.planner.window.memory;
  config.scan_tracking = s.tracker.source == "lidar";
  local.prediction = PredictionConfigFor(s);
  config.window.known_tolerance_m =
      std::max(config.window.known_tolerance_m, 3.0 * s.lidar.noise_std_m);
  config.window.behind_return_m = 3.0 * s.lidar.noise_std_m;
  return config;
}

control::PredictionConfig PredictionConfigFor(const scenario::Scenario& s) {
  const scenario::PredictionSpec& p = s.planner.prediction;
  return control::PredictionConfig{p.growth, p.margin_m, p.comfort_m, p.horizon_s};
}

sim::LidarConfig LidarConfigFor(const scenario::Scenario& s) {
  sim::LidarConfig lidar;
  lidar.beams = s.lidar.beams;
  lidar.fov_rad = s.lidar.fov_rad;
  lidar.min_range_m = s.lidar.min_range_m;
  lidar.max_range_m = s.lidar.range_m;
  lidar.rate_hz = s.lidar.rate_hz;
  lidar.noise_std_m = s.lidar.noise_std_m;
  lidar.dropout_probability = s.lidar.dropout_probability;
  lidar.blind_center_rad = s.lidar.blind_center_rad;
  lidar.blind_width_rad = s.lidar.blind_width_rad;
  return lidar;
}

std::vector<std::unique_ptr<sim::Sensor>> SensorsFor(const scenario::Scenario& s,
                                                     std::uint64_t seed) {
  std::vector<std::unique_ptr<sim::Sensor>> sensors;
  // The tracker first: at a step where both read, the planner has the tracks of that step.
  if (s.tracker.source == "truth")
    sensors.push_back(std::make_unique<sim::TruthTracker>(s.tracker.rate_hz));
  sensors.push_back(std::make_unique<sim::LidarSensor>(LidarConfigFor(s),
                                                       s.lidar.backend == "bullet"
                                                           ? sim::LidarSensor::Backend::kBullet
                                                           : sim::LidarSensor::Backend::kGrid,
                                                       s.lidar.scan_dropout_probability, seed));
  return sensors;
}

}  // namespace navbed::episode
