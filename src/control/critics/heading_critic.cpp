#include "control/critics/heading_critic.hpp"

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"

namespace navbed::control {

std::optional<double> HeadingCritic::Score(const Rollout& rollout, const CriticContext& context) const {
  const Pose2& end = RolloutEnd(rollout, context);
  const Vec2 to_guide = context.guide_point_m - end.p_m;
  if (to_guide.norm() < 1e-9) return 0.0;
  return std::abs(AngleDifference(std::atan2(to_guide.y(), to_guide.x()), end.yaw_rad));
}

}  // namespace navbed::control
