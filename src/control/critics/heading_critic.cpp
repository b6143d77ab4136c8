#include "control/critics/heading_critic.hpp"

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"

namespace navbed::control {

std::optional<double> HeadingCritic::Score(const Rollout& rollout, const CriticContext& context) const {
  const Pose2& end = RolloutEnd(rollout, context);
  if ((context.guide_point_m - end.p_m).norm() < 1e-9) return 0.0;
  return std::abs(HeadingErrorTo(end, context.guide_point_m));
}

}  // namespace navbed::control
