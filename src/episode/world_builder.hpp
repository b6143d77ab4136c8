#pragma once
/// Builds the physics world of one episode from a loaded scenario: the true static world (the
/// map plus every static obstacle the robot does not know) as the static mesh and the lidar's
/// grid, the robot with its real wheel motors (`motors`, defaulting to the robot's own
/// limits over the wheel radius), and every dynamic obstacle with its motion model, each
/// random one on its own stream Rng::ForStream(seed, "obstacle/<k>"). The paper's unknown
/// obstacles (`unknown_obstacles`) are cells of that true map, never bodies: the episode runner
/// draws the random ones on the first global path and passes the truth in.

#include <cstdint>
#include <memory>
#include <vector>

#include "scenario/scenario.hpp"
#include "sim/world.hpp"

namespace navbed::episode {

/// The world for `loaded` with episode seed `seed` on the true static map `truth` (the map's
/// size and resolution). Preconditions: a validated scenario.
std::unique_ptr<sim::World> BuildWorld(const scenario::LoadedScenario& loaded,
                                       map::OccupancyGrid truth, std::uint64_t seed);
/// The same with the truth the scenario fixes: the map plus `unknown_obstacles.cells` (the
/// random ones need a plan; the episode runner places them).
std::unique_ptr<sim::World> BuildWorld(const scenario::LoadedScenario& loaded, std::uint64_t seed);

/// The map of `loaded` with `unknown` cells blocked: the true static world.
map::OccupancyGrid TrueMap(const scenario::LoadedScenario& loaded, const std::vector<Cell>& unknown);

/// The pedestrians of `crowd` for seed `seed` (the given agents, then the circle's and the
/// square's, agent k drawn from stream "crowd/<k>"), walking on `truth`; null when there are
/// none. Throws InputError (field crowd.circle or crowd.square) when a spawn rule finds no room.
std::unique_ptr<crowd::Crowd> BuildCrowd(const scenario::LoadedScenario& loaded,
                                         const map::OccupancyGrid& truth, std::uint64_t seed);

/// The robot and motor settings the world gets from a scenario.
sim::RobotSpec RobotSpecFor(const scenario::Scenario& scenario);

}  // namespace navbed::episode
