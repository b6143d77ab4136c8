#pragma once
/// Builds the physics world of one episode from a loaded scenario: the known map as the
/// static mesh, the robot with its real wheel motors (`motors`, defaulting to the robot's own
/// limits over the wheel radius), and every dynamic obstacle with its motion model, each
/// random one on its own stream Rng::ForStream(seed, "obstacle/<k>"). The paper's unknown
/// obstacles (`unknown_obstacles`) need the first global path and are placed by the episode
/// runner; the fixed `cells` are added here as static boxes present from the start.

#include <cstdint>
#include <memory>

#include "scenario/scenario.hpp"
#include "sim/world.hpp"

namespace navbed::episode {

/// The world for `loaded` with episode seed `seed`. Preconditions: a validated scenario.
std::unique_ptr<sim::World> BuildWorld(const scenario::LoadedScenario& loaded, std::uint64_t seed);

/// The robot and motor settings the world gets from a scenario.
sim::RobotSpec RobotSpecFor(const scenario::Scenario& scenario);

}  // namespace navbed::episode
