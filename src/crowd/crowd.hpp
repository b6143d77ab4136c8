#pragma once
/// A crowd: pedestrian agents, each a disc with a preferred speed and a route (waypoints and
/// what to do at the last one), all driven by one model (crowd/model.hpp) one step at a time.
/// A step computes every agent's new velocity from the crowd as it was (simultaneous update,
/// so the order of agents changes nothing but ties), then moves every agent. Deterministic; no
/// randomness of its own (spawn rules draw positions before the crowd exists). No Bullet: the
/// physics world (sim/world.hpp) makes each agent a kinematic body that follows it.

#include <memory>
#include <optional>
#include <vector>

#include "crowd/model.hpp"
#include "crowd/static_obstacles.hpp"

namespace navbed::crowd {

/// How far an agent held still turns its preferred direction to the right, rad (Crowd).
inline constexpr double kKeepRightRad = 0.5;

/// At the last waypoint: stop there, start again from the first, or walk the route back.
enum class RouteEnd { kStop, kCycle, kPingPong };

struct AgentSpec {
  double radius_m = 0.3;
  double preferred_speed_mps = 1.0;
  /// Where the agent starts, then where it walks, in order (>= 1 point; 1: it stands).
  std::vector<Vec2> route_m;
  RouteEnd route_end = RouteEnd::kStop;
  /// A waypoint is reached within this distance of the agent's centre.
  double arrival_m = 0.2;

  /// Whether the agent ever arrives (AgentState::arrived): it stands, or its route stops at its
  /// end; cycling and pacing agents walk on for ever.
  bool CanArrive() const { return route_m.size() == 1 || route_end == RouteEnd::kStop; }
};

/// Where an agent is.
struct AgentState {
  Disc disc;
  bool arrived = false;  ///< at the end of a kStop route
};

class Crowd {
 public:
  /// `obstacles` is shared read-only (one per map). `decision_period_s`: how often the model
  /// chooses new velocities (held in between; 0: every step), as pedestrians, RVO2 and CrowdNav
  /// (0.25 s) decide a few times a second while they move continuously.
  Crowd(std::vector<AgentSpec> agents, std::unique_ptr<CrowdModel> model,
        std::shared_ptr<const StaticObstacles> obstacles, double decision_period_s = 0.0);

  /// Advances every agent by `dt_s` (the models decide when a decision period has passed, for
  /// that period); `robot`: the robot's disc when the agents see it.
  void Step(double dt_s, const std::optional<Disc>& robot);
  const std::vector<AgentState>& agents() const { return states_; }
  const std::vector<AgentSpec>& specs() const { return specs_; }
  const CrowdModel& model() const { return *model_; }

 private:
  Vec2 Preferred(std::size_t k);
  std::vector<AgentSpec> specs_;
  std::unique_ptr<CrowdModel> model_;
  std::shared_ptr<const StaticObstacles> obstacles_;
  std::vector<AgentState> states_;
  std::vector<std::size_t> target_;  ///< next waypoint of each agent
  std::vector<int> direction_;       ///< +1 forwards along the route, -1 back (ping-pong)
  std::vector<AgentView> views_;     ///< scratch, one per agent
  double decision_period_s_;
  double until_decision_s_ = 0.0;  ///< time left of the current decision period
};

/// The route end named in a scenario ("stop", "cycle", "pingpong").
RouteEnd ParseRouteEnd(const std::string& name);

}  // namespace navbed::crowd
