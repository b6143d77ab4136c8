#pragma once
/// One scoring term of the Dynamic Window Approach (the concrete ones are in control/critics/) (after Nav2 DWB's critics): Prepare() once
/// per control cycle, Score() each candidate rollout (a cost: lower is better; nullopt vetoes
/// it). The planner normalises each critic's costs over the candidate set to [0, 1] before
/// weighting, so that the weights mean what they say (Fox et al.'s normalisation; DWB sums raw
/// scores in mixed units).

#include <optional>
#include <string_view>
#include <vector>

#include "control/rollout.hpp"
#include "core/geometry.hpp"

namespace navbed::control {

/// What the critics may look at in one cycle.
struct CriticContext {
  Pose2 pose;                     ///< the robot now, world frame
  Vec2 guide_point_m;             ///< the key point (or goal) the robot heads for
  std::vector<Vec2> path_m;       ///< the global path ahead, world frame (may be empty)
  double max_speed_mps = 1.0;
  double clearance_horizon_m = 2.0;  ///< clearances beyond this count as this (saturation)
};

/// Where a rollout ends (the robot's pose for an empty one): what heading and path score.
inline const Pose2& RolloutEnd(const Rollout& rollout, const CriticContext& context) {
  return rollout.poses.empty() ? context.pose : rollout.poses.back();
}

class Critic {
 public:
  virtual ~Critic() = default;
  virtual std::string_view name() const = 0;
  virtual void Prepare(const CriticContext&) {}
  virtual std::optional<double> Score(const Rollout& rollout, const CriticContext& context) const = 0;
};

}  // namespace navbed::control
