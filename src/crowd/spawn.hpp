#pragma once
/// Spawn rules: CrowdNav's circle and square crossings (Chen et al., "Crowd-robot interaction",
/// ICRA 2019, crowd_sim.py), drawn from seeded streams. Each agent draws from its own stream, so
/// adding an agent leaves the others where they were; a draw that comes too close to what is
/// already placed is drawn again from the same stream.

#include <cstdint>
#include <optional>
#include <vector>

#include "core/geometry.hpp"
#include "core/rng.hpp"
#include "crowd/crowd.hpp"
#include "crowd/static_obstacles.hpp"

namespace navbed::crowd {

/// What a spawned agent must keep clear of: the agents placed so far (starts and goals) and
/// the robot's start and goal, each by the two radii plus `discomfort_m`, and the walls.
struct SpawnClearance {
  Vec2 robot_start_m = Vec2::Zero();
  Vec2 robot_goal_m = Vec2::Zero();
  double robot_radius_m = 0.3;
  double discomfort_m = 0.2;
  /// The static world: a start or goal closer to it than the agent's radius is drawn again.
  const StaticObstacles* obstacles = nullptr;
};

/// The circle crossing: `prototype` (radius, speed, route end) placed on the circle of
/// `radius_m` around `center_m` at a uniform angle, displaced by up to noise_m / 2 along each
/// axis, walking to the point opposite (through the centre). Nullopt after `max_draws` draws
/// without room.
std::optional<AgentSpec> CircleCrossingAgent(const AgentSpec& prototype, Vec2 center_m,
                                             double radius_m, double noise_m,
                                             const std::vector<AgentSpec>& placed,
                                             const SpawnClearance& clear, Rng& rng,
                                             int max_draws = 1000);

/// The square crossing: a start uniform in one half (x below or above the centre, drawn) of
/// the square of `width_m` around `center_m` and a goal uniform in the other half.
std::optional<AgentSpec> SquareCrossingAgent(const AgentSpec& prototype, Vec2 center_m,
                                             double width_m, const std::vector<AgentSpec>& placed,
                                             const SpawnClearance& clear, Rng& rng,
                                             int max_draws = 1000);

/// A flow: a preferred speed uniform in [min_speed_mps, max_speed_mps], a start uniform in the
/// rectangle [from_lo, from_hi], then the points `via_m`, then a goal uniform in [to_lo, to_hi].
struct FlowRule {
  Vec2 from_lo_m, from_hi_m, to_lo_m, to_hi_m;
  std::vector<Vec2> via_m;
  double min_speed_mps = 1.0, max_speed_mps = 1.0;
};
std::optional<AgentSpec> FlowAgent(const AgentSpec& prototype, const FlowRule& flow,
                                   const std::vector<AgentSpec>& placed,
                                   const SpawnClearance& clear, Rng& rng, int max_draws = 1000);
/// A group of `size` agents walking a flow together: one draw of speed, start and goal as
/// FlowAgent's, the members side by side across the walking direction (centres two radii plus
/// the discomfort distance apart, the row centred on the draw) at the start and at the goal,
/// sharing the via points and the speed. Every member keeps clear as a single agent would;
/// nullopt after `max_draws` draws without room for all.
std::optional<std::vector<AgentSpec>> FlowGroup(const AgentSpec& prototype, const FlowRule& flow,
                                                int size, const std::vector<AgentSpec>& placed,
                                                const SpawnClearance& clear, Rng& rng,
                                                int max_draws = 1000);

}  // namespace navbed::crowd
