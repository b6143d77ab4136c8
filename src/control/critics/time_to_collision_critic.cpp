#include "control/critics/time_to_collision_critic.hpp"

#include <cmath>

namespace navbed::control {

std::optional<double> TimeToCollisionCritic::Score(const Rollout& rollout, const CriticContext&) const {
  if (!std::isfinite(rollout.time_to_conflict_s)) return 0.0;
  return 1.0 / (1.0 + rollout.time_to_conflict_s);
}

}  // namespace navbed::control
