#include "control/critics/velocity_critic.hpp"

#include <algorithm>
#include <cmath>

namespace navbed::control {

std::optional<double> VelocityCritic::Score(const Rollout& rollout, const CriticContext& context) const {
  return context.max_speed_mps - rollout.command.v_mps;
}

}  // namespace navbed::control
