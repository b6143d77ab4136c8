#include "control/critics/clearance_critic.hpp"

#include <algorithm>
#include <cmath>

namespace navbed::control {

std::optional<double> ClearanceCritic::Score(const Rollout& rollout, const CriticContext& context) const {
  if (rollout.min_clearance_m <= 0.0) return std::nullopt;
  return context.clearance_horizon_m - std::min(rollout.min_clearance_m, context.clearance_horizon_m);
}

}  // namespace navbed::control
