#pragma once
/// The pedestrian model interface: each physics step every agent's model gets the crowd as it
/// was at the start of the step (every agent's disc and velocity, the robot's disc when the
/// agents see it, the static obstacles) and returns the agent's new velocity; the crowd then
/// moves every agent at once (crowd/crowd.hpp). Models: `orca` (crowd/orca.hpp) and
/// `social_force` (crowd/social_force.hpp), registered by name in crowd/model_registry.cpp
/// (docs/extending.md, "A pedestrian model"). No Bullet, no clock; deterministic.

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/geometry.hpp"
#include "crowd/linear_program.hpp"
#include "crowd/static_obstacles.hpp"

namespace navbed::crowd {

/// A disc in the plane with its velocity: an agent or the robot.
struct Disc {
  Vec2 p_m = Vec2::Zero();
  Vec2 v_mps = Vec2::Zero();
  double radius_m = 0.3;
};

/// An agent as the models see it.
struct AgentView {
  Disc disc;
  Vec2 preferred_mps = Vec2::Zero();  ///< towards its goal at its preferred speed (0: arrived)
  double preferred_speed_mps = 1.0;
  double max_speed_mps = 1.0;
};

/// The crowd at the start of a step.
struct CrowdView {
  const std::vector<AgentView>* agents = nullptr;
  std::optional<Disc> robot;  ///< when the agents see the robot
  const StaticObstacles* obstacles = nullptr;
};

class CrowdModel {
 public:
  virtual ~CrowdModel() = default;
  virtual std::string_view name() const = 0;
  /// Agent `k`'s velocity for the next `dt_s`.
  virtual Vec2 Velocity(std::size_t k, const CrowdView& crowd, double dt_s) = 0;
};

/// One registered model. Its parameters are the published ones, defaults in its own header.
struct CrowdModelInfo {
  std::string_view name;
  std::string_view description;
  std::unique_ptr<CrowdModel> (*make)();
};

const std::vector<CrowdModelInfo>& CrowdModelTable();
std::vector<std::string> CrowdModelNames();
/// A new model by name, or nullptr for an unknown name.
std::unique_ptr<CrowdModel> MakeCrowdModel(std::string_view name);

/// The wall constraints every model keeps: for each obstacle within `range_m` of the agent's
/// centre, the half-plane of velocities that do not carry the agent's disc across the plane
/// separating it from that obstacle within `horizon_s` (crowd/static_obstacles.hpp), nearest
/// first. With horizon_s >= the step, an agent that starts clear of the walls stays clear.
std::vector<HalfPlane> WallPlanes(const Disc& agent, const StaticObstacles& obstacles,
                                  double range_m, double horizon_s);

}  // namespace navbed::crowd
