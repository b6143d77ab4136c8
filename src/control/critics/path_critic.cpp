#include "control/critics/path_critic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace navbed::control {

std::optional<double> PathCritic::Score(const Rollout& rollout, const CriticContext& context) const {
  if (context.path_m.empty()) return 0.0;
  const Vec2& p = RolloutEnd(rollout, context).p_m;
  if (context.path_m.size() == 1) return (p - context.path_m[0]).norm();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k < context.path_m.size(); ++k) {
    best = std::min(best, PointSegmentDistance(p, context.path_m[k - 1], context.path_m[k]));
  }
  return best;
}

}  // namespace navbed::control
