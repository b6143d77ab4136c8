#include "episode/world_builder.hpp"

#include <string>
#include <utility>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "core/text.hpp"
#include "crowd/spawn.hpp"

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

std::unique_ptr<crowd::Crowd> BuildCrowd(const scenario::LoadedScenario& loaded,
                                         const map::OccupancyGrid& truth, std::uint64_t seed) {
  const scenario::Scenario& s = loaded.scenario;
  const scenario::CrowdSpec& c = s.crowd;
  if (c.agents.empty() && c.circle.count == 0 && c.square.count == 0 && c.flows.empty())
    return nullptr;
  crowd::AgentSpec prototype;
  prototype.radius_m = c.radius_m;
  prototype.preferred_speed_mps = c.preferred_speed_mps;
  prototype.route_end = crowd::ParseRouteEnd(c.spawned_route_end);
  std::vector<crowd::AgentSpec> agents;
  for (const scenario::CrowdAgentSpec& a : c.agents) {
    crowd::AgentSpec agent = prototype;
    agent.route_m = a.route_m;
    agent.route_end = crowd::ParseRouteEnd(a.route_end);
    agent.radius_m = a.radius_m.value_or(c.radius_m);
    agent.preferred_speed_mps = a.preferred_speed_mps.value_or(c.preferred_speed_mps);
    agents.push_back(agent);
  }
  auto obstacles = std::make_shared<const crowd::StaticObstacles>(truth);
  const auto spawn = [&](const char* field, int count, double discomfort_m, auto draw) {
    const crowd::SpawnClearance clear{Vec2(s.start.x_m, s.start.y_m), Vec2(s.goal.x_m, s.goal.y_m),
                                      s.robot.radius_m, discomfort_m, obstacles.get()};
    for (int k = 0; k < count; ++k) {
      Rng rng = Rng::ForStream(seed, "crowd/" + std::to_string(agents.size()));
      std::optional<std::vector<crowd::AgentSpec>> drawn = draw(agents, clear, rng);
      if (!drawn) {
        throw InputError(Problem{loaded.Where(field), field, std::to_string(count),
                                 "no room for agent " + std::to_string(k) +
                                     " in 1000 draws for seed " + std::to_string(seed) +
                                     "; fewer agents or more room"});
      }
      agents.insert(agents.end(), drawn->begin(), drawn->end());
    }
  };
  // One agent drawn, as a group of one.
  const auto one = [](std::optional<crowd::AgentSpec> agent) {
    return agent ? std::optional<std::vector<crowd::AgentSpec>>({*agent}) : std::nullopt;
  };
  spawn("crowd.circle.count", c.circle.count, c.circle.discomfort_m,
        [&](const auto& placed, const auto& clear, Rng& rng) {
          return one(crowd::CircleCrossingAgent(prototype, c.circle.center_m, c.circle.radius_m,
                                                c.circle.noise_m, placed, clear, rng));
        });
  spawn("crowd.square.count", c.square.count, c.square.discomfort_m,
        [&](const auto& placed, const auto& clear, Rng& rng) {
          return one(crowd::SquareCrossingAgent(prototype, c.square.center_m, c.square.width_m,
                                                placed, clear, rng));
        });
  for (std::size_t f = 0; f < c.flows.size(); ++f) {
    const scenario::CrowdFlowSpec& flow = c.flows[f];
    const double min_speed = flow.min_speed_mps.value_or(c.preferred_speed_mps);
    const crowd::FlowRule rule{
        flow.from_m[0].cwiseMin(flow.from_m[1]),
        flow.from_m[0].cwiseMax(flow.from_m[1]),
        flow.to_m[0].cwiseMin(flow.to_m[1]),
        flow.to_m[0].cwiseMax(flow.to_m[1]),
        flow.via_m,
        min_speed,
        flow.max_speed_mps.value_or(std::max(min_speed, c.preferred_speed_mps))};
    const std::string field = "crowd.flows[" + std::to_string(f) + "].count";
    spawn(field.c_str(), flow.count, flow.discomfort_m,
          [&](const auto& placed, const auto& clear, Rng& rng) {
            return flow.group_size == 1
                       ? one(crowd::FlowAgent(prototype, rule, placed, clear, rng))
                       : crowd::FlowGroup(prototype, rule, flow.group_size, placed, clear, rng);
          });
  }
  return std::make_unique<crowd::Crowd>(std::move(agents), crowd::MakeCrowdModel(c.model),
                                        std::move(obstacles), 1.0 / c.decision_hz);
}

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
  std::unique_ptr<crowd::Crowd> crowd = BuildCrowd(loaded, truth, seed);  // before truth moves
  auto world = std::make_unique<sim::World>(
      std::move(truth), sim::WorldConfig{s.sim.physics_hz, 0.5, s.sim.contact_free_steps}, robot);
  for (std::size_t k = 0; k < s.dynamic_obstacles.size(); ++k) {
    const scenario::DynamicObstacleSpec& o = s.dynamic_obstacles[k];
    sim::MovingBodySpec body{o.shape == "box", o.radius_m, 0.5, MotionFor(o.motion, seed, k), {}, {}};
    if (o.motion.type == "appear") {
      body.appear_at_s = o.motion.at_s;
      body.appear_within_m = o.motion.within_m;
    }
    world->AddMovingBody(body);
  }
  if (crowd) world->SetCrowd(std::move(crowd), s.crowd.robot_visible, s.crowd.height_m);
  return world;
}

}  // namespace navbed::episode
