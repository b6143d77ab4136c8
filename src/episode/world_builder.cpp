#include "episode/world_builder.hpp"

#include <string>
#include <utility>

#include "core/rng.hpp"

namespace navbed::episode {

sim::RobotSpec RobotSpecFor(const scenario::Scenario& s) {
  sim::RobotSpec robot;
  robot.radius_m = s.robot.radius_m;
  robot.footprint_m = s.robot.footprint_m;
  robot.geometry = sim::DiffDriveGeometry{s.robot.wheel_radius_m, s.robot.wheel_base_m};
  const double r = s.robot.wheel_radius_m;
  robot.motors.max_wheel_speed_radps = s.motors.max_wheel_speed_radps.value_or(s.robot.max_speed_mps / r);
  robot.motors.max_wheel_accel_radps2 =
      s.motors.max_wheel_accel_radps2.value_or(s.robot.max_accel_mps2 / r);
  robot.motors.latency_s = s.motors.latency_s;
  robot.motors.lag_s = s.motors.lag_s;
  robot.start = Pose2{Vec2(s.start.x_m, s.start.y_m), s.start.yaw_rad};
  robot.wheel_slip = s.motors.slip;
  return robot;
}

namespace {

sim::Motion MotionFor(const scenario::MotionSpec& m, std::uint64_t seed, std::size_t index) {
  if (m.type == "linear") return sim::LinearMotion(m.position_m, m.velocity_mps);
  if (m.type == "random_walk") {
    return sim::RandomWalkMotion(m.position_m, m.area_m[0], m.area_m[1], m.speed_mps,
                                 m.turn_interval_s,
                                 Rng::ForStream(seed, "obstacle/" + std::to_string(index)));
  }
  if (m.type == "appear") return sim::StillMotion(m.position_m);
  return sim::WaypointMotion(m.points_m, m.speed_mps, sim::ParseLoop(m.loop));
}

}  // namespace

map::OccupancyGrid TrueMap(const scenario::LoadedScenario& loaded, const std::vector<Cell>& unknown) {
  map::OccupancyGrid truth = loaded.grid;
  for (const Cell& c : unknown) truth.SetBlocked(c, true);
  return truth;
}

std::unique_ptr<sim::World> BuildWorld(const scenario::LoadedScenario& loaded, std::uint64_t seed) {
  return BuildWorld(loaded, TrueMap(loaded, loaded.scenario.unknown_obstacles.cells), seed);
}

std::unique_ptr<sim::World> BuildWorld(const scenario::LoadedScenario& loaded,
                                       map::OccupancyGrid truth, std::uint64_t seed) {
  const scenario::Scenario& s = loaded.scenario;
  sim::RobotSpec robot = RobotSpecFor(s);
  robot.slip_rng = Rng::ForStream(seed, "wheel_slip");
  auto world = std::make_unique<sim::World>(std::move(truth),
                                            sim::WorldConfig{s.sim.physics_hz, 0.5}, robot);
  for (std::size_t k = 0; k < s.dynamic_obstacles.size(); ++k) {
    const scenario::DynamicObstacleSpec& o = s.dynamic_obstacles[k];
    sim::MovingBodySpec body{o.shape == "box", o.radius_m, 0.5, MotionFor(o.motion, seed, k), {}, {}};
    if (o.motion.type == "appear") {
      body.appear_at_s = o.motion.at_s;
      body.appear_within_m = o.motion.within_m;
    }
    world->AddMovingBody(body);
  }
  return world;
}

}  // namespace navbed::episode
