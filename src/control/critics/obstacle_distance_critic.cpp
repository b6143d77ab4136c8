#include "control/critics/obstacle_distance_critic.hpp"

#include <algorithm>
#include <cmath>

namespace navbed::control {

std::optional<double> ObstacleDistanceCritic::Score(const Rollout& rollout,
                                                    const CriticContext& context) const {
  const double horizon = context.clearance_horizon_m;
  if (rollout.min_clearance_m > 0.0) return horizon - std::min(rollout.min_clearance_m, horizon);
  return horizon + std::max(0.0, horizon - rollout.distance_to_collision_m);
}

}  // namespace navbed::control
